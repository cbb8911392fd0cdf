#!/usr/bin/env python3
"""End-to-end tests of `coral grid learn|eval` with the function-approximation learners (issue 3):
linear Sarsa, actor-critic, DQN; the 300x300 transfer; histograms; policy-file errors.
argv: CORAL_BINARY DATA_DIR."""
import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import coral  # noqa: E402


class GridLearnApproximate(unittest.TestCase):
    def learn(self, out, algo, episodes, seed, *extra):
        return json.loads(coral("grid", "learn", "--algo", algo, "--episodes", str(episodes), "--seed", str(seed),
                                "--out", out, "--json", *extra).stdout)

    def test_linear_learners_transfer_to_300x300(self):
        with tempfile.TemporaryDirectory() as tmp:
            for algo, kind in (("linear-sarsa", "linear-q"), ("actor-critic", "softmax-linear")):
                out = os.path.join(tmp, algo)
                plot = os.path.join(tmp, algo + ".png")
                summary = self.learn(out, algo, 3000, 1, "--plot", plot)
                self.assertGreaterEqual(summary["evaluation"]["success_rate"], 0.95, algo)
                for name in ("config.json", "metrics.csv", "policy.json", "summary.json"):
                    self.assertTrue(os.path.exists(os.path.join(out, name)), name)
                with open(plot, "rb") as f:
                    self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
                policy = json.load(open(os.path.join(out, "policy.json")))
                self.assertEqual(policy["kind"], kind)
                self.assertEqual(len(policy["policy"]["weights"]), 17)
                self.assertEqual(policy["config"]["gamma"], 0.9)
                ev = json.loads(coral("grid", "eval", "--policy", os.path.join(out, "policy.json"), "--size", "300",
                                      "--episodes", "200", "--seed", "4", "--json").stdout)
                self.assertGreaterEqual(ev["success_rate"], 0.90, algo)
                svg = os.path.join(tmp, algo + "-300.svg")
                text = coral("grid", "eval", "--policy", os.path.join(out, "policy.json"), "--size", "300",
                             "--episodes", "50", "--plot", svg).stdout
                self.assertIn("on 300 × 300 (cap 30000)", text)
                self.assertIn("<svg", open(svg).read())

    def test_same_seed_same_policy(self):
        with tempfile.TemporaryDirectory() as tmp:
            a, b, c = (os.path.join(tmp, n) for n in "abc")
            self.learn(a, "linear-sarsa", 500, 3)
            self.learn(b, "linear-sarsa", 500, 3)
            self.learn(c, "linear-sarsa", 500, 4)
            read = lambda d, n: open(os.path.join(d, n)).read()
            self.assertEqual(read(a, "policy.json"), read(b, "policy.json"))
            self.assertEqual(read(a, "metrics.csv"), read(b, "metrics.csv"))
            self.assertNotEqual(read(a, "policy.json"), read(c, "policy.json"))

    def test_dqn_policy_file_and_mismatch(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "dqn")
            summary = self.learn(out, "dqn", 3, 1)  # thesis preset, a tiny run: the file's shape
            self.assertEqual(summary["episodes"], 3)
            config = json.load(open(os.path.join(out, "config.json")))["learner"]
            self.assertEqual(config["preset"], "thesis")
            self.assertEqual(config["hidden"], [40, 40])
            self.assertEqual(config["learning_rate"], 0.1)
            policy = json.load(open(os.path.join(out, "policy.json")))
            self.assertEqual(policy["kind"], "mlp-q")
            self.assertEqual(policy["policy"]["layout"]["sizes"], [2700, 40, 40, 4])
            proc = coral("grid", "eval", "--policy", os.path.join(out, "policy.json"), "--size", "300", check=False)
            self.assertEqual(proc.returncode, 1)
            self.assertIn("learned on a 30 × 30 grid", proc.stderr)
            policy["policy"]["layers"][2]["weights"] = policy["policy"]["layers"][2]["weights"][:-1]
            path = os.path.join(tmp, "corrupt.json")
            json.dump(policy, open(path, "w"))
            proc = coral("grid", "eval", "--policy", path, check=False)
            self.assertEqual(proc.returncode, 1)
            self.assertIn("layers[2].weights has 159 numbers, expected 160", proc.stderr)

    def test_wrong_arguments(self):
        for args in (["grid", "learn", "--algo", "sarsa", "--preset", "modern", "--out", "x"],
                     ["grid", "learn", "--algo", "dqn", "--preset", "rainbow", "--out", "x"],
                     ["grid", "learn", "--algo", "actor-critic", "--epsilon-end", "0.1", "--out", "x"]):
            proc = coral(*args, check=False)
            self.assertEqual(proc.returncode, 2, args)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
