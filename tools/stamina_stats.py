#!/usr/bin/env python3
"""Stamina figures of one team from an rcssserver game log (.rcg, ULG6 text): per role group (goalie 1,
defenders 2-5, midfielders 6-9, forwards 10-11, by unum) the mean and minimum stamina, the share of play_on
cycles at or below recover_dec_thr x stamina_max (2400: recovery is then lost for the rest of the half),
the lowest recovery (one value per half, separated at before_kick_off; rcssserver 19's logs go from
the first half's end straight to the second kick-off, so there it is one value for the match), capacity left at the end, and the sprint share: play_on cycles with a dash
of power >= 90. The dash power is rebuilt from the show lines' (s STAMINA EFFORT RECOVERY CAPACITY): a cycle's
regeneration is what the capacity lost, so power = stamina drop + capacity drop (rcssserver 19 charges a
positive dash power whatever its direction).

  tools/stamina_stats.py GAME.rcg [--side l|r] [--threshold 2400]
"""
import argparse
import re
import sys

SHOW = re.compile(r"^\(show (\d+) ")
PLAYER = re.compile(r"\(\((l|r) (\d+)\) [^()]*(?:\([^()]*\)\s*)*?\(s ([-\d.e]+) ([-\d.e]+) ([-\d.e]+) ([-\d.e]+)\)")
PLAYMODE = re.compile(r"^\(playmode (\d+) (\S+)\)")
GROUPS = [("goalie", [1]), ("defenders", [2, 3, 4, 5]), ("midfielders", [6, 7, 8, 9]), ("forwards", [10, 11])]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("rcg")
    ap.add_argument("--side", default="l")
    ap.add_argument("--threshold", type=float, default=2400.0)
    a = ap.parse_args()
    mode = "before_kick_off"
    prev = {}
    st = {u: {"n": 0, "sum": 0.0, "min": 1e9, "low": 0, "sprint": 0, "dash_sum": 0.0, "cap": None,
              "rec": [], "last_rec": None, "last_time": -1} for u in range(1, 12)}
    half_rec = {u: [] for u in range(1, 12)}
    with open(a.rcg, errors="replace") as f:
        for line in f:
            m = PLAYMODE.match(line)
            if m:
                new = m.group(2)
                if new == "before_kick_off" and mode != "before_kick_off":
                    for u in range(1, 12):
                        if st[u]["last_rec"] is not None:
                            half_rec[u].append(st[u]["last_rec"])
                            st[u]["last_rec"] = None
                mode = new
                continue
            m = SHOW.match(line)
            if not m:
                continue
            t = int(m.group(1))
            for pm in PLAYER.finditer(line):
                if pm.group(1) != a.side:
                    continue
                u = int(pm.group(2))
                s, e, r, c = (float(pm.group(i)) for i in range(3, 7))
                d = st[u]
                d["cap"] = c
                if mode == "play_on":
                    d["last_rec"] = r if d["last_rec"] is None else min(d["last_rec"], r)
                if mode == "play_on" and t != d["last_time"]:
                    d["n"] += 1
                    d["sum"] += s
                    d["min"] = min(d["min"], s)
                    if s <= a.threshold:
                        d["low"] += 1
                    if u in prev:
                        ps, pc = prev[u]
                        power = (ps - s) + (pc - c)
                        d["dash_sum"] += max(0.0, power)
                        if power >= 90.0:
                            d["sprint"] += 1
                d["last_time"] = t
                prev[u] = (s, c)
    for u in range(1, 12):
        if st[u]["last_rec"] is not None:
            half_rec[u].append(st[u]["last_rec"])
    print(f"side {a.side}: stamina per role group over the play_on cycles ({a.rcg})")
    print("group        players  mean stamina  min stamina  <=%d share  sprint share  mean dash  lowest recovery        capacity left" % a.threshold)
    for name, us in GROUPS:
        ds = [st[u] for u in us if st[u]["n"] > 0]
        if not ds:
            continue
        n = sum(d["n"] for d in ds)
        mean = sum(d["sum"] for d in ds) / n
        mn = min(d["min"] for d in ds)
        low = sum(d["low"] for d in ds) / n
        sprint = sum(d["sprint"] for d in ds) / n
        dash = sum(d["dash_sum"] for d in ds) / n
        recs = [half_rec[u] for u in us if half_rec[u]]
        k = max(len(x) for x in recs)
        rec = "/".join("%.3f" % (sum(x[i] for x in recs if len(x) > i) / sum(1 for x in recs if len(x) > i))
                       for i in range(k))
        cap = sum(d["cap"] for d in ds) / len(ds)
        print(f"{name:12s} {len(ds):7d}  {mean:12.0f}  {mn:11.0f}  {100 * low:9.1f} %  {100 * sprint:10.1f} %  {dash:9.1f}  {rec:>21s}  {cap:13.0f}")


if __name__ == "__main__":
    sys.exit(main())
