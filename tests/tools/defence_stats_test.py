#!/usr/bin/env python3
"""tools/defence_stats.py on a made-up match: the shot scene of a goal against (distance, nearest defender, goal-side
and shot-triangle counts) and the players' distance to their traced targets with the ball deep in our half; an
unfinished match is not counted."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOL = os.path.join(ROOT, "tools", "defence_stats.py")


def show(t, ball, players):
    """players: (side, unum, state, x, y)."""
    parts = [f"(show {t} ((b) {ball[0]} {ball[1]} 0 0)"]
    for side, unum, state, x, y in players:
        parts.append(f"(({side} {unum}) 0 {state:#x} {x} {y} 0 0 0 0 (v h 90) (s 8000 1 1 130600))")
    return " ".join(parts) + ")\n"


def make_match(folder, finished=True):
    os.makedirs(os.path.join(folder, "left"))
    with open(os.path.join(folder, "match.rcg"), "w") as f:
        f.write("ULG6\n(playmode 1 play_on)\n")
        for t in range(1, 11):
            kick = 0x3 if t == 8 else 0x1  # their 9 shoots at cycle 8 from (-40, 0)
            f.write(show(t, (-40.0 if t <= 8 else -40.0 - 3 * (t - 8), 0.0),
                         [("l", 1, 0x9, -50.0, 0.0), ("l", 2, 0x1, -45.0, 1.0), ("l", 3, 0x1, -38.0, 5.0),
                          ("l", 4, 0x1, -36.0, -4.0), ("r", 9, kick, -39.5, 0.0)]))
        f.write("(playmode 11 goal_r)\n")
        if finished:
            f.write("(playmode 12 time_over)\n")
    with open(os.path.join(folder, "left", "FS_A_2.trace.csv"), "w") as f:
        f.write("cycle,side,unum,context,target_x,target_y,mark_side,mark_unum,leader,intent,command\n")
        for t in range(1, 9):  # 2 stands 2 m from his target, which moves 0.5 m a cycle from cycle 7 on
            f.write(f"{t},l,2,mark,{-45.0 + 0.5 * max(0, t - 6)},-1.0,,,,position,dash\n")


class DefenceStatsTest(unittest.TestCase):
    def test_shot_scene_and_target_distance(self):
        with tempfile.TemporaryDirectory() as d:
            make_match(os.path.join(d, "s-1"))
            make_match(os.path.join(d, "s-2"), finished=False)
            r = subprocess.run([sys.executable, TOOL, "--out", d, "s"], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            row = r.stdout.strip().splitlines()[-1].split("|")[1:-1]
            cells = [c.strip() for c in row]
            # one finished match with one goal against; the shot from 12.5 m, our 2 nearest at 5.1 m, only he
            # goal-side and in the triangle; 2 m from his target at first, the target moves 0 or 0.5 m a cycle
            self.assertEqual(cells[:3], ["s", "1", "1.00"])
            self.assertEqual(cells[3], "12.5")
            self.assertEqual(cells[4], "5.1")
            self.assertEqual(cells[5], "1.0")
            self.assertEqual(cells[6], "1.00")
            self.assertEqual(cells[7], "2.0")
            self.assertEqual(cells[8], "0.0")

    def test_no_finished_match_is_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            make_match(os.path.join(d, "s-1"), finished=False)
            r = subprocess.run([sys.executable, TOOL, "--out", d, "s"], capture_output=True, text=True)
            self.assertEqual(r.returncode, 1)
            self.assertIn("no finished match for s", r.stderr)


if __name__ == "__main__":
    unittest.main()
