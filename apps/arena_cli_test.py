#!/usr/bin/env python3
"""End-to-end tests of `coral arena ...` (SPEC §4). argv: CORAL_BINARY DATA_DIR."""
import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import DATA, coral  # noqa: E402

TABLE = os.path.join(DATA, "table5_1.csv")


class Arena(unittest.TestCase):
    def test_table_5_1_drives_the_faithful_arena(self):
        with tempfile.TemporaryDirectory() as tmp:
            for task in ("landmarks", "stations"):
                policy = os.path.join(tmp, f"{task}.json")
                coral("arena", "import-table", TABLE, "--task", task, "--out", policy)
                doc = json.load(open(policy))
                self.assertEqual(doc["kind"], "team-linear")
                self.assertEqual(doc["policy"]["agents"][0]["weights"][1], 0.99 if task == "landmarks" else 1.10)
                out = json.loads(coral("arena", "eval", "--policy", policy, "--episodes", "200", "--seed", "3",
                                       "--json").stdout)
                self.assertEqual(set(out), {"episodes", "success_rate", "collision_rate", "timeout_rate", "mean_steps"})
                self.assertGreaterEqual(out["success_rate"], 0.95, task)
                greedy = json.loads(coral("arena", "eval", "--policy", policy, "--episodes", "200", "--seed", "3",
                                          "--greedy", "--json").stdout)
                self.assertLess(greedy["success_rate"], out["success_rate"])  # greedy times out more (SPEC §4)

    def test_coral_maac_learns_both_tasks(self):
        with tempfile.TemporaryDirectory() as tmp:
            for task in ("landmarks", "stations"):
                run = os.path.join(tmp, task)
                coral("arena", "train", "--task", task, "--episodes", "5000", "--seed", "2", "--out", run)
                out = json.loads(coral("arena", "eval", "--policy", os.path.join(run, "policy.json"),
                                       "--episodes", "200", "--seed", "5", "--json").stdout)
                self.assertGreaterEqual(out["success_rate"], 0.95, task)

    def test_bad_inputs(self):
        with tempfile.TemporaryDirectory() as tmp:
            bad = os.path.join(tmp, "bad.csv")
            open(bad, "w").write("land_agent1,land_agent2,station_agent1,station_agent2\n1,2,x,4\n")
            proc = coral("arena", "import-table", bad, "--task", "landmarks", "--out", os.path.join(tmp, "p.json"),
                         check=False)
            self.assertEqual(proc.returncode, 1)
            self.assertIn('"x" is not a number', proc.stderr)
            open(bad, "w").write("a,b\n")
            proc = coral("arena", "import-table", bad, "--task", "landmarks", "--out", os.path.join(tmp, "p.json"),
                         check=False)
            self.assertIn("header", proc.stderr)
            grid = os.path.join(tmp, "grid")
            coral("grid", "learn", "--algo", "sarsa", "--episodes", "10", "--out", grid)
            proc = coral("arena", "eval", "--policy", os.path.join(grid, "policy.json"), check=False)
            self.assertEqual(proc.returncode, 1)
            self.assertIn('kind "tabular"', proc.stderr)
            for args in (["arena", "train", "--task", "moon", "--out", "x"],
                         ["arena", "eval"],
                         ["arena", "import-table", TABLE, "--out", "x"]):
                self.assertEqual(coral(*args, check=False).returncode, 2, args)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
