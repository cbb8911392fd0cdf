#!/usr/bin/env python3
"""End-to-end tests of `coral grid ...`: runs the built binary. argv: CORAL_BINARY DATA_DIR."""
import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import coral  # noqa: E402


class GridDp(unittest.TestCase):
    def test_random_policy_evaluation(self):
        out = json.loads(coral("grid", "dp", "--method", "evaluate", "--json").stdout)
        self.assertEqual(out["sweeps"], 4001)
        self.assertEqual(out["gamma"], 1.0)
        goal = out["goal_window"]
        self.assertEqual(goal["rows"], [23, 24, 25, 26, 27])
        self.assertEqual(round(goal["values"][2][3], 1), 0.7)  # (25,26)
        self.assertEqual(goal["values"][2][2], 1.0)  # the goal cell shows its reward

    def test_printed_windows_match_fig_2_5(self):
        text = coral("grid", "dp", "--method", "policy-iteration", "--thesis-quirk").stdout
        self.assertIn("policy improvements: 11, evaluation sweeps: 167", text)
        self.assertIn(" 25   0.82   0.95     +1   0.79   0.61", text)
        self.assertIn(" 15   0.01  -0.17     -1   0.09   0.11", text)

    def test_value_iteration_and_csv(self):
        with tempfile.TemporaryDirectory() as tmp:
            csv = os.path.join(tmp, "v.csv")
            out = json.loads(coral("grid", "dp", "--method", "value-iteration", "--csv", csv, "--json").stdout)
            self.assertIn(out["sweeps"], (56, 57, 58))
            lines = open(csv).read().splitlines()
            self.assertEqual(len(lines), 30)
            rows = [[float(x) for x in line.split(",")] for line in lines]
            self.assertTrue(all(len(r) == 30 for r in rows))
            self.assertTrue(all(len(x.split(".")[1]) >= 6 for x in lines[0].split(",")))
            self.assertEqual(rows[24][24], 0.0)  # goal (25,25) is terminal
            self.assertEqual(rows[14][14], 0.0)  # obstacle
            self.assertAlmostEqual(rows[24][25], 0.95, places=2)
            pi = json.loads(coral("grid", "dp", "--method", "policy-iteration", "--json").stdout)
            self.assertAlmostEqual(pi["goal_window"]["values"][2][3], out["goal_window"]["values"][2][3], places=4)

    def test_pictures(self):
        with tempfile.TemporaryDirectory() as tmp:
            png, svg = os.path.join(tmp, "v.png"), os.path.join(tmp, "v.svg")
            coral("grid", "dp", "--method", "value-iteration", "--plot", png)
            coral("grid", "dp", "--method", "evaluate", "--plot", svg)
            self.assertEqual(open(png, "rb").read(8), b"\x89PNG\r\n\x1a\n")
            self.assertIn("<svg", open(svg).read(400))

    def test_wrong_arguments_exit_2(self):
        for args in (["grid", "dp", "--method", "bogus"],
                     ["grid", "dp"],
                     ["grid", "dp", "--method", "value-iteration", "--thesis-quirk"],
                     ["grid", "dp", "--method", "evaluate", "--gamma", "2"],
                     ["grid", "dp", "--method", "evaluate", "--plot", "x.gif"],
                     ["grid", "learn", "--algo", "sarsa"],
                     ["grid", "learn", "--algo", "nope", "--out", "x"],
                     ["grid", "learn", "--algo", "sarsa", "--out", "x", "--episodes", "-3"],
                     ["grid", "frobnicate"],
                     ["grid", "eval"]):
            proc = coral(*args, check=False)
            self.assertEqual(proc.returncode, 2, args)
            self.assertIn("error", proc.stderr)


class GridLearn(unittest.TestCase):
    def learn(self, tmp, algo, episodes, seed, name):
        out = os.path.join(tmp, name)
        text = coral("grid", "learn", "--algo", algo, "--episodes", str(episodes), "--seed", str(seed),
                     "--out", out).stdout
        return out, text

    def test_run_folder_and_eval(self):
        with tempfile.TemporaryDirectory() as tmp:
            out, text = self.learn(tmp, "q-learning", 20000, 1, "q")
            self.assertIn("greedy policy (rows i", text)
            self.assertEqual(len(text.splitlines()[1].split()), 30)  # the arrow map's first row
            for name in ("config.json", "metrics.csv", "policy.json", "summary.json"):
                self.assertTrue(os.path.exists(os.path.join(out, name)), name)
            metrics = open(os.path.join(out, "metrics.csv")).read().splitlines()
            self.assertEqual(metrics[0], "episode,steps,return")
            self.assertEqual(len(metrics), 20001)
            self.assertEqual(metrics[-1].split(",")[0], "20000")
            summary = json.load(open(os.path.join(out, "summary.json")))
            self.assertGreaterEqual(summary["evaluation"]["success_rate"], 0.95)
            config = json.load(open(os.path.join(out, "config.json")))
            self.assertEqual(config["learner"]["algo"], "q-learning")
            self.assertEqual(config["learner"]["gamma"], 0.9)
            ev = json.loads(coral("grid", "eval", "--policy", os.path.join(out, "policy.json"),
                                  "--episodes", "200", "--seed", "3", "--json").stdout)
            self.assertEqual(set(ev), {"episodes", "success_rate", "obstacle_rate", "mean_steps"})
            self.assertEqual(ev["episodes"], 200)
            self.assertGreaterEqual(ev["success_rate"], 0.95)

    def test_same_seed_same_run_folder(self):
        with tempfile.TemporaryDirectory() as tmp:
            a, _ = self.learn(tmp, "sarsa", 3000, 7, "a")
            b, _ = self.learn(tmp, "sarsa", 3000, 7, "b")
            c, _ = self.learn(tmp, "sarsa", 3000, 8, "c")
            for name in ("metrics.csv", "policy.json"):
                self.assertEqual(open(os.path.join(a, name)).read(), open(os.path.join(b, name)).read())
            self.assertNotEqual(open(os.path.join(a, "metrics.csv")).read(),
                                open(os.path.join(c, "metrics.csv")).read())

    def test_every_algorithm_learns(self):
        with tempfile.TemporaryDirectory() as tmp:
            for algo, episodes in (("mc-on", 30000), ("mc-off", 30000), ("sarsa", 20000)):
                out = os.path.join(tmp, algo)
                summary = json.loads(coral("grid", "learn", "--algo", algo, "--episodes", str(episodes),
                                           "--seed", "1", "--out", out, "--json").stdout)
                self.assertGreaterEqual(summary["evaluation"]["success_rate"], 0.95, algo)

    def test_bad_policy_files(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "policy.json")
            open(path, "w").write('{"format": "coral-policy", "version": 1, "kind": "tabular"')
            proc = coral("grid", "eval", "--policy", path, check=False)
            self.assertEqual(proc.returncode, 1)
            self.assertIn("not valid JSON", proc.stderr)
            self.assertIn(path, proc.stderr)
            open(path, "w").write(json.dumps({"format": "coral-policy", "version": 1, "kind": "tabular",
                                              "env": {"name": "gridworld", "config": {}},
                                              "policy": {"num_states": 900, "num_actions": 4,
                                                         "actions": [0] * 10, "action_values": []}}))
            proc = coral("grid", "eval", "--policy", path, check=False)
            self.assertEqual(proc.returncode, 1)
            self.assertIn("actions has 10 entries", proc.stderr)
            proc = coral("grid", "eval", "--policy", os.path.join(tmp, "missing.json"), check=False)
            self.assertEqual(proc.returncode, 1)
            self.assertIn("cannot open", proc.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
