#!/usr/bin/env python3
"""tools/series.py: play N full matches on fs_server with tools/match.sh and print one table.

  tools/series.py --left learned --right static -n 10 [--half-time 300] [--out out/series] [--port 6100]

Per match: the score from fs_server's result line; possession, the share of play_on cycles in which the
player nearest to the ball (from the CSV trace) is the left team's; and each team's mean distance to its
targets: the mean of |true position - target| (metres) over every row of the players' traces
(DIR/{left,right}/*.trace.csv, `fs_player --trace`: the target the player chose that cycle) whose intent is
`position` or `wait` (going to or standing at its formation / marking target, i.e. not chasing, kicking,
catching or searching), goalie included, at the play_on cycles of the server trace (DIR/match.csv: true
positions, joined on game time).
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

def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--left", default="learned")
    ap.add_argument("--right", default="static")
    ap.add_argument("-n", type=int, default=10)
    ap.add_argument("--half-time", type=int, default=300)
    ap.add_argument("--out", default="out/series")
    ap.add_argument("--port", type=int, default=6100)
    a = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    rows = []
    for seed in range(1, a.n + 1):
        out = os.path.join(a.out, f"{a.left}-vs-{a.right}-{seed}")
        r = subprocess.run(["bash", os.path.join(root, "tools/match.sh"), "--left", a.left, "--right", a.right,
                            "--half-time", str(a.half_time), "--seed", str(seed), "--out", out,
                            "--port", str(a.port)], capture_output=True, text=True)
        m = re.search(r"^(\S+) (\d+) - (\d+) (\S+)$", r.stdout, re.M)
        if r.returncode != 0 or not m:
            print(f"series: match {seed} failed (exit {r.returncode}): {r.stderr.strip()[-300:]}", file=sys.stderr)
            return 1
        gf, ga = int(m.group(2)), int(m.group(3))
        pos = possession(os.path.join(out, "match.csv"))
        dist_l, dist_r = target_distance(out, "left"), target_distance(out, "right")
        rows.append((seed, gf, ga, pos, dist_l, dist_r))
        print(f"  match {seed:2d}: {m.group(1)} {gf} - {ga} {m.group(4)}  possession {pos:.0%}  "
              f"distance to targets {dist_l:.2f} / {dist_r:.2f} m", flush=True)
    w = sum(r[1] > r[2] for r in rows); d = sum(r[1] == r[2] for r in rows); l = len(rows) - w - d
    gf = sum(r[1] for r in rows); ga = sum(r[2] for r in rows)
    mean = lambda k: sum(r[k] for r in rows) / len(rows)
    print("| series | matches | won-drawn-lost | goals for | goals against | possession | "
          "distance to targets, left / right (m) |")
    print("|---|---|---|---|---|---|---|")
    print(f"| {a.left} vs {a.right} | {len(rows)} | {w}-{d}-{l} | {gf} | {ga} | "
          f"{mean(3):.0%} | {mean(4):.2f} / {mean(5):.2f} |")
    return 0

if __name__ == "__main__":
    sys.exit(main())
