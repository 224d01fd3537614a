#!/usr/bin/env python3
"""tools/timing.py on a made-up real-time match: a decision whose command the server logged a cycle late is
counted late, one logged in its own cycle in time, and cycles at a play-mode change do not count."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TIMING = os.path.join(ROOT, "tools", "timing.py")


def run(match_dir, *extra):
    return subprocess.run([sys.executable, TIMING, match_dir, *extra], capture_output=True, text=True)


class TimingTest(unittest.TestCase):
    def make_match(self, d, late_cycle):
        with open(os.path.join(d, "match.rcg"), "w") as f:
            f.write("ULG6\n(playmode 1 kick_off_l)\n(playmode 2 play_on)\n(playmode 40 kick_in_r)\n")
        with open(os.path.join(d, "match.rcl"), "w") as f:
            for t in range(2, 40):
                arrival = t + 1 if t == late_cycle else t
                f.write(f"{arrival},0\tRecv FS_A_7: (dash 80 0)(turn_neck 5)\n")
                f.write(f"{t},0\tRecv OTHER_7: (dash 80 0)\n")  # another team's player 7: not ours
        os.makedirs(os.path.join(d, "left"))
        with open(os.path.join(d, "left", "FS_A_7.trace.csv"), "w") as f:
            f.write("cycle,side,unum,context,target_x,target_y,mark_side,mark_unum,leader,intent,command\n")
            for t in range(2, 40):
                f.write(f"{t},l,7,normal,0,0,,,,position,dash\n")

    def test_late_command_is_counted(self):
        with tempfile.TemporaryDirectory() as d:
            self.make_match(d, late_cycle=20)
            r = run(d)
            # Steady cycles: 3..38 (2 and 39 border a play-mode change): 36 decisions, cycle 20's late.
            self.assertIn("| FS_A 7 | 100.0% | 36 | 35 | 97.22% |", r.stdout, r.stdout + r.stderr)
            self.assertEqual(r.returncode, 1, "below the 99.5 % aim")

    def test_all_in_time(self):
        with tempfile.TemporaryDirectory() as d:
            self.make_match(d, late_cycle=-1)
            r = run(d)
            self.assertIn("| FS_A 7 | 100.0% | 36 | 36 | 100.00% |", r.stdout, r.stdout + r.stderr)
            self.assertEqual(r.returncode, 0)

    def test_missing_text_log_is_a_clear_error(self):
        with tempfile.TemporaryDirectory() as d:
            r = run(d)
            self.assertEqual(r.returncode, 2)
            self.assertIn("match.rcl missing", r.stderr)


if __name__ == "__main__":
    unittest.main()
