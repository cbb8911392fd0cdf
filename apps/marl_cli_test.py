#!/usr/bin/env python3
"""End-to-end tests of `coral marl train`. argv: CORAL_BINARY DATA_DIR."""
import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import coral  # noqa: E402


class MarlTrain(unittest.TestCase):
    def test_blocks_identical_with_one_and_two_threads(self):
        with tempfile.TemporaryDirectory() as tmp:
            for threads in ("1", "2"):
                coral("marl", "train", "--algo", "hq", "--episodes", "1000", "--seeds", "4", "--threads", threads,
                      "--out", os.path.join(tmp, threads))
            one = open(os.path.join(tmp, "1", "blocks.csv"), "rb").read()
            two = open(os.path.join(tmp, "2", "blocks.csv"), "rb").read()
            self.assertEqual(one, two)
            self.assertEqual(one.decode().splitlines()[0], "block,mean,std,success_rate")
            self.assertEqual(len(one.decode().splitlines()), 1 + 5)
            for seed in range(4):
                for name in ("config.json", "metrics.csv", "policy.json", "summary.json"):
                    path = os.path.join(tmp, "1", f"seed-{seed}", name)
                    self.assertTrue(os.path.exists(path), path)
                    self.assertEqual(open(path, "rb").read() if name != "summary.json" else b"",
                                     open(os.path.join(tmp, "2", f"seed-{seed}", name), "rb").read()
                                     if name != "summary.json" else b"")

    def test_json_table_and_plot(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = json.loads(coral("marl", "train", "--algo", "maac", "--seeds", "2", "--out", tmp, "--json").stdout)
            self.assertEqual(out["algo"], "maac")
            self.assertEqual(out["agents"], 2)
            self.assertEqual(set(out["final_block"]), {"mean", "std", "success_rate"})
            self.assertGreaterEqual(out["final_block"]["success_rate"], 0.95)
            self.assertGreaterEqual(out["final_block"]["mean"], -14)
            policy = json.load(open(os.path.join(tmp, "seed-0", "policy.json")))
            self.assertEqual(policy["kind"], "team-linear")
            self.assertEqual(len(policy["policy"]["agents"]), 2)
            self.assertEqual(len(policy["policy"]["agents"][0]["weights"]), 41)
            metrics = open(os.path.join(tmp, "seed-1", "metrics.csv")).read().splitlines()
            self.assertEqual(metrics[0], "episode,steps,return,outcome")
            self.assertEqual(len(metrics), 5001)
            png = os.path.join(tmp, "fig.png")
            text = coral("marl", "train", "--algo", "cq", "--episodes", "400", "--out", os.path.join(tmp, "cq"),
                         "--plot", png).stdout
            self.assertIn("Fig 3.2", text)
            self.assertIn("  201-400", text)
            self.assertEqual(open(png, "rb").read(8), b"\x89PNG\r\n\x1a\n")
            cq = json.load(open(os.path.join(tmp, "cq", "seed-0", "policy.json")))
            self.assertEqual(len(cq["policy"]["agents"][0]["weights"]), 161)

    def test_wrong_arguments_exit_2(self):
        for args in (["marl", "train", "--algo", "qq", "--out", "x"],
                     ["marl", "train", "--algo", "maac"],
                     ["marl", "train", "--algo", "cq", "--agents", "4", "--out", "x"],
                     ["marl", "train", "--algo", "hq", "--agents", "4", "--features", "bearings", "--out", "x"],
                     ["marl", "train", "--algo", "hq", "--seeds", "0", "--out", "x"],
                     ["marl", "train", "--algo", "hq", "--out", "x", "--plot", "fig.bmp"]):
            proc = coral(*args, check=False)
            self.assertEqual(proc.returncode, 2, args)
            self.assertIn("error", proc.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
