#!/usr/bin/env python3
"""tools/series.py --resume: the seeds already in --out are read, only the missing ones are played (here a
missing build makes that match fail at once, which shows it was tried), and the table counts the read ones."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SERIES = os.path.join(ROOT, "tools", "series.py")


def side(team, goals):
    return {"team": team, "goals": goals, "shots": 2, "shots_on_target": 1, "passes": 10, "passes_completed": 6,
            "possession": 0.5, "fouls": 0, "back_passes": 0}


class ResumeTest(unittest.TestCase):
    def test_only_missing_seeds_are_played(self):
        with tempfile.TemporaryDirectory() as d:
            for seed, (gl, gr) in ((1, (2, 0)), (2, (0, 1))):
                m = os.path.join(d, f"s-{seed}")
                os.makedirs(m)
                with open(os.path.join(m, "stats.json"), "w") as f:
                    json.dump({"result": f"A {gl} - {gr} B", "left": side("A", gl), "right": side("B", gr)}, f)
            env = dict(os.environ, FS_BIN=os.path.join(d, "no-build"))
            r = subprocess.run([sys.executable, SERIES, "-n", "3", "--resume", "--out", d, "--label", "s",
                                "--match-timeout", "60"], capture_output=True, text=True, env=env)
            out = r.stdout + r.stderr
            self.assertIn("2 match(es) already in", out)
            self.assertIn("1 to play", out)
            self.assertRegex(out, r"match   3: FAILED")
            self.assertNotRegex(out, r"match   [12]: FAILED")
            self.assertIn("goals 2 - 1", out)  # the two read matches
            self.assertNotEqual(r.returncode, 0)  # the missing match failed

    def test_first_seed_moves_the_seeds(self):
        with tempfile.TemporaryDirectory() as d:
            for seed in (1, 21, 22):
                m = os.path.join(d, f"s-{seed}")
                os.makedirs(m)
                with open(os.path.join(m, "stats.json"), "w") as f:
                    json.dump({"result": f"A {seed} - 0 B", "left": side("A", seed), "right": side("B", 0)}, f)
            env = dict(os.environ, FS_BIN=os.path.join(d, "no-build"))
            r = subprocess.run([sys.executable, SERIES, "-n", "3", "--first-seed", "21", "--resume", "--out", d,
                                "--label", "s", "--match-timeout", "60"], capture_output=True, text=True, env=env)
            out = r.stdout + r.stderr
            self.assertIn("2 match(es) already in", out)  # 21 and 22; seed 1 is not in 21..23
            self.assertRegex(out, r"match  23: FAILED")
            self.assertIn("goals 43 - 0", out)  # 21 + 22

    def test_resume_and_no_play_exclude_each_other(self):
        r = subprocess.run([sys.executable, SERIES, "--resume", "--no-play"], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("choose one", r.stderr)


if __name__ == "__main__":
    unittest.main()
