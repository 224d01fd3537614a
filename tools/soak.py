#!/usr/bin/env python3
"""tools/soak.py: play N short matches in a row on fs_server (tools/match.sh, synch mode) and check each one.

  tools/soak.py [-n 100] [--half-time 30] [--pairs learned:static,learned:sbsp] [--stall 30] [--port 6150]
                [--out out/soak] [--keep-all]

Match i (seed i) plays the i-th pair of --pairs in turn. A watchdog ends a match whose directory (game log,
CSV trace, player traces and logs) has not grown for --stall seconds of wall time: a stuck server or stuck
players. A match passes when
  - match.sh and fs_server exit 0 and the server printed the result line `TEAM_L G_L - G_R TEAM_R`;
  - fs_server saw 22 players connect and none reconnect; each player connected once, never reconnected and
    exited 0 (its log ends with `exit 0:`; match.sh also fails when a team's processes did not exit 0);
  - no player logged an `(error ...)` from the server;
  - no log shows a crash (sanitizer report, `terminate called`, segmentation fault, abort) and no core file
    was left.
Passed matches' directories are removed unless --keep-all; failed ones are kept and named in the output.
Prints one line per match and a final table; exit 0 when every match passed, 1 otherwise, 2 on bad options.
SIGINT / SIGTERM stop the running match (not counted) and print the table of the matches played so far
("stopped after K of N"), exit 3.
"""
import argparse
import csv
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULT = re.compile(r"^(\S+) (\d+) - (\d+) (\S+)$", re.M)
CRASH = re.compile(r"AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:|"
                   r"terminate called|Segmentation fault|core dumped|Aborted|stack smashing")


def tree_size(path):
    total = 0
    for dirpath, _, files in os.walk(path):
        for f in files:
            try:
                total += os.path.getsize(os.path.join(dirpath, f))
            except OSError:
                pass
    return total


def read(path):
    try:
        with open(path, errors="replace") as f:
            return f.read()
    except OSError:
        return ""


def game_cycles(csv_path):
    """Server cycles (simulation steps, including the stopped clock before kick-off) from the CSV trace."""
    last = 0
    try:
        with open(csv_path, newline="") as f:
            for row in csv.DictReader(f):
                last = int(row["cycle"])
    except (OSError, KeyError, ValueError):
        pass
    return last


def check_players(out):
    """Problems found in the 22 player logs (empty list = fine)."""
    problems = []
    logs = sorted(glob.glob(os.path.join(out, "left", "*.log")) + glob.glob(os.path.join(out, "right", "*.log")))
    if len(logs) != 22:
        problems.append(f"{len(logs)} player logs, expected 22")
    for path in logs:
        name = os.path.basename(path)
        text = read(path)
        connects = text.count("connected as ")
        if connects != 1:
            problems.append(f"{name}: connected {connects} times")
        if "reconnect" in text:
            problems.append(f"{name}: reconnected")
        errors = re.findall(r"server error: (\S+)", text)
        if errors:
            problems.append(f"{name}: (error ...) from the server: {', '.join(sorted(set(errors)))}")
        ends = re.findall(r"exit (\d+): ?(.*)", text)
        if not ends:
            problems.append(f"{name}: no exit line (killed or still running)")
        elif ends[-1][0] != "0":
            problems.append(f"{name}: exit {ends[-1][0]}: {ends[-1][1].strip()}")
        if CRASH.search(text):
            problems.append(f"{name}: crash message")
    return problems


def check_crashes(out):
    problems = []
    for f in ("server.log", "left.log", "right.log"):
        m = CRASH.search(read(os.path.join(out, f)))
        if m:
            problems.append(f"{f}: crash message '{m.group(0)}'")
    for core in glob.glob(os.path.join(out, "**", "core*"), recursive=True) + glob.glob(os.path.join(ROOT, "core*")):
        problems.append(f"core file {core}")
    return problems


def stop(proc):
    """SIGTERM to match.sh (its trap stops server and teams), SIGKILL to its group after 5 s."""
    try:
        proc.send_signal(signal.SIGTERM)
        proc.wait(timeout=5)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    except ProcessLookupError:
        pass


class Stop(Exception):
    """SIGINT / SIGTERM: end the soak after stopping the running match."""


def on_signal(signum, frame):
    raise Stop()


def play(i, left, right, a):
    """One match: returns dict(result, goals, cycles, wall, problems)."""
    out = os.path.join(a.out, f"{i:03d}-{left}-vs-{right}")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    cmd = ["bash", os.path.join(ROOT, "tools/match.sh"), "--left", left, "--right", right,
           "--half-time", str(a.half_time), "--seed", str(i), "--out", out, "--port", str(a.port)]
    start = time.monotonic()
    with open(os.path.join(out, "match.stdout"), "w") as so, open(os.path.join(out, "match.stderr"), "w") as se:
        proc = subprocess.Popen(cmd, stdout=so, stderr=se, start_new_session=True)
        size, last_change, stalled = -1, start, False
        try:
            while proc.poll() is None:
                time.sleep(0.5)
                s = tree_size(out)
                now = time.monotonic()
                if s != size:
                    size, last_change = s, now
                elif now - last_change > a.stall:
                    stalled = True
                    stop(proc)
                    break
        except Stop:
            stop(proc)
            raise
    wall = time.monotonic() - start
    problems = []
    if stalled:
        problems.append(f"stuck: no progress for {a.stall:.0f} s (watchdog stopped the match)")
    elif proc.returncode != 0:
        err = read(os.path.join(out, "match.stderr")).strip().splitlines()
        problems.append(f"match.sh exit {proc.returncode}: {err[0] if err else ''}")
    server_log = read(os.path.join(out, "server.log"))
    m = RESULT.search(server_log)
    if not m:
        problems.append("no result line in server.log")
    joined = len(re.findall(r"^A new \(v\d+\) player \(\S+ \d+\) connected\.$", server_log, re.M))
    if joined != 22:
        problems.append(f"server saw {joined} players connect, expected 22")
    if "reconnected." in server_log:
        problems.append("server saw a reconnect")
    problems += check_players(out) + check_crashes(out)
    goals = (int(m.group(2)), int(m.group(3))) if m else (0, 0)
    return {"dir": out, "result": m.group(0) if m else "-", "goals": goals,
            "cycles": game_cycles(os.path.join(out, "match.csv")), "wall": wall, "problems": problems}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("-n", type=int, default=100, help="matches (default 100)")
    ap.add_argument("--half-time", type=int, default=30, help="seconds of game time per half (default 30)")
    ap.add_argument("--pairs", default="learned:static,learned:sbsp",
                    help="LEFT:RIGHT formation kinds, comma separated, played in turn")
    ap.add_argument("--stall", type=float, default=30.0, help="watchdog: seconds without progress (default 30)")
    ap.add_argument("--port", type=int, default=6150, help="fs_server port (uses PORT..PORT+2)")
    ap.add_argument("--out", default="out/soak")
    ap.add_argument("--keep-all", action="store_true", help="keep the directories of passed matches too")
    a = ap.parse_args()
    pairs = [p.split(":") for p in a.pairs.split(",")]
    if a.n < 1 or a.half_time < 1 or a.stall <= 0 or any(len(p) != 2 or not all(p) for p in pairs):
        print("soak: need -n >= 1, --half-time >= 1, --stall > 0, --pairs LEFT:RIGHT[,...]", file=sys.stderr)
        return 2
    os.makedirs(a.out, exist_ok=True)
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    t0 = time.monotonic()
    rows = []
    stopped = False
    try:
        for i in range(1, a.n + 1):
            left, right = pairs[(i - 1) % len(pairs)]
            r = play(i, left, right, a)
            rows.append(r)
            status = "ok" if not r["problems"] else "FAIL: " + "; ".join(r["problems"][:4])
            print(f"  match {i:3d}/{a.n}: {r['result']:<36} {r['cycles']:5d} cycles {r['wall']:5.1f} s  {status}",
                  flush=True)
            if r["problems"]:
                print(f"    kept: {r['dir']}", flush=True)
            elif not a.keep_all:
                shutil.rmtree(r["dir"], ignore_errors=True)
    except Stop:
        stopped = True
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    wall = sum(r["wall"] for r in rows) if stopped else time.monotonic() - t0
    failed = [(i + 1, r) for i, r in enumerate(rows) if r["problems"]]
    if stopped:
        print(f"\nstopped after {len(rows)} of {a.n} matches (the interrupted one is not counted)")
    cycles = sum(r["cycles"] for r in rows)
    gl = sum(r["goals"][0] for r in rows); gr = sum(r["goals"][1] for r in rows)
    print(f"\n| matches | failed | goals (left-right) | server cycles | wall s | cycles/s (wall) |")
    print(f"|---|---|---|---|---|---|")
    print(f"| {len(rows)} | {len(failed)} | {gl + gr} ({gl}-{gr}) | {cycles} | {wall:.0f} | {cycles / max(wall, 1e-9):.0f} |")
    for i, r in failed:
        print(f"failed match {i}: {r['dir']}: {'; '.join(r['problems'])}")
    return 1 if failed else 3 if stopped else 0


if __name__ == "__main__":
    sys.exit(main())
