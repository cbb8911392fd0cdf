#!/usr/bin/env python3
"""End-to-end tests of `coral mpe replay`: both episodes recorded from MPE2 (data/mpe/) replayed
by the binary give the same numbers, every one; a broken file is named with its field; wrong
arguments exit 2. argv: CORAL_BINARY DATA_DIR."""
import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import DATA, coral  # noqa: E402

def load(path):
    with open(path) as f:
        return json.load(f)


def save(path, value):
    with open(path, "w") as f:
        json.dump(value, f)


FIELDS = ("u", "obs", "rewards", "collisions", "terminations", "truncations", "state_after")


class MpeReplay(unittest.TestCase):
    def test_recorded_episodes_are_reproduced_number_for_number(self):
        with tempfile.TemporaryDirectory() as tmp:
            for name in ("spread_N3_seed0.json", "spread_N3_seed0_continuous.json"):
                reference = os.path.join(DATA, "mpe", name)
                out = os.path.join(tmp, name)
                self.assertIn("replayed 25 steps", coral("mpe", "replay", reference, "--out", out).stdout)
                want, got = load(reference), load(out)
                self.assertEqual(got["reset_obs"], want["reset_obs"], name)
                self.assertEqual(len(got["steps"]), 25)
                for w, g in zip(want["steps"], got["steps"]):
                    self.assertEqual(g["t"], w["t"])
                    for field in FIELDS:
                        self.assertEqual(g[field], w[field], f"{name} step {w['t']} {field}")

    def test_a_broken_file_is_named_with_its_field(self):
        with tempfile.TemporaryDirectory() as tmp:
            reference = load(os.path.join(DATA, "mpe", "spread_N3_seed0.json"))
            cases = [("initial_state", lambda r: r["initial_state"].pop("agent_vel"), "agent_vel"),
                     ("actions", lambda r: r["steps"][3].update(actions=[1, 9, 0]), "steps[3].actions[1]"),
                     ("N", lambda r: r["params"].update(N="three"), "params.N")]
            for label, spoil, says in cases:
                broken = json.loads(json.dumps(reference))
                spoil(broken)
                path = os.path.join(tmp, label + ".json")
                save(path, broken)
                r = coral("mpe", "replay", path, "--out", os.path.join(tmp, "out.json"), check=False)
                self.assertEqual(r.returncode, 1, (label, r.stderr))
                self.assertIn(says, r.stderr, label)
            garbage = os.path.join(tmp, "garbage.json")
            with open(garbage, "w") as f:
                f.write("{not json")
            r = coral("mpe", "replay", garbage, "--out", os.path.join(tmp, "out.json"), check=False)
            self.assertEqual(r.returncode, 1)
            self.assertIn("garbage.json", r.stderr)

    def test_play_reports_returns_beside_mpe2s_and_the_same_for_the_same_seed(self):
        # MPE2's figures (N = 3): random -26.8, no-op -25.5 (a sample of MPE2's own resets).
        results = {}
        for policy, mpe2 in (("random", -26.8), ("noop", -25.5)):
            line = coral("mpe", "play", "--agents", "3", "--policy", policy, "--episodes", "4000",
                         "--seed", "1", "--json").stdout
            result = json.loads(line)
            self.assertEqual(result["episodes"], 4000)
            self.assertLess(abs(result["mean_return"] - mpe2), 2.0, (policy, result))
            self.assertGreaterEqual(result["occupied"], 0.0)
            self.assertLess(result["occupied"], 0.1, (policy, result))
            results[policy] = result
            again = coral("mpe", "play", "--agents", "3", "--policy", policy, "--episodes", "4000",
                          "--seed", "1", "--json").stdout
            self.assertEqual(again, line)
        self.assertLess(results["random"]["mean_return"], results["noop"]["mean_return"])
        r = coral("mpe", "play", "--policy", "greedy", check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("greedy", r.stderr)

    def test_wrong_arguments_exit_2(self):
        for args in (["mpe", "replay"], ["mpe", "replay", "/no/such/file.json", "--out", "x.json"],
                     ["mpe", "replay", os.path.join(DATA, "mpe", "spread_N3_seed0.json")]):
            r = coral(*args, check=False)
            self.assertEqual(r.returncode, 2, (args, r.stderr))


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
