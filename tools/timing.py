#!/usr/bin/env python3
"""tools/timing.py: did our players' decisions reach the server within the cycle they were made for?

  tools/timing.py MATCH_DIR [--min-share 0.995]

MATCH_DIR is a tools/match.sh --mode realtime directory: the server's text log (match.rcl, every command the
server received with the cycle it arrived in) and our players' traces (left/*.trace.csv, right/*.trace.csv:
one row per decision with the game cycle it was made for and the body command sent). A decision for cycle T is
in time when the server logged that player's body command at T (`T,0 Recv TEAM_UNUM: (dash ...`); one that
arrived in T+1 or later was late, and the server runs it a cycle late or drops it as a second body command.
Only play_on cycles with no play-mode change at T or T+1 count (during stoppages the clock stands still).
Prints one row per player (also the share of steady cycles it decided at all, with or without a body command)
and the team's total; exits 1 when a player's share is below --min-share.
"""
import argparse
import collections
import csv
import glob
import os
import re
import sys

RECV = re.compile(r"^(\d+),(\d+)\tRecv (.+)_(\d+): (.*)$")
PLAYMODE = re.compile(r"^\(playmode (\d+) (\S+)\)")


def steady_play_on(rcg_path):
    """Cycles T in play_on with no play-mode change at T or T+1."""
    changes = []
    with open(rcg_path, errors="replace") as f:
        for line in f:
            m = PLAYMODE.match(line)
            if m:
                changes.append((int(m.group(1)), m.group(2)))
    cycles = set()
    changed_at = {t for t, _ in changes}
    for i, (t, mode) in enumerate(changes):
        if mode != "play_on":
            continue
        end = changes[i + 1][0] if i + 1 < len(changes) else t
        cycles.update(c for c in range(t, end) if c not in changed_at and c + 1 not in changed_at)
    return cycles


def received(rcl_path):
    """(team, unum, cycle) -> body command names the server received in that cycle (stoppage 0)."""
    got = collections.defaultdict(set)
    body = re.compile(r"\((turn|dash|kick|move|catch|tackle)[ )]")
    with open(rcl_path, errors="replace") as f:
        for line in f:
            m = RECV.match(line)
            if not m or m.group(2) != "0":
                continue
            for name in body.findall(m.group(5)):
                got[(m.group(3), int(m.group(4)), int(m.group(1)))].add(name)
    return got


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("match_dir")
    ap.add_argument("--min-share", type=float, default=0.995)
    a = ap.parse_args()
    rcl, rcg = os.path.join(a.match_dir, "match.rcl"), os.path.join(a.match_dir, "match.rcg")
    for p in (rcl, rcg):
        if not os.path.exists(p):
            print(f"timing: {p} missing (play with tools/match.sh --mode realtime)", file=sys.stderr)
            return 2
    steady = steady_play_on(rcg)
    got = received(rcl)
    traces = sorted(glob.glob(os.path.join(a.match_dir, "left", "*.trace.csv")) +
                    glob.glob(os.path.join(a.match_dir, "right", "*.trace.csv")))
    if not traces:
        print(f"timing: no traces under {a.match_dir}/left or right", file=sys.stderr)
        return 2
    print(f"{len(steady)} steady play_on cycles")
    print("| player | cycles decided | decisions with a body command | in time | share | cycles with a body command |")
    print("|---|---|---|---|---|---|")
    worst, total, total_ok = 1.0, 0, 0
    for path in traces:
        team, unum = os.path.basename(path)[: -len(".trace.csv")].rsplit("_", 1)
        unum = int(unum)
        decided = ok = 0
        with open(path, newline="") as f:
            rows = [r for r in csv.DictReader(f) if int(r["cycle"]) in steady]
        if rows and "command" not in rows[0]:
            print(f"timing: {path} has no command column (an older fs_player)", file=sys.stderr)
            return 2
        seen = set()
        for r in rows:
            t = int(r["cycle"])
            if t in seen:
                continue
            seen.add(t)
            if not r["command"]:
                continue
            decided += 1
            ok += r["command"] in got.get((team, unum, t), ())
        share = ok / decided if decided else float("nan")
        if decided:
            worst = min(worst, share)
        total += decided
        total_ok += ok
        print(f"| {team} {unum} | {len(seen) / max(1, len(steady)):.1%} | {decided} | {ok} | {share:.2%} | "
              f"{decided / max(1, len(steady)):.1%} |")
    print(f"| all | | {total} | {total_ok} | {total_ok / max(1, total):.2%} | |")
    print(f"worst player: {worst:.2%} (aim >= {a.min_share:.1%})")
    return 0 if worst >= a.min_share else 1


if __name__ == "__main__":
    sys.exit(main())
