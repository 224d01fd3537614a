#!/usr/bin/env python3
"""tools/marking_stats.py: marking in full matches, from the series that tools/series.py kept.

For each series label (folders OUT/LABEL-N with server.log, match.csv and the left team's --trace files) it prints
one row: results, the share of the left players' cycles in the mark context, the cycles in which somebody marks,
double marks per such cycle (opponents marked by two or more of ours) and the share of the opponents in our half
(true positions from match.csv, field players only) that somebody marks. The left team is the one measured.
"""
import argparse
import collections
import csv
import glob
import os
import sys


def series_row(out, label):
    tot = ctx = gf = ga = w = d = l = n = mcyc = dbl = opp_in = opp_marked = 0
    for folder in sorted(glob.glob(os.path.join(out, f"{label}-*"))):
        try:
            with open(os.path.join(folder, "server.log")) as f:
                score = f.read().split("Score: ")[1].split("\n")[0]
            a, b = (int(x) for x in score.split(" - "))
        except (OSError, IndexError, ValueError):
            continue  # unfinished match
        n += 1
        gf += a
        ga += b
        w += a > b
        d += a == b
        l += a < b
        marks = collections.defaultdict(list)  # server time -> opponent unums marked
        for trace in glob.glob(os.path.join(folder, "left", "*.trace.csv")):
            with open(trace) as f:
                for r in csv.DictReader(f):
                    tot += 1
                    ctx += r["context"] == "mark"
                    if r["mark_unum"]:
                        marks[int(r["cycle"])].append(int(r["mark_unum"]))
        play_on = {}
        with open(os.path.join(folder, "match.csv")) as f:
            for r in csv.DictReader(f):
                if r["playmode"] == "play_on":
                    play_on[int(r["time"])] = r
        for cycle, marked in marks.items():
            mcyc += 1
            count = collections.Counter(marked)
            dbl += sum(1 for v in count.values() if v > 1)
            r = play_on.get(cycle)
            if r is None:
                continue
            for k in range(2, 12):
                x = r[f"r{k}_x"]
                if x and float(x) < 0.0:
                    opp_in += 1
                    opp_marked += k in count
    if n == 0:
        return None
    return (f"| {label} | {n} | {w}-{d}-{l} | {gf} | {ga} | {100 * ctx / max(tot, 1):.2f} % | {mcyc} | "
            f"{dbl / max(mcyc, 1):.3f} | {100 * opp_marked / max(opp_in, 1):.1f} % |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="the --out folder of tools/series.py")
    ap.add_argument("labels", nargs="+", help="series labels (tools/series.py --label)")
    args = ap.parse_args()
    print("| series | matches | won-drawn-lost | goals for | goals against | mark context (player-cycles) | "
          "marking cycles | double marks per marking cycle | opponents in our half marked |")
    print("|---|---|---|---|---|---|---|---|---|")
    missing = 0
    for label in args.labels:
        row = series_row(args.out, label)
        if row is None:
            print(f"marking_stats.py: no finished match for {label} in {args.out}", file=sys.stderr)
            missing += 1
        else:
            print(row)
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
