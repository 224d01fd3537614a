#!/usr/bin/env python3
"""Expert snapshot generator: writes formations/data/<context>.csv for every context of formations/contexts.json.

We cannot drag players in a GUI here, so the expert's placements are written down as explicit rules per role
and context (below) and evaluated at seeded random ball positions over the region where the context happens.
A small placement noise (sigma 0.4 m, a careful human's drag error) is added; the "novice" set of the normal
context uses ~3x the error, lazy placements (players left where they were in the previous snapshot) and drops
the structural rules (cover, holding midfielder, offside-trap line, near-side overload).

Frame: rcssserver's global frame seen from our side: we attack toward +x, our goal centre at (-52.5, 0),
+y toward the bottom touch line. Roles (same numbering as the project's SBSP/static 4-4-2):
  1 goalie, 2/3 centre backs (2 on the -y side), 4/5 full backs (4 on -y), 6 holding midfielder,
  7 central midfielder, 8/9 wide midfielders (8 on -y), 10/11 forwards (10 on -y).

Usage: tools/make_snapshots.py [--out formations/data] [--seed 2026]
Output format: snapshot CSV `ball_x,ball_y,p1_x,p1_y,...,p11_x,p11_y` (docs/modules/learn.md).
"""
import argparse
import math
import os
import random
import sys
import tempfile

GOAL_X = -52.5
HALF_L, HALF_W = 52.5, 34.0
PX, PY = 51.0, 32.5          # players are kept inside this box
KICK_DIST = 9.15             # opponents' set plays: stay this far from the ball (rcssserver's rule)
EXPERT_SIGMA = 0.4           # m, placement noise of the expert
NOVICE_SIGMA = 1.2           # m, ~3x the expert's


def clamp(v, lo, hi):
    return max(lo, min(hi, v))


def side(by):
    """+1 when the ball is on the +y half, -1 otherwise (ties to +1)."""
    return 1.0 if by >= 0 else -1.0


def goalie(bx, by, depth_max=5.0):
    """On the segment ball -> own goal centre, further out the closer the ball is (narrows the angle)."""
    dx, dy = bx - GOAL_X, by
    d = math.hypot(dx, dy)
    if d < 1e-6:
        return (GOAL_X + 1.0, 0.0)
    r = clamp(1.0 + 0.06 * (d - 10.0), 1.0, depth_max) if d > 10 else clamp(d * 0.3, 0.5, 1.0)
    return (GOAL_X + dx / d * r, clamp(dy / d * r, -6.5, 6.5))


def shape(bx, by, ctx, structured=True):
    """The 11 positions for an open-play context (normal, attack, defense, mark, run_away)."""
    s = side(by)
    p = [None] * 12
    # --- parameters per context: line height from the ball x, widths, gaps between lines
    if ctx == "attack":
        line = clamp(-8.0 + 0.55 * bx, -30.0, 18.0)
        back_w, mid_w, fwd_w = 19.0, 26.0, 9.0
        gap_dm, gap_mid, fwd_x = 9.0, 16.0, clamp(bx + 10.0, -5.0, 44.0)
        shift_back, shift_mid = 0.35, 0.45
    elif ctx == "defense":
        line = clamp(-22.0 + 0.5 * bx, -44.0, -10.0)
        back_w, mid_w, fwd_w = 13.0, 15.0, 6.0
        gap_dm, gap_mid, fwd_x = 6.0, 10.0, clamp(line + 26.0, -20.0, 8.0)
        shift_back, shift_mid = 0.55, 0.6
    elif ctx == "mark":
        line = clamp(-30.0 + 0.4 * bx, -46.0, -24.0)
        back_w, mid_w, fwd_w = 11.0, 12.0, 6.0
        gap_dm, gap_mid, fwd_x = 5.0, 9.0, clamp(line + 24.0, -25.0, -2.0)
        shift_back, shift_mid = 0.6, 0.65
    elif ctx == "run_away":
        # an opponent with the ball broke through: everybody sprints goal-side of the ball
        line = clamp(bx - 9.0, -47.0, -15.0)
        back_w, mid_w, fwd_w = 9.0, 12.0, 8.0
        gap_dm, gap_mid, fwd_x = 4.0, 8.0, clamp(bx - 4.0, -40.0, -5.0)
        shift_back, shift_mid = 0.7, 0.7
    else:  # normal
        line = clamp(-17.0 + 0.55 * bx, -40.0, 4.0)
        back_w, mid_w, fwd_w = 16.0, 20.0, 8.0
        gap_dm, gap_mid, fwd_x = 7.0, 13.0, clamp(0.55 * bx + 10.0, -12.0, 38.0)
        shift_back, shift_mid = 0.45, 0.5
    if structured and ctx != "attack":
        # cover behind the ball: the back line stays at least 4 m goal-side of the ball
        line = min(line, bx - 4.0)
    line = max(line, -47.0)
    # --- back four: a flat line shifted toward the ball side
    cy = clamp(shift_back * by, -12.0, 12.0)
    ys = [cy - back_w, cy - back_w * 0.33, cy + back_w * 0.33, cy + back_w]
    xs = [line] * 4
    if structured:
        # near-side full back steps toward a wide ball, far-side full back tucks in and drops (cover)
        near, far = (3, 0) if s > 0 else (0, 3)
        if abs(by) > 12:
            xs[near] += 2.5
            ys[near] += s * 3.0
            xs[far] -= 2.0
            ys[far] += s * 4.0
    if ctx == "attack" and abs(by) > 10:
        # the ball-side full back overlaps (width in attack)
        near = 3 if s > 0 else 0
        xs[near] = clamp(bx - 6.0, line, 30.0)
        ys[near] = s * 29.0
    for unum, i in ((4, 0), (2, 1), (3, 2), (5, 3)):
        p[unum] = (xs[i], ys[i])
    # --- holding midfielder: on the segment ball -> goal centre, between the back line and the ball
    if structured:
        hx = clamp(min(line + gap_dm, bx - 3.0), line + 2.0, 40.0)
        t = clamp((hx - GOAL_X) / (bx - GOAL_X), 0.0, 1.0) if bx - GOAL_X > 1.0 else 0.0
        p[6] = (hx, clamp(by * t, -20.0, 20.0))
    else:
        p[6] = (line + gap_dm, 0.4 * by - 5.0)
    # --- midfield: central mid toward the ball, wide mids with near-side overload
    mx = line + gap_mid
    my = clamp(shift_mid * by, -14.0, 14.0)
    p[7] = (clamp(min(mx + 2.0, bx + 6.0) if ctx != "attack" else mx + 3.0, -45.0, 42.0), my + 4.0 * (1 if structured else 0))
    w8 = (my - mid_w, mx)
    w9 = (my + mid_w, mx)
    if ctx == "attack":
        w8 = (-28.0 + 0.15 * by, mx + 4.0)  # width in attack: wingers near the touch lines
        w9 = (28.0 + 0.15 * by, mx + 4.0)
    p[8] = (w8[1], w8[0])
    p[9] = (w9[1], w9[0])
    if structured and abs(by) > 8:
        # near-side overload: the ball-side wide mid closes in on the ball, the far one narrows
        n, f = (9, 8) if s > 0 else (8, 9)
        nx, ny = p[n]
        p[n] = (nx + 0.35 * (bx - nx), ny + 0.35 * (by - ny))
        fx, fy = p[f]
        p[f] = (fx - 1.5, fy + s * 5.0)
    # --- forwards: one shows for the ball, the other holds the depth
    fy = clamp(0.35 * by, -12.0, 12.0)
    p[10] = (fwd_x, fy - fwd_w)
    p[11] = (fwd_x, fy + fwd_w)
    if structured:
        n = 11 if s > 0 else 10
        nx, ny = p[n]
        p[n] = (nx - 3.0, ny + 0.3 * (by - ny))
    if ctx == "run_away":
        # everybody goal-side: nobody stays more than 12 m in front of the ball
        for u in range(2, 12):
            x, y = p[u]
            p[u] = (min(x, bx + (12.0 if u >= 10 else 2.0)), y)
    p[1] = goalie(bx, by)
    return p


def keep_away(p, bx, by, dist=KICK_DIST + 0.5, skip=()):
    """Opponents' set play: push every field player out of the circle of `dist` around the ball."""
    for u in range(2, 12):
        if u in skip:
            continue
        x, y = p[u]
        dx, dy = x - bx, y - by
        d = math.hypot(dx, dy)
        if d < dist:
            if d < 1e-6:
                dx, dy, d = -1.0, 0.0, 1.0
            p[u] = (bx + dx / d * dist, by + dy / d * dist)
    return p


def nearest(p, bx, by, candidates):
    return min(candidates, key=lambda u: math.hypot(p[u][0] - bx, p[u][1] - by))


def kicker_at_ball(p, bx, by, candidates):
    """The nearest candidate takes the kick: 1 m behind the ball (own-goal side, inside the field)."""
    k = nearest(p, bx, by, candidates)
    ky = by - 1.0 * side(by) if abs(by) > 30 else by
    p[k] = (bx - 0.8 if bx > -50 else bx + 0.8, ky)
    return k


def set_play(bx, by, ctx):
    s = side(by)
    if ctx == "kick_off":
        # own half, outside the centre circle except the kicker (11) and 10 just beside him
        p = [None,
             (-49.5, 0.0), (-26.0, -6.0), (-26.0, 6.0), (-24.0, -20.0), (-24.0, 20.0), (-16.0, 0.0),
             (-11.0, 5.0), (-10.0, -22.0), (-10.0, 22.0), (-0.4, -7.5), (-0.4, 0.0)]
        # the kicker stands just behind the ball, the rest follow a tiny ball offset (the referee places it)
        p = [None] + [(x + 0.3 * bx, y + 0.3 * by) if u not in (1,) else (x, y) for u, (x, y) in enumerate(p[1:], 1)]
        p[11] = (min(bx - 0.4, -0.2), by)
        return p
    if ctx == "kick_in_ours":
        p = shape(bx, by, "attack")
        k = kicker_at_ball(p, bx, by, (4, 5, 8, 9) if bx < 20 else (8, 9, 10, 11))
        # two short options 8-12 m from the ball, inside the field
        opts = [u for u in (7, 11 if s > 0 else 10) if u != k]
        for k, u in enumerate(opts):
            p[u] = (clamp(bx + (8.0 if k == 0 else -4.0), -48.0, 48.0), by - s * (9.0 if k == 0 else 12.0))
        return p
    if ctx == "kick_in_theirs":
        p = shape(bx, by, "defense" if bx < 10 else "normal")
        return keep_away(p, bx, by)
    if ctx == "corner_ours":
        p = [None] * 12
        k = 9 if s > 0 else 8
        p[k] = (bx - 0.5, by - s * 0.5)
        # attackers in the box: near post, far post, penalty spot, edge of the box
        p[10 if s < 0 else 11] = (48.5, s * 4.0)
        p[11 if s < 0 else 10] = (47.0, -s * 4.5)
        p[7] = (41.5, 0.5 * s)
        p[8 if s > 0 else 9] = (43.0, -s * 10.0)
        p[6] = (34.0, s * 6.0)
        # rest defence: full backs on the halfway-side, centre backs at the halfway line
        p[4] = (14.0, -12.0 + 0.0 * s)
        p[5] = (14.0, 12.0)
        p[2] = (0.0, -6.0)
        p[3] = (0.0, 6.0)
        p[1] = (-38.0, 0.0)
        return p
    if ctx == "corner_theirs":
        p = [None] * 12
        p[1] = (-51.5, s * 1.5)
        p[4 if s < 0 else 5] = (-51.0, s * 3.6)    # near post
        p[5 if s < 0 else 4] = (-51.0, -s * 3.6)   # far post
        p[2] = (-47.5, -2.5)
        p[3] = (-47.5, 2.5)
        p[6] = (-44.0, 0.0)
        p[7] = (-40.0, s * 6.0)
        p[9 if s > 0 else 8] = (-47.0, s * 12.0)   # short-corner guard (kept 9.15 m from the ball)
        p[8 if s > 0 else 9] = (-38.0, -s * 12.0)
        p[10 if s > 0 else 11] = (-25.0, s * 10.0)
        p[11 if s > 0 else 10] = (-8.0, -s * 6.0)  # one forward stays up for the counter
        return keep_away(p, bx, by)
    if ctx == "free_kick_ours":
        p = shape(bx, by, "attack" if bx > -10 else "normal")
        cands = (2, 3, 4, 5) if bx < -25 else ((6, 7, 8, 9) if bx < 25 else (7, 8, 9, 10, 11))
        kicker_at_ball(p, bx, by, cands)
        return p
    if ctx == "free_kick_theirs":
        p = shape(bx, by, "defense")
        dg = math.hypot(bx - GOAL_X, by)
        if dg < 35.0:
            # a wall of two on the line ball -> goal centre, 9.65 m from the ball
            ux, uy = (GOAL_X - bx) / dg, -by / dg
            wx, wy = bx + ux * (KICK_DIST + 0.5), by + uy * (KICK_DIST + 0.5)
            p[7] = (wx - uy * 0.6, wy + ux * 0.6)
            p[6] = (wx + uy * 0.6, wy - ux * 0.6)
        return keep_away(p, bx, by, skip=(6, 7) if dg < 35.0 else ())
    if ctx == "goal_kick_ours":
        p = [None] * 12
        p[1] = (bx - 0.5, by)
        p[2] = (-40.0, -14.0)
        p[3] = (-40.0, 14.0)
        p[4] = (-33.0, -28.0)
        p[5] = (-33.0, 28.0)
        p[6] = (-25.0, s * 4.0)
        p[7] = (-12.0, s * 8.0)
        p[8] = (-14.0, -26.0 + (4.0 if s > 0 else 0.0))
        p[9] = (-14.0, 26.0 - (4.0 if s < 0 else 0.0))
        p[10] = (2.0, -10.0)
        p[11] = (2.0, 10.0)
        return p
    if ctx == "goal_kick_theirs":
        p = [None] * 12
        # press high but outside their penalty area (x < 36 or |y| > 20.16)
        p[10] = (35.0, s * 6.0)
        p[11] = (35.0, -s * 10.0)
        p[9 if s > 0 else 8] = (33.0, s * 24.0)
        p[8 if s > 0 else 9] = (24.0, -s * 22.0)
        p[7] = (24.0, s * 4.0)
        p[6] = (14.0, 0.0)
        p[4] = (2.0, -18.0)
        p[5] = (2.0, 18.0)
        p[2] = (-2.0, -6.0)
        p[3] = (-2.0, 6.0)
        p[1] = (-38.0, 0.0)
        return p
    raise ValueError(ctx)


def ball_region(ctx, rng):
    """One ball position where this context happens."""
    u = rng.uniform
    s = rng.choice((-1.0, 1.0))
    if ctx in ("normal",):
        return u(-50, 50), u(-33, 33)
    if ctx == "attack":
        return u(-10, 50), u(-33, 33)
    if ctx == "defense":
        return u(-50, 30), u(-33, 33)
    if ctx == "mark":
        return u(-50, -12), u(-33, 33)
    if ctx == "run_away":
        return u(-45, 10), u(-30, 30)
    if ctx == "kick_off":
        return u(-1.0, 1.0), u(-1.0, 1.0)
    if ctx in ("kick_in_ours", "kick_in_theirs"):
        return u(-50, 50), s * u(33.0, 34.0)
    if ctx == "corner_ours":
        return u(51.0, 52.5), s * u(32.5, 34.0)
    if ctx == "corner_theirs":
        return u(-52.5, -51.0), s * u(32.5, 34.0)
    if ctx in ("free_kick_ours", "free_kick_theirs"):
        return u(-46, 46), u(-32, 32)
    if ctx == "goal_kick_ours":
        return u(-47.5, -46.5), s * u(8.5, 9.7)
    if ctx == "goal_kick_theirs":
        return u(46.5, 47.5), s * u(8.5, 9.7)
    raise ValueError(ctx)


OPEN_PLAY = ("normal", "attack", "defense", "mark", "run_away")
COUNTS = {"normal": 400, "attack": 300, "defense": 300, "mark": 250, "run_away": 250,
          "free_kick_ours": 250, "free_kick_theirs": 250, "kick_in_ours": 200, "kick_in_theirs": 200,
          "kick_off": 100, "corner_ours": 100, "corner_theirs": 100, "goal_kick_ours": 100,
          "goal_kick_theirs": 100}


def positions(ctx, bx, by, structured=True):
    return shape(bx, by, ctx, structured) if ctx in OPEN_PLAY else set_play(bx, by, ctx)


def rows_for(ctx, n, rng, sigma=EXPERT_SIGMA, novice=False):
    rows = []
    prev = None
    for _ in range(n):
        bx, by = ball_region(ctx, rng)
        p = positions(ctx, bx, by, structured=not novice)
        row = [bx, by]
        for u in range(1, 12):
            x, y = p[u]
            if novice and prev is not None and rng.random() < 0.06:
                # lazy: this player was left where he stood in the previous snapshot
                x, y = prev[2 * u], prev[2 * u + 1]
            else:
                sg = sigma if u != 1 else sigma * 0.5
                x, y = x + rng.gauss(0, sg), y + rng.gauss(0, sg)
            row += [clamp(x, -PX, PX), clamp(y, -PY, PY)]
        rows.append(row)
        prev = row
    return rows


def write_csv(path, rows):
    header = ["ball_x", "ball_y"] + [f"p{u}_{c}" for u in range(1, 12) for c in "xy"]
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".tmp_", suffix=".csv")
    with os.fdopen(fd, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(f"{v:.2f}" for v in r) + "\n")
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "..", "formations", "data"))
    ap.add_argument("--seed", type=int, default=2026, help="base seed (each file adds its own offset)")
    ap.add_argument("--scale", type=float, default=1.0, help="multiply every sample count (e.g. 0.25 for tests)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    for k, (ctx, n) in enumerate(COUNTS.items()):
        rng = random.Random(a.seed * 100 + k)
        rows = rows_for(ctx, max(10, int(n * a.scale)), rng)
        write_csv(os.path.join(a.out, ctx + ".csv"), rows)
        print(f"{ctx}: {len(rows)} snapshots")
    n = max(10, int(COUNTS["normal"] * a.scale))
    write_csv(os.path.join(a.out, "normal_expert.csv"), rows_for("normal", n, random.Random(a.seed * 100 + 50)))
    write_csv(os.path.join(a.out, "normal_novice.csv"),
              rows_for("normal", n, random.Random(a.seed * 100 + 51), sigma=NOVICE_SIGMA, novice=True))
    print(f"normal_expert: {n} snapshots\nnormal_novice: {n} snapshots")
    return 0


if __name__ == "__main__":
    sys.exit(main())
