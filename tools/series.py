#!/usr/bin/env python3
"""tools/series.py: play N matches with tools/match.sh and print one table with confidence intervals.

  tools/series.py --left learned --right team:/path/to/helios-base/start.sh --server-bin rcssserver -n 50
                  [--half-time 300] [--mode synch|realtime] [--out out/series] [--port 6100]
                  [--workers [N] | --scheduler tcp://HOST:PORT [--project-dir DIR]] [--match-timeout S]
                  [--left-option=ARG]... [--right-option=ARG]... [--left-coach on|off] [--right-coach on|off]
                  [--label NAME] [--first-seed FIRST] [--no-play | --resume]
  (write --left-option=--contexts with "=" when ARG starts with "-")

KIND (--left, --right): our formations (learned, learned-base, static, sbsp; tools/start.sh --help) or
team:PATH, another team's start script taking -h HOST -p PORT -t TEAM (tools/match.sh --help).
Seeds are 1..N, or FIRST..FIRST+N-1 with --first-seed (server::random_seed, player::random_seed); fs_server plays the same game for the same seed, so
a series on it gives the same table however it is run.

Without --workers/--scheduler the matches are played one after another on PORT..PORT+2. With them each match is
one task of a Dask distributed cluster: --workers N starts a local cluster of N worker processes (default: one
per core), --scheduler uses a running one (`dask scheduler`, and `dask worker tcp://HOST:PORT --nthreads 1` on
each machine, the project built at the same path or at --project-dir). A task picks free ports on its worker's
loopback, plays with tools/match.sh and returns the match's figures; the match directory stays on the worker's
disk under --out, and the match's line names its worker. A match that fails or runs past --match-timeout is
retried once on another worker, then reported; Ctrl-C stops every match started (tools/dask_jobs.py).

The table has, per side: goals per match with a 95 % confidence interval (Student's t over the matches), the
goal difference per match (left - right) with its interval, shots (on target) and passes completed per match
with the completion rate, possession (share of play_on cycles in which that side's player is nearest the ball),
and offences per match: fouls (charge/push), back passes; then each side's goals per match by where its
possession began (a set play, or the third of the pitch where it won the ball). All from each match's game log
(fs_stats, so the figures are the same on any server; `fs_stats --json DIR/match.rcg > DIR/stats.json` brings an
older match directory up to date). On fs_server, whose CSV trace has the true positions, a second table gives
each side's positioning: mean |position - target| of players going to or standing at their target (trace intent
`position` or `wait`), and the mean step of a player's target between consecutive play_on cycles.
--no-play recomputes the tables from the match directories already in --out; --resume plays only the seeds
whose match directory has no stats.json yet (an interrupted or extended series: -n 50 after -n 20) and reads
the others. The match directories record no binary: resume with the same build.
"""
import argparse
import csv
import glob
import json
import math
import os
import random
import re
import socket
import sys

import dask_jobs
from dask_jobs import run_process

POSITIONING = {"position", "wait"}
# Two-sided 95 % quantiles of Student's t by degrees of freedom (1..30); 1.96 beyond.
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145,
       2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045,
       2.042]


def mean_ci(values):
    """(mean, half width of the 95 % confidence interval of the mean); half width nan for fewer than 2."""
    n = len(values)
    if n == 0:
        return float("nan"), float("nan")
    m = sum(values) / n
    if n < 2:
        return m, float("nan")
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    t = T95[n - 2] if n - 1 <= len(T95) else 1.96
    return m, t * sd / math.sqrt(n)


def fmt_ci(values, digits=2):
    m, h = mean_ci(values)
    return f"{m:.{digits}f}" if math.isnan(h) else f"{m:.{digits}f} ± {h:.{digits}f}"


def target_distance(match_dir, team_dir):
    """Mean |pos - target| (m) of one team's positioning players over play_on cycles; nan without data."""
    truth = {}
    with open(os.path.join(match_dir, "match.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if row["playmode"] == "play_on":  # game time (the players' cycle); "cycle" counts server steps
                truth[int(row["time"])] = row
    total = n = 0
    for path in glob.glob(os.path.join(match_dir, team_dir, "*.trace.csv")):
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                if row.get("intent") not in POSITIONING or not row["target_x"]:
                    continue
                t = truth.get(int(row["cycle"]))
                if t is None:
                    continue
                key = f"{row['side']}{row['unum']}"
                x, y = t.get(f"{key}_x", ""), t.get(f"{key}_y", "")
                if x == "" or y == "":
                    continue
                total += math.hypot(float(x) - float(row["target_x"]), float(y) - float(row["target_y"]))
                n += 1
    return total / n if n else float("nan")


def target_steps(match_dir, team_dir):
    """Mean |target(t) - target(t-1)| in m over consecutive play_on cycles per player; nan without data."""
    play_on = set()
    with open(os.path.join(match_dir, "match.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if row["playmode"] == "play_on":
                play_on.add(int(row["time"]))
    total = n = 0
    for path in glob.glob(os.path.join(match_dir, team_dir, "*.trace.csv")):
        prev = None
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                if not row["target_x"]:
                    prev = None
                    continue
                cur = (int(row["cycle"]), float(row["target_x"]), float(row["target_y"]))
                if prev and cur[0] == prev[0] + 1 and cur[0] in play_on and prev[0] in play_on:
                    total += math.hypot(cur[1] - prev[1], cur[2] - prev[2])
                    n += 1
                prev = cur
    return total / n if n else float("nan")


def match_command(opts, root, out, seed, port):
    cmd = ["bash", os.path.join(root, "tools/match.sh"), "--left", opts["left"], "--right", opts["right"],
           "--half-time", str(opts["half_time"]), "--seed", str(seed), "--out", out, "--port", str(port),
           "--mode", opts["mode"]]
    if opts["server_bin"]:
        cmd += ["--server-bin", opts["server_bin"]]
    for o in opts["left_option"]:
        cmd += ["--left-option", o]
    for o in opts["right_option"]:
        cmd += ["--right-option", o]
    cmd += ["--left-coach", opts.get("left_coach", "on"), "--right-coach", opts.get("right_coach", "on")]
    return cmd


def read_match(out, seed):
    """(stats dict, positioning tuple or None) of a played match directory; raises RuntimeError."""
    try:
        with open(os.path.join(out, "stats.json")) as f:
            stats = json.load(f)
    except (OSError, ValueError) as e:
        raise RuntimeError(f"match {seed}: no stats ({e})")
    positioning = None
    if os.path.exists(os.path.join(out, "match.csv")):
        positioning = (target_distance(out, "left"), target_distance(out, "right"),
                       target_steps(out, "left"), target_steps(out, "right"))
    return stats, positioning


def play(opts, root, label, seed, port, stop=None):
    """Plays (or, with no_play, re-reads) one match; returns (stats, positioning) or raises RuntimeError.
    `stop()`: polled every second; when true the match is ended (SIGTERM: match.sh stops server and teams)."""
    out = os.path.join(opts["out"], f"{label}-{seed}")
    if not opts["no_play"]:
        run_process(match_command(opts, root, out, seed, port), opts["match_timeout"], stop, f"match {seed}")
    return read_match(out, seed)


def free_port_block(count=3):
    """A base port with `count` consecutive free UDP ports on loopback (the server's player, trainer and coach
    ports)."""
    rng = random.Random()
    for _ in range(200):
        base = rng.randrange(20000, 60000)
        socks = []
        try:
            for p in range(base, base + count):
                s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                socks.append(s)
                s.bind(("127.0.0.1", p))
            return base
        except OSError:
            continue
        finally:
            for s in socks:
                s.close()
    raise RuntimeError("no free block of UDP ports on 127.0.0.1")


def match_job(job, stop):
    """One match on a Dask worker, on free loopback ports."""
    opts, project_dir, label, seed = job
    return play(opts, project_dir, label, seed, free_port_block(), stop=stop)


def run_serial(opts, root, label, seeds, report):
    for seed in seeds:
        try:
            report(seed, play(opts, root, label, seed, opts["port"]), None, None)
        except RuntimeError as e:
            report(seed, None, None, str(e))


def run_dask(opts, a, root, label, seeds, report):
    project_dir = a.project_dir or root
    with dask_jobs.Cluster(a.workers, a.scheduler) as cluster:
        cluster.run(match_job, [(seed, (opts, project_dir, label, seed)) for seed in seeds], report, "series")


def side_cells(rows, side):
    def per_match(key):
        return [r[side][key] for r in rows]
    passes = sum(per_match("passes"))
    done = sum(per_match("passes_completed"))
    shots, on_target = per_match("shots"), per_match("shots_on_target")
    return [fmt_ci(per_match("goals")),
            f"{sum(shots) / len(rows):.1f} ({sum(on_target) / len(rows):.1f})",
            f"{done / len(rows):.1f} ({done / passes:.0%})" if passes else "0",
            f"{sum(per_match('possession')) / len(rows):.0%}",
            f"{sum(per_match('fouls')) / len(rows):.2f} / {sum(per_match('back_passes')) / len(rows):.2f}"]


def print_tables(label, rows, positioning):
    w = sum(r["left"]["goals"] > r["right"]["goals"] for r in rows)
    d = sum(r["left"]["goals"] == r["right"]["goals"] for r in rows)
    l = len(rows) - w - d
    diff = [r["left"]["goals"] - r["right"]["goals"] for r in rows]
    left, right = rows[0]["left"]["team"], rows[0]["right"]["team"]
    print(f"\n{label}: {left} (left) vs {right} (right), {len(rows)} matches; per match, 95 % confidence intervals")
    print("| side | team | goals | shots (on target) | passes completed (rate) | possession | fouls / back passes |")
    print("|---|---|---|---|---|---|---|")
    print(f"| left | {left} | " + " | ".join(side_cells(rows, "left")) + " |")
    print(f"| right | {right} | " + " | ".join(side_cells(rows, "right")) + " |")
    print(f"won-drawn-lost (left): {w}-{d}-{l}; goal difference per match (left - right): {fmt_ci(diff)}; "
          f"goals {sum(r['left']['goals'] for r in rows)} - {sum(r['right']['goals'] for r in rows)}")
    origins = [("set play", "goals_after_set_play"), ("won in own third", "goals_won_own_third"),
               ("middle third", "goals_won_middle_third"), ("attacking third", "goals_won_attacking_third")]
    if all(key in r[side] for r in rows for side in ("left", "right") for _, key in origins):
        per = lambda side, key: sum(r[side][key] for r in rows) / len(rows)
        print("goals per match by where the scorer's possession began (left / right): " +
              ", ".join(f"{name} {per('left', key):.2f} / {per('right', key):.2f}" for name, key in origins))
    pos = [p for p in positioning if p]
    if pos:
        mean = lambda k: sum(p[k] for p in pos if not math.isnan(p[k])) / max(1, sum(not math.isnan(p[k]) for p in pos))
        print(f"positioning (fs_server trace, {len(pos)} matches): distance to targets {mean(0):.2f} / "
              f"{mean(1):.2f} m, target step {mean(2):.2f} / {mean(3):.2f} m (left / right)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--left", default="learned")
    ap.add_argument("--right", default="static")
    ap.add_argument("-n", type=int, default=10, help="matches (seeds 1..N, or FIRST..FIRST+N-1)")
    ap.add_argument("--first-seed", type=int, default=1, metavar="FIRST",
                    help="seed of the first match (a series split over machines or days: -n 30 --first-seed 21)")
    ap.add_argument("--half-time", type=int, default=300, help="seconds of 10 cycles (300 = 3000 cycles)")
    ap.add_argument("--server-bin", help="server binary (default: the bundled fs_server; e.g. rcssserver)")
    ap.add_argument("--mode", default="synch", choices=["synch", "realtime"])
    dask_jobs.add_arguments(ap, "match")
    ap.add_argument("--match-timeout", type=float, default=1800, help="seconds before a match counts as hung")
    ap.add_argument("--out", default="out/series")
    ap.add_argument("--port", type=int, default=6100, help="base port of a serial series (uses PORT..PORT+2)")
    ap.add_argument("--left-option", action="append", default=[], metavar="ARG",
                    help="one more fs_player argument for the left team (repeat; match.sh --left-option)")
    ap.add_argument("--right-option", action="append", default=[], metavar="ARG")
    ap.add_argument("--left-coach", choices=["on", "off"], default="on",
                    help="our left team with or without its online coach fs_coach (match.sh --left-coach)")
    ap.add_argument("--right-coach", choices=["on", "off"], default="on")
    ap.add_argument("--label", help="name of the series in the table and its folders (default LEFT-vs-RIGHT)")
    ap.add_argument("--no-play", action="store_true",
                    help="do not play: recompute the table from the matches already in --out")
    ap.add_argument("--resume", action="store_true",
                    help="play only the seeds not yet in --out (same build), read the others")
    a = ap.parse_args()
    if a.resume and a.no_play:
        ap.error("--resume plays the missing matches; --no-play plays none: choose one")
    if a.n < 1:
        ap.error("-n must be >= 1")
    if a.first_seed < 1:
        ap.error("--first-seed must be >= 1")
    dask_jobs.check_arguments(ap, a)
    distributed_run = (a.workers or a.scheduler) and not a.no_play
    if distributed_run:
        dask_jobs.ensure_distributed(__file__, "series")
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    label = a.label or re.sub(r"[^A-Za-z0-9_.-]+", "_", f"{a.left}-vs-{a.right}")
    opts = {k: getattr(a, k) for k in ("left", "right", "half_time", "server_bin", "mode", "left_option",
                                        "right_option", "left_coach", "right_coach", "no_play", "port",
                                        "match_timeout")}
    opts["out"] = os.path.abspath(a.out)
    results, failed, where = {}, [], {}

    def report(seed, figures, worker, error):
        done = len(results) + len(failed) + 1
        bar = "#" * (20 * done // a.n) + "." * (20 - 20 * done // a.n)
        if error:
            failed.append(seed)
            print(f"  [{bar}] {done}/{a.n} match {seed:3d}: FAILED {error}", flush=True)
            return
        results[seed] = figures
        stats = figures[0]
        if worker:
            where[worker] = where.get(worker, 0) + 1
        L, R = stats["left"], stats["right"]
        print(f"  [{bar}] {done}/{a.n} match {seed:3d}: {stats['result']}  shots {L['shots']}/{R['shots']}  "
              f"passes {L['passes_completed']}/{R['passes_completed']}  possession {L['possession']:.0%}"
              + (f"  worker {worker}" if worker else ""), flush=True)

    seeds = list(range(a.first_seed, a.first_seed + a.n))
    if a.resume:
        kept = [s for s in seeds if os.path.exists(os.path.join(opts["out"], f"{label}-{s}", "stats.json"))]
        for seed in kept:
            try:
                report(seed, read_match(os.path.join(opts["out"], f"{label}-{seed}"), seed), None, None)
            except RuntimeError as e:
                report(seed, None, None, str(e))
        seeds = [s for s in seeds if s not in kept]
        print(f"series: {len(kept)} match(es) already in {opts['out']}, {len(seeds)} to play", flush=True)
    if distributed_run and seeds:
        run_dask(opts, a, root, label, seeds, report)
    elif seeds:
        run_serial(opts, root, label, seeds, report)
    if not results:
        print("series: no match finished", file=sys.stderr)
        return 1
    done = sorted(results)
    print_tables(a.label or f"{a.left} vs {a.right}", [results[s][0] for s in done], [results[s][1] for s in done])
    if where:
        print("played on: " + ", ".join(f"{w}: {n}" for w, n in sorted(where.items())))
    if failed:
        print(f"series: {len(failed)} match(es) failed: seeds {sorted(failed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
