#!/usr/bin/env python3
"""End-to-end tests of `coral plot`. argv: CORAL_BINARY DATA_DIR."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import PNG_MAGIC, coral  # noqa: E402


class Plot(unittest.TestCase):
    def test_every_kind_of_run_folder(self):
        with tempfile.TemporaryDirectory() as tmp:
            for algo in ("cq", "maac"):
                coral("marl", "train", "--algo", algo, "--episodes", "400", "--seeds", "2", "--out",
                      os.path.join(tmp, algo))
            fig = os.path.join(tmp, "fig3_2.png")
            self.assertIn("2 curve(s)", coral("plot", os.path.join(tmp, "cq"), os.path.join(tmp, "maac"),
                                               "--out", fig).stdout)
            self.assertEqual(open(fig, "rb").read(8), PNG_MAGIC)
            one_seed = os.path.join(tmp, "seed.svg")
            coral("plot", os.path.join(tmp, "maac", "seed-1"), "--out", one_seed)
            self.assertIn("<svg", open(one_seed).read(300))
            coral("grid", "learn", "--algo", "q-learning", "--episodes", "2000", "--out", os.path.join(tmp, "q"))
            coral("plot", os.path.join(tmp, "q"), "--out", os.path.join(tmp, "q.png"))
            coral("grid", "learn", "--algo", "linear-sarsa", "--episodes", "2000", "--out", os.path.join(tmp, "ls"))
            self.assertIn("histogram", coral("plot", os.path.join(tmp, "ls"), "--out",
                                             os.path.join(tmp, "ls.png")).stdout)
            for name in ("q.png", "ls.png"):
                self.assertEqual(open(os.path.join(tmp, name), "rb").read(8), PNG_MAGIC)
            # Mixed kinds, a missing folder, a bad extension: wrong arguments.
            for args in ((os.path.join(tmp, "q"), os.path.join(tmp, "cq")),
                         (os.path.join(tmp, "nothing"),)):
                self.assertEqual(coral("plot", *args, "--out", os.path.join(tmp, "x.png"), check=False).returncode, 2)
            self.assertEqual(coral("plot", os.path.join(tmp, "q"), "--out", os.path.join(tmp, "x.jpg"),
                                   check=False).returncode, 2)

    def test_learning_curves_of_mpe_training_runs(self):
        with tempfile.TemporaryDirectory() as tmp:
            runs = []
            for algo, seed in (("iql", "0"), ("iql", "1"), ("vdn", "0")):
                runs.append(os.path.join(tmp, algo + seed))
                coral("mpe", "train", "--algo", algo, "--agents", "2", "--steps", "3000", "--envs",
                      "4", "--seed", seed, "--out", runs[-1], "--json")
            for x, name in (("env-steps", "steps.png"), ("wall-time", "wall.svg")):
                out = coral("plot", *runs, "--x", x, "--out", os.path.join(tmp, name)).stdout
                self.assertIn("2 learning curve(s) from 3 run folder(s)", out)
            self.assertEqual(open(os.path.join(tmp, "steps.png"), "rb").read(8), PNG_MAGIC)
            with open(os.path.join(tmp, "wall.svg")) as f:
                self.assertIn("<svg", f.read(300))
            # A metrics.csv without a return column, and a folder of another command: named.
            with open(os.path.join(runs[2], "metrics.csv"), "w") as f:
                f.write("env_steps,loss\n1,2\n")
            r = coral("plot", runs[2], "--out", os.path.join(tmp, "x.png"), check=False)
            self.assertEqual(r.returncode, 1)
            self.assertIn("no mean_return column", r.stderr)
            coral("marl", "train", "--algo", "cq", "--episodes", "200", "--seeds", "1", "--out",
                  os.path.join(tmp, "cq"))
            r = coral("plot", runs[0], os.path.join(tmp, "cq"), "--out", os.path.join(tmp, "x.png"),
                      check=False)
            self.assertEqual(r.returncode, 2)
            self.assertIn("not a run folder of coral mpe train", r.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
