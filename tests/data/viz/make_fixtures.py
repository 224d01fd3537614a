#!/usr/bin/env python3
"""Writes the synthetic viewer fixtures in this folder (deterministic; rerun after changing it):
  synthetic_game.rcg.gz   ULG6, 120 cycles: players orbit their home spots, the ball crosses the field,
                          left 1 and right 1 are goalies, play modes, a goal at cycle 80, a msg line
  synthetic_ulg5.rcg      ULG5 (monitor v4 form: no (fp), 11 counters), 3 cycles, 4 players
  synthetic_trace.csv     fs_sim-style CSV trace of the same 120 cycles (r11 absent)
  synthetic_overlay_a.csv overlay rows for left players 1..6, synthetic_overlay_b.csv for 7..11
"""
import gzip, math, os

HERE = os.path.dirname(os.path.abspath(__file__))
CYCLES = 120
HOME = [(-50, 0), (-36, -20), (-38, -7), (-38, 7), (-36, 20), (-22, -12),
        (-22, 12), (-10, -22), (-8, 0), (-10, 22), (-2, -6)]


def q(v, p=4):
    s = f"{round(v, p):.{p}f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def player(side, unum, t):
    hx, hy = HOME[unum - 1]
    sgn = 1 if side == "l" else -1
    phase = unum * 0.7 + (0 if side == "l" else 1.3)
    r = 0 if unum == 1 else 3.0
    x = sgn * hx + r * math.cos(t / 15 + phase)
    y = sgn * hy + r * math.sin(t / 15 + phase)
    if side == "r":
        y = -y
    body = math.degrees(t / 15 + phase + math.pi / 2) if unum != 1 else (0 if side == "l" else 180)
    body = (body + 180) % 360 - 180
    return x, y, body


def ball(t):
    return -40 + 80 * t / CYCLES, 10 * math.sin(t / 20)


def state(side, unum, t):
    s = 0x1
    if unum == 1:
        s |= 0x8
    if side == "l" and unum == 9 and t % 10 == 0:
        s |= 0x2
    return s


def show6(t):
    bx, by = ball(t)
    parts = [f"(show {t} ((b) {q(bx)} {q(by)} {q(80 / CYCLES)} 0)"]
    for side in "lr":
        for u in range(1, 12):
            x, y, body = player(side, u, t)
            point = " 12.5 -30" if (side == "r" and u == 9) else ""
            focus = " (f l 9)" if (side == "r" and u == 4) else ""
            parts.append(f" (({side} {u}) {u % 18} {hex(state(side, u, t))} {q(x)} {q(y)} 0 0 {q(body, 3)} 0{point}"
                         f" (v h 120) (fp 0 0) (s 8000 1 1 130600){focus} (c 0 0 {t} 0 1 0 0 0 0 0 0 0))")
    return "".join(parts) + ")"


def main():
    lines = ["ULG6", "(server_param (goal_width 14.02))", "(player_param (player_types 18))",
             "(player_type (id 0) (player_speed_max 1.05))",
             "(playmode 0 before_kick_off)", "(team 0 SynthL SynthR 0 0)"]
    for t in range(CYCLES):
        if t == 1:
            lines.append("(playmode 1 kick_off_l)")
        if t == 2:
            lines.append("(playmode 2 play_on)")
        if t == 80:
            lines += ["(playmode 80 goal_l)", "(team 80 SynthL SynthR 1 0)"]
        if t == 82:
            lines.append("(playmode 82 kick_off_r)")
        if t == 84:
            lines.append("(playmode 84 play_on)")
        lines.append(show6(t))
    lines.append('(msg 119 1 "(result 202612140600 SynthL_1-vs-SynthR_0)")')
    with gzip.GzipFile(os.path.join(HERE, "synthetic_game.rcg.gz"), "wb", mtime=0) as f:
        f.write(("\n".join(lines) + "\n").encode())

    v5 = ["ULG5", "(server_param (goal_width 14.02))", "(playmode 0 before_kick_off)",
          "(team 0 Five null 0 0)"]
    for t in range(3):
        bx, by = ball(t)
        s = f"(show {t} ((b) {q(bx)} {q(by)} 0 0)"
        for side, u in (("l", 1), ("l", 2), ("r", 1), ("r", 2)):
            x, y, body = player(side, u, t)
            st = 0 if side == "r" and u == 2 else state(side, u, t)
            s += f" (({side} {u}) 0 {hex(st) if st else '0'} {q(x)} {q(y)} 0 0 {q(body, 3)} 0 (v h 90) (s 8000 1 1) (c 0 0 0 0 0 0 0 0 0 0 0))"
        v5.append(s + ")")
    v5.append("(playmode 2 play_on)")
    with open(os.path.join(HERE, "synthetic_ulg5.rcg"), "w") as f:
        f.write("\n".join(v5) + "\n")

    cols = ["cycle", "time", "playmode", "score_l", "score_r", "ball_x", "ball_y"]
    for side in "lr":
        for u in range(1, 12):
            cols += [f"{side}{u}_x", f"{side}{u}_y"]
    rows = [",".join(cols)]
    for t in range(CYCLES):
        bx, by = ball(t)
        mode = "before_kick_off" if t == 0 else "kick_off_l" if t == 1 else "play_on"
        row = [str(t), str(t), mode, "1" if t >= 80 else "0", "0", q(bx), q(by)]
        for side in "lr":
            for u in range(1, 12):
                if side == "r" and u == 11:
                    row += ["", ""]
                else:
                    x, y, _ = player(side, u, t)
                    row += [q(x), q(y)]
        rows.append(",".join(row))
    with open(os.path.join(HERE, "synthetic_trace.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")

    header = "cycle,side,unum,context,target_x,target_y,mark_side,mark_unum,leader"
    for name, unums in (("a", range(1, 7)), ("b", range(7, 12))):
        rows = [header]
        for t in range(CYCLES):
            bx, _ = ball(t)
            ctx = "defend" if bx < 0 else "attack"
            for u in unums:
                hx, hy = HOME[u - 1]
                tx, ty = hx + 0.3 * (bx + 40), hy * 0.9
                mark = str(12 - u) if 2 <= u <= 5 else ""
                leader = "" if u in (1, 9) else ("1" if u <= 5 else "9")
                rows.append(f"{t},l,{u},{ctx},{q(tx, 2)},{q(ty, 2)},{'r' if mark else ''},{mark},{leader}")
        with open(os.path.join(HERE, f"synthetic_overlay_{name}.csv"), "w") as f:
            f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
