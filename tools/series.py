#!/usr/bin/env python3
"""tools/series.py: play N full matches on fs_server with tools/match.sh and print one table.

  tools/series.py --left learned --right static -n 10 [--half-time 300] [--out out/series] [--port 6100]
                  [--left-option=ARG]... [--right-option=ARG]... [--label NAME]
  (write --left-option=--contexts with "=" when ARG starts with "-")

Per match: the score from fs_server's result line; possession, the share of play_on cycles in which the
player nearest to the ball (from the CSV trace) is the left team's; and each team's mean distance to its
targets: the mean of |true position - target| (metres) over every row of the players' traces
(DIR/{left,right}/*.trace.csv, `fs_player --trace`: the target the player chose that cycle) whose intent is
`position` or `wait` (going to or standing at its formation / marking target, i.e. not chasing, kicking,
catching or searching), goalie included, at the play_on cycles of the server trace (DIR/match.csv: true
positions, joined on game time). Target step: each team's mean |target(t) - target(t-1)| of a player between
consecutive play_on cycles, and the share of steps longer than 3 m (a player runs ~1 m per cycle).
--no-play recomputes the table from the match directories already in --out.
Seeds are 1..N, so a series is repeatable. KIND: see tools/start.sh --help (learned, learned-base, static, sbsp).
"""
import argparse
import csv
import glob
import math
import os
import re
import subprocess
import sys

POSITIONING = {"position", "wait"}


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

def possession(trace_path):
    ours = total = 0
    with open(trace_path, newline="") as f:
        for row in csv.DictReader(f):
            if row["playmode"] != "play_on":
                continue
            bx, by = float(row["ball_x"]), float(row["ball_y"])
            best = None
            for side in "lr":
                for u in range(1, 12):
                    x, y = row.get(f"{side}{u}_x", ""), row.get(f"{side}{u}_y", "")
                    if x == "" or y == "":
                        continue
                    d = math.hypot(float(x) - bx, float(y) - by)
                    if best is None or d < best[0]:
                        best = (d, side)
            if best:
                total += 1
                ours += best[1] == "l"
    return ours / total if total else float("nan")

def target_steps(match_dir, team_dir):
    """(mean |target(t) - target(t-1)| in m, share of steps > 3 m) over consecutive play_on cycles per player."""
    play_on = set()
    with open(os.path.join(match_dir, "match.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if row["playmode"] == "play_on":
                play_on.add(int(row["time"]))
    total = jumps = n = 0
    for path in glob.glob(os.path.join(match_dir, team_dir, "*.trace.csv")):
        prev = None
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                if not row["target_x"]:
                    prev = None
                    continue
                cur = (int(row["cycle"]), float(row["target_x"]), float(row["target_y"]))
                if prev and cur[0] == prev[0] + 1 and cur[0] in play_on and prev[0] in play_on:
                    step = math.hypot(cur[1] - prev[1], cur[2] - prev[2])
                    total += step
                    jumps += step > 3.0
                    n += 1
                prev = cur
    return (total / n, jumps / n) if n else (float("nan"), float("nan"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--left", default="learned")
    ap.add_argument("--right", default="static")
    ap.add_argument("-n", type=int, default=10)
    ap.add_argument("--half-time", type=int, default=300)
    ap.add_argument("--out", default="out/series")
    ap.add_argument("--port", type=int, default=6100)
    ap.add_argument("--left-option", action="append", default=[], metavar="ARG",
                    help="one more fs_player argument for the left team (repeat; match.sh --left-option)")
    ap.add_argument("--right-option", action="append", default=[], metavar="ARG")
    ap.add_argument("--label", help="name of the series in the table and its folders (default LEFT-vs-RIGHT)")
    ap.add_argument("--no-play", action="store_true",
                    help="do not play: recompute the table from the matches already in --out")
    a = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    label = a.label or f"{a.left}-vs-{a.right}"
    passthrough = [x for o in a.left_option for x in ("--left-option", o)] + \
                  [x for o in a.right_option for x in ("--right-option", o)]
    rows = []
    for seed in range(1, a.n + 1):
        out = os.path.join(a.out, f"{label}-{seed}")
        if a.no_play:
            try:
                with open(os.path.join(out, "server.log")) as f:
                    stdout, code, err = f.read(), 0, ""
            except OSError as e:
                stdout, code, err = "", 1, str(e)
        else:
            r = subprocess.run(["bash", os.path.join(root, "tools/match.sh"), "--left", a.left, "--right", a.right,
                                "--half-time", str(a.half_time), "--seed", str(seed), "--out", out,
                                "--port", str(a.port)] + passthrough, capture_output=True, text=True)
            stdout, code, err = r.stdout, r.returncode, r.stderr
        m = re.search(r"^(\S+) (\d+) - (\d+) (\S+)$", stdout, re.M)
        if code != 0 or not m:
            print(f"series: match {seed} failed (exit {code}): {err.strip()[-300:]}", file=sys.stderr)
            return 1
        gf, ga = int(m.group(2)), int(m.group(3))
        pos = possession(os.path.join(out, "match.csv"))
        dist_l, dist_r = target_distance(out, "left"), target_distance(out, "right")
        (step_l, jump_l), (step_r, jump_r) = target_steps(out, "left"), target_steps(out, "right")
        rows.append((seed, gf, ga, pos, dist_l, dist_r, step_l, jump_l, step_r, jump_r))
        print(f"  match {seed:2d}: {m.group(1)} {gf} - {ga} {m.group(4)}  possession {pos:.0%}  "
              f"distance to targets {dist_l:.2f} / {dist_r:.2f} m  target step {step_l:.2f} ({jump_l:.1%} > 3 m) / "
              f"{step_r:.2f} ({jump_r:.1%}) m", flush=True)
    w = sum(r[1] > r[2] for r in rows); d = sum(r[1] == r[2] for r in rows); l = len(rows) - w - d
    gf = sum(r[1] for r in rows); ga = sum(r[2] for r in rows)
    mean = lambda k: sum(r[k] for r in rows) / len(rows)
    print("| series | matches | won-drawn-lost | goals for | goals against | possession | "
          "distance to targets, left / right (m) | target step per cycle, left / right (m) |")
    print("|---|---|---|---|---|---|---|---|")
    print(f"| {a.label or f'{a.left} vs {a.right}'} | {len(rows)} | {w}-{d}-{l} | {gf} | {ga} | "
          f"{mean(3):.0%} | {mean(4):.2f} / {mean(5):.2f} | {mean(6):.2f} ({mean(7):.1%} > 3 m) / "
          f"{mean(8):.2f} ({mean(9):.1%}) |")
    return 0

if __name__ == "__main__":
    sys.exit(main())
