#!/usr/bin/env python3
"""tools/defence_stats.py: how the left team defends in full matches, from the series that tools/series.py kept.

For each series label (folders OUT/LABEL-N or OUT/LABEL/LABEL-N with the game log match.rcg and the left team's --trace files) it
prints one row. The shot of each goal against is the scorer's team's last kick in the 40 cycles before it; at that
kick it measures the shot's distance to our goal centre, the distance of our nearest field player to the ball, how
many of our field players are goal-side of the ball (smaller x) and how many stand in the triangle between the
ball and our posts. Over the play-on cycles with the ball in our box's width of the pitch (x < -30), it measures
how far our field players are from the target their trace names, and how far that target moves from one cycle to
the next. Medians over the shots and over the player-cycles; the left team is the one measured.
"""
import argparse
import glob
import math
import os
import re
import statistics
import sys

SHOW = re.compile(r"^\(show (\d+) ")
BALL = re.compile(r"\(\(b\) ([-\d.e]+) ([-\d.e]+) ([-\d.e]+) ([-\d.e]+)\)")
PLAYER = re.compile(r"\(\((l|r) (\d+)\) \d+ (0x[0-9a-f]+) ([-\d.e]+) ([-\d.e]+)")
KICK = 0x2  # rcssserver player state flag of a kick done this cycle
GOAL_X, POST_Y = -52.5, 7.01
OPEN_PLAY = {"normal", "attack", "defense", "mark", "run_away"}


def read_log(path):
    """Per show: (time, ball (x, y), {(side, unum): (x, y)}, set of kickers); goal_r show indices, play_on
    times, and whether the match reached time_over."""
    shows, goals_against, mode, over = [], [], "before_kick_off", False
    play_on = set()
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("(playmode "):
                parts = line.split()
                mode = parts[2].rstrip(")")
                if mode == "goal_r":
                    goals_against.append(len(shows))
                over = over or mode == "time_over"
                continue
            m = SHOW.match(line)
            if not m:
                continue
            b = BALL.search(line)
            if not b:
                continue
            players, kickers = {}, set()
            for side, unum, state, x, y in PLAYER.findall(line):
                key = (side, int(unum))
                players[key] = (float(x), float(y))
                if int(state, 16) & KICK:
                    kickers.add(key)
            t = int(m.group(1))
            shows.append((t, (float(b.group(1)), float(b.group(2))), players, kickers))
            if mode == "play_on":
                play_on.add(t)
    return shows, goals_against, play_on, over


def in_shot_triangle(p, ball):
    a, b, c = ball, (GOAL_X, -POST_Y), (GOAL_X, POST_Y)

    def cross(o, q, r):
        return (q[0] - o[0]) * (r[1] - o[1]) - (q[1] - o[1]) * (r[0] - o[0])

    d1, d2, d3 = cross(a, b, p), cross(b, c, p), cross(c, a, p)
    return not ((d1 < 0 or d2 < 0 or d3 < 0) and (d1 > 0 or d2 > 0 or d3 > 0))


def shot_scenes(shows, goals_against):
    for g in goals_against:
        for i in range(g - 1, max(-1, g - 41), -1):
            if any(k[0] == "r" for k in shows[i][3]):
                _, ball, players, _ = shows[i]
                ours = [p for (s, u), p in players.items() if s == "l" and u != 1]
                if ours:
                    yield (math.hypot(ball[0] - GOAL_X, ball[1]), min(math.dist(p, ball) for p in ours),
                           sum(p[0] < ball[0] for p in ours), sum(in_shot_triangle(p, ball) for p in ours))
                break


def target_lag(folder, shows, play_on):
    by_time = {t: (ball, players) for t, ball, players, _ in shows}
    lag, moves = [], []
    for trace in glob.glob(os.path.join(folder, "left", "*.trace.csv")):
        last = None
        with open(trace) as f:
            for row in f:
                r = row.strip().split(",")
                if len(r) < 10 or not r[0].isdigit() or r[2] == "1":
                    continue
                t, unum, target = int(r[0]), int(r[2]), (float(r[4]), float(r[5]))
                seen = by_time.get(t)
                if t not in play_on or seen is None or r[3] not in OPEN_PLAY or seen[0][0] >= -30.0:
                    last = None
                    continue
                me = seen[1].get(("l", unum))
                if me:
                    lag.append(math.dist(me, target))
                if last and last[0] == t - 1:
                    moves.append(math.dist(last[1], target))
                last = (t, target)
    return lag, moves


def median(v):
    return f"{statistics.median(v):.1f}" if v else "-"


def series_row(out, label):
    n = against = 0
    scenes, lag, moves = [], [], []
    folders = glob.glob(os.path.join(out, f"{label}-*")) or glob.glob(os.path.join(out, label, f"{label}-*"))
    for folder in sorted(folders):
        log = os.path.join(folder, "match.rcg")
        if not os.path.exists(log):
            continue
        shows, goals_against, play_on, over = read_log(log)
        if not over:
            continue  # unfinished match
        n += 1
        against += len(goals_against)
        scenes += list(shot_scenes(shows, goals_against))
        l, m = target_lag(folder, shows, play_on)
        lag += l
        moves += m
    if n == 0:
        return None
    col = list(zip(*scenes)) if scenes else [[], [], [], []]
    return (f"| {label} | {n} | {against / n:.2f} | {median(col[0])} | {median(col[1])} | {median(col[2])} | "
            f"{sum(col[3]) / max(len(col[3]), 1):.2f} | {median(lag)} | {median(moves)} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="the --out folder of tools/series.py")
    ap.add_argument("labels", nargs="+", help="series labels (tools/series.py --label)")
    args = ap.parse_args()
    print("| series | matches | goals against | shot distance (m) | nearest defender at the shot (m) | "
          "defenders goal-side of the ball | defenders in the shot triangle (mean) | "
          "distance to target, ball at x < -30 (m) | target move per cycle (m) |")
    print("|---|---|---|---|---|---|---|---|---|")
    missing = 0
    for label in args.labels:
        row = series_row(args.out, label)
        if row is None:
            print(f"defence_stats.py: no finished match for {label} in {args.out}", file=sys.stderr)
            missing += 1
        else:
            print(row)
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
