#!/usr/bin/env python3
"""End-to-end tests of `coral arena train|eval --task any|assigned` (the fleet arena, issue 15).
argv: CORAL_BINARY DATA_DIR."""
import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import coral, main  # noqa: E402

SMALL = ["--side", "100", "--max-steps", "80", "--seed", "3"]


class Fleet(unittest.TestCase):
    def test_train_writes_a_shared_actor_that_eval_runs_at_another_team_size(self):
        with tempfile.TemporaryDirectory() as tmp:
            runs = []
            for threads in ("1", "2"):
                run = os.path.join(tmp, f"run{threads}")
                out = json.loads(coral("arena", "train", "--task", "assigned", "--algo", "mappo", "--robots", "2",
                                       "--preset", "thesis", "--curriculum", "1", "--shaping", "--threads", threads, "--json", "--out", run,
                                       "--steps", "32768", *SMALL).stdout)
                self.assertEqual(out["robot_steps"], 32768)  # a 64-step rollout of 256 robots a stage
                self.assertEqual(set(out["evaluation"]), {"episodes", "success_rate", "collision_rate",
                                                          "timeout_rate", "mean_steps", "mean_success_steps"})
                for name in ("config.json", "metrics.csv", "policy.json", "summary.json"):
                    self.assertTrue(os.path.exists(os.path.join(run, name)), name)
                runs.append(run)
            policy = os.path.join(runs[0], "policy.json")
            with open(policy) as f:
                doc = json.load(f)
            self.assertEqual(doc["kind"], "shared-actor")
            self.assertEqual(doc["env"]["name"], "fleet_arena")
            self.assertFalse(doc["env"]["config"]["shaping"])  # the task as evaluated
            with open(os.path.join(runs[1], "policy.json")) as f:
                self.assertEqual(json.load(f)["policy"], doc["policy"])  # whatever --threads
            with open(os.path.join(runs[0], "metrics.csv")) as f:
                rows = f.read().splitlines()
            self.assertTrue(rows[0].startswith("update,robots,"))
            self.assertEqual([r.split(",")[1] for r in rows[1:]], ["1", "2"])  # the curriculum's stages
            out = json.loads(coral("arena", "eval", "--policy", policy, "--robots", "4", "--episodes", "20",
                                   "--json").stdout)
            self.assertEqual(out["robots"], 4)
            self.assertEqual(out["episodes"], 20)
            self.assertFalse(out["shield"])
            self.assertAlmostEqual(out["success_rate"] + out["collision_rate"] + out["timeout_rate"], 1.0)
            # The shield: kept in the policy file, run by eval unless turned off; no collisions.
            shielded = os.path.join(tmp, "shielded")
            coral("arena", "train", "--task", "any", "--algo", "ippo", "--robots", "4", "--preset", "thesis", "--shield",
                  "--goal-scale", "8",
                  "--out", shielded, "--steps", "16384", "--side", "200", "--max-steps", "80", "--seed", "3")
            policy = os.path.join(shielded, "policy.json")
            with open(policy) as f:
                doc = json.load(f)
            self.assertEqual(doc["env"]["config"]["goal_scale"], 8)
            self.assertEqual(len(doc["policy"]["layers"][0]["weights"]), 64 * (2 + 5 * 4 + 3 * 4))
            out = json.loads(coral("arena", "eval", "--policy", policy, "--robots", "12", "--episodes", "30",
                                   "--json").stdout)
            self.assertTrue(out["shield"])
            self.assertEqual(out["collision_rate"], 0.0)
            out = json.loads(coral("arena", "eval", "--policy", policy, "--robots", "12", "--episodes", "30",
                                   "--shield", "off", "--json").stdout)
            self.assertFalse(out["shield"])
            self.assertGreater(out["collision_rate"], 0.0)  # the untrained policy, unshielded
            # The detour recovery needs each robot's goal: refused for task any.
            proc = coral("arena", "eval", "--policy", policy, "--escape-after", "10", check=False)
            self.assertEqual(proc.returncode, 2)
            self.assertIn("task assigned", proc.stderr)
            # --free-goals: kept in the policy file; only for task any.
            free = os.path.join(tmp, "free")
            coral("arena", "train", "--task", "any", "--algo", "mappo", "--robots", "4", "--shield",
                  "--free-goals", "--out", free, "--steps", "16384", "--side", "200", "--max-steps", "80")
            with open(os.path.join(free, "policy.json")) as f:
                self.assertTrue(json.load(f)["env"]["config"]["free_goals"])
            proc = coral("arena", "train", "--task", "assigned", "--algo", "mappo", "--free-goals",
                         "--out", os.path.join(tmp, "x"), check=False)
            self.assertEqual(proc.returncode, 2)
            self.assertIn("only for --task any", proc.stderr)

    def test_the_presets_and_what_the_command_line_overrides(self):
        def config(*args):
            with tempfile.TemporaryDirectory() as tmp:
                coral("arena", "train", *args, "--steps", "8192", "--side", "200", "--out", tmp)
                with open(os.path.join(tmp, "config.json")) as f:
                    c = json.load(f)
                return c["env"]["config"], c["learner"]
        env, learner = config("--task", "any")  # the README's recipe for any
        self.assertEqual((env["robots"], env["shield"], env["free_goals"], env["goal_scale"], env["max_steps"]),
                         (8, True, True, 8, 500))
        self.assertEqual((learner["algo"], learner["curriculum"]), ("mappo", [4]))
        self.assertTrue(learner["env"]["shaping"])  # shaped while training, evaluated without
        self.assertFalse(env["shaping"])
        env, learner = config("--task", "assigned", "--robots", "6")
        self.assertEqual((env["robots"], env["free_goals"], learner["curriculum"]), (6, False, [4]))
        env, learner = config("--task", "assigned", "--preset", "thesis")
        self.assertEqual((env["robots"], env["shield"], env["goal_scale"], env["max_steps"]), (2, False, 0, 3000))
        self.assertEqual((learner["curriculum"], learner["env"]["shaping"]), ([], False))
        env, learner = config("--task", "any", "--robots", "4", "--no-shield", "--no-free-goals", "--curriculum",
                              "none", "--max-steps", "90", "--algo", "ippo")
        self.assertEqual((env["shield"], env["free_goals"], env["max_steps"], learner["algo"]), (False, False, 90, "ippo"))
        env, _ = config("--task", "any", "--robots", "2", "--preset", "thesis", "--shield", "--goal-scale", "3")
        self.assertEqual((env["shield"], env["goal_scale"]), (True, 3))
        proc = coral("arena", "train", "--task", "any", "--preset", "paper", "--out", "x", check=False)
        self.assertEqual(proc.returncode, 2)
        self.assertIn("coral,thesis", proc.stderr)

    def test_bad_inputs_are_named(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = os.path.join(tmp, "run")
            # Usage errors exit 2 (CLI11's), a configuration the arena cannot hold exits 1.
            for args, expected, status in (
                    (["--task", "any", "--algo", "maac"], "mappo or ippo", 2),
                    (["--task", "landmarks", "--algo", "ippo"], "maac, hq or cq", 2),
                    (["--task", "any", "--algo", "ippo", "--curriculum", "2,x"], '"x" is not a team size', 2),
                    (["--task", "any", "--algo", "ippo", "--episodes", "5"], "--steps", 2),
                    (["--task", "any", "--algo", "ippo", "--robots", "300"], "--robots", 2),
                    (["--task", "any", "--algo", "ippo", "--robots", "64", "--side", "100"], "do not fit", 1)):
                proc = coral("arena", "train", *args, "--out", run, check=False)
                self.assertEqual(proc.returncode, status, args)
                self.assertIn(expected, proc.stderr, args)
            coral("arena", "train", "--task", "assigned", "--algo", "ippo", "--robots", "2", "--out", run,
                  "--steps", "16384", *SMALL)
            policy = os.path.join(run, "policy.json")
            proc = coral("arena", "eval", "--policy", policy, "--task", "any", check=False)
            self.assertEqual(proc.returncode, 2)
            self.assertIn("trained for --task assigned", proc.stderr)
            # The platform's detour recovery in the evaluation: named in the JSON line.
            out = json.loads(coral("arena", "eval", "--policy", policy, "--robots", "4", "--episodes", "10",
                                   "--escape-after", "10", "--json").stdout)
            self.assertEqual(out["escape_after"], 10)
            self.assertEqual(out["episodes"], 10)


if __name__ == "__main__":
    main()
