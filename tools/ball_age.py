#!/usr/bin/env python3
"""tools/ball_age.py: how often our players knew where the ball was, from their logs (fs_player --log).

  tools/ball_age.py MATCH_DIR... [--side left|right]

Each fs_player logs at the end of a match the share of its play_on decisions made with a ball estimate younger
than 3 cycles (seen, or heard from a teammate: fs_player --say) and how many teammates' ball messages it took.
Prints per match and overall: the team's share (decisions pooled over the players) and the messages taken.
"""
import argparse
import glob
import os
import re
import sys

LINE = re.compile(r"ball younger than 3 cycles in ([0-9.]+) % of (\d+) play_on decisions \((\d+) heard\)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("match_dirs", nargs="+")
    ap.add_argument("--side", default="left", choices=["left", "right"])
    a = ap.parse_args()
    all_fresh = all_n = all_heard = 0
    for d in a.match_dirs:
        fresh = n = heard = 0
        for log in glob.glob(os.path.join(d, a.side, "*.log")):
            with open(log, errors="replace") as f:
                for line in f:
                    m = LINE.search(line)
                    if m:
                        share, count, h = float(m.group(1)) / 100.0, int(m.group(2)), int(m.group(3))
                        fresh += share * count
                        n += count
                        heard += h
        if n == 0:
            print(f"{d}: no ball-age lines in {a.side}/*.log", file=sys.stderr)
            continue
        print(f"{d}: ball younger than 3 cycles in {fresh / n:.1%} of {n} play_on decisions, {heard} messages taken")
        all_fresh += fresh
        all_n += n
        all_heard += heard
    if all_n == 0:
        return 1
    print(f"all: {all_fresh / all_n:.1%} of {all_n} decisions, {all_heard} messages taken")
    return 0


if __name__ == "__main__":
    sys.exit(main())
