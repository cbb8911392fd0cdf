#!/usr/bin/env python3
"""End-to-end tests of `coral mpe`: every episode recorded from MPE2 (data/mpe/) replayed by the
binary gives the same numbers, every one, for every scenario; a broken file is named with its
field; `play` with random, no-op, scripted and shared-actor policy files, on every scenario with
its options, drawn; `bench` prints its JSON line; wrong arguments, scenarios and options exit 2
naming what was wrong. argv: CORAL_BINARY DATA_DIR."""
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


FIELDS = ("u", "obs", "rewards", "collisions", "terminations", "truncations",
          "agents_alive_after", "state_after")
EPISODES = ("spread_N3_seed0.json", "spread_N3_seed0_continuous.json", "spread_N5_seed2_lr1.json",
            "spread_N8_seed1_continuous_crowded.json", "simple_seed1.json")


SCENARIOS = ("simple_v3", "simple_adversary_v3", "simple_crypto_v3", "simple_push_v3",
             "simple_reference_v3", "simple_speaker_listener_v4", "simple_spread_v3",
             "simple_tag_v3", "simple_world_comm_v3", "collect_treasure_v1", "simple_formation_v1",
             "simple_line_v1")


def same_bits(a, b):
    """Equal JSON values, floats compared with their sign (so -0.0 differs from 0.0)."""
    if isinstance(a, float) or isinstance(b, float):
        return isinstance(a, float) and isinstance(b, float) and a.hex() == b.hex()
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(map(same_bits, a, b))
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() <= b.keys() and all(same_bits(a[k], b[k]) for k in a)
    return a == b


def shared_actor(path, n, weights, biases, rule="greedy"):
    """A one-layer shared actor (logits = W·obs + b) for simple_spread with n agents."""
    save(path, {"format": "coral-policy", "version": 1, "kind": "shared-actor",
                "env": {"name": "simple_spread_v3", "config": {"N": n}}, "config": {},
                "policy": {"observation_size": 6 * n, "num_actions": 5, "action_rule": rule,
                           "layout": {"sizes": [6 * n, 5], "hidden": "tanh", "output": "identity"},
                           "layers": [{"weights": weights, "biases": biases}]}})


def gif_images(path):
    """(width, height, number of images) of a GIF file, read block by block."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:6] == b"GIF89a", data[:6]
    width, height, flags = data[6] | data[7] << 8, data[8] | data[9] << 8, data[10]
    at = 13 + (3 << ((flags & 7) + 1) if flags & 0x80 else 0)

    def skip_sub_blocks(at):
        while data[at]:
            at += data[at] + 1
        return at + 1
    images = 0
    while data[at] != 0x3B:
        if data[at] == 0x21:  # extension: label, then sub-blocks
            at = skip_sub_blocks(at + 2)
        elif data[at] == 0x2C:  # image: descriptor, local table, LZW code size, sub-blocks
            local = data[at + 9]
            at += 10 + (3 << ((local & 7) + 1) if local & 0x80 else 0)
            at = skip_sub_blocks(at + 1)
            images += 1
        else:
            raise AssertionError(f"block 0x{data[at]:02x} at {at}")
    return width, height, images


class MpeReplay(unittest.TestCase):
    def test_recorded_episodes_are_reproduced_number_for_number(self):
        with tempfile.TemporaryDirectory() as tmp:
            for name in EPISODES:
                reference = os.path.join(DATA, "mpe", name)
                out = os.path.join(tmp, name)
                self.assertIn("replayed 25 steps", coral("mpe", "replay", reference, "--out", out).stdout)
                want, got = load(reference), load(out)
                self.assertEqual(got["env"], want["env"])
                self.assertEqual(got["agents"], want["agents"])
                self.assertTrue(same_bits(want["reset_obs"], got["reset_obs"]), name)
                self.assertEqual(len(got["steps"]), 25)
                for w, g in zip(want["steps"], got["steps"]):
                    self.assertEqual(g["t"], w["t"])
                    for field in FIELDS:
                        self.assertTrue(same_bits(w[field], g[field]), f"{name} step {w['t']} {field}")

    def test_every_scenarios_recorded_episodes_are_reproduced_through_the_binary(self):
        files = sorted(f for f in os.listdir(os.path.join(DATA, "mpe")) if f.endswith(".json"))
        seen = set()
        with tempfile.TemporaryDirectory() as tmp:
            for name in files:
                reference = os.path.join(DATA, "mpe", name)
                want = load(reference)
                if want.get("format") != "mpe2-reference/2":
                    continue
                out = os.path.join(tmp, name)
                coral("mpe", "replay", reference, "--out", out)
                got = load(out)
                self.assertTrue(same_bits(want["reset_obs"], got["reset_obs"]), name)
                self.assertEqual(len(got["steps"]), len(want["steps"]), name)
                for w, g in zip(want["steps"], got["steps"]):
                    for field in ("obs", "rewards", "terminations", "truncations", "state_after"):
                        self.assertTrue(same_bits(w[field], g[field]), f"{name} step {w['t']} {field}")
                seen.add(want["env"])
        self.assertEqual(seen, set(SCENARIOS))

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
        # MPE.md's centralized assignment baseline: -7.8 with 94.5 % occupied at N = 3.
        baseline = json.loads(coral("mpe", "play", "--agents", "3", "--policy", "assignment",
                                    "--episodes", "2000", "--seed", "1", "--json").stdout)
        self.assertLess(abs(baseline["mean_return"] - -7.8), 0.5, baseline)
        self.assertGreater(baseline["occupied"], 0.9, baseline)
        self.assertLess(baseline["final_distance"], 0.1, baseline)
        # The return's two parts: the baseline ignores the others, so it touches them more than
        # agents that stand still, and ends a tenth of random's distance from the landmarks.
        self.assertGreater(baseline["collisions"], results["noop"]["collisions"], baseline)
        self.assertGreater(results["random"]["final_distance"], 10 * baseline["final_distance"])
        r = coral("mpe", "play", "--policy", "greedy", check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("greedy", r.stderr)

    def test_play_runs_a_shared_actor_file_on_every_agents_own_observation(self):
        n, size = 3, 18
        with tempfile.TemporaryDirectory() as tmp:
            # Logits favouring action 0 everywhere: the no-op policy, number for number.
            still = os.path.join(tmp, "still.json")
            shared_actor(still, n, [0.0] * (5 * size), [1, 0, 0, 0, 0])
            args = ("--agents", "3", "--episodes", "500", "--seed", "4", "--json")
            noop = json.loads(coral("mpe", "play", "--policy", "noop", *args).stdout)
            from_file = json.loads(coral("mpe", "play", "--policy", still, *args).stdout)
            self.assertEqual(from_file["mean_return"], noop["mean_return"])
            self.assertEqual(from_file["occupied"], noop["occupied"])
            # Towards landmark 0 (observation numbers 4 and 5 are its offset): more landmarks
            # are reached than by standing still, so the file's weights are what acts.
            w = [0.0] * (5 * size)
            w[1 * size + 4], w[2 * size + 4], w[3 * size + 5], w[4 * size + 5] = -1, 1, -1, 1
            seek = os.path.join(tmp, "seek.json")
            shared_actor(seek, n, w, [0, 0, 0, 0, 0])
            seeking = json.loads(coral("mpe", "play", "--policy", seek, *args).stdout)
            self.assertGreater(seeking["occupied"], noop["occupied"] + 0.01, (seeking, noop))
            # A policy for 3 agents played with 4, a corrupt file, another kind: named, exit 1.
            r = coral("mpe", "play", "--agents", "4", "--policy", seek, check=False)
            self.assertEqual(r.returncode, 1)
            self.assertIn("observation_size is 18", r.stderr)
            broken = load(seek)
            broken["policy"]["layers"][0]["biases"] = [0, 0]
            save(seek, broken)
            r = coral("mpe", "play", "--policy", seek, check=False)
            self.assertEqual(r.returncode, 1)
            self.assertIn("biases", r.stderr)
            broken["kind"] = "tabular"
            save(seek, broken)
            r = coral("mpe", "play", "--policy", seek, check=False)
            self.assertEqual(r.returncode, 1)
            self.assertIn("shared-actor", r.stderr)

    def test_play_draws_its_first_episode_as_a_gif_and_a_still(self):
        with tempfile.TemporaryDirectory() as tmp:
            gif, png, svg = (os.path.join(tmp, "episode." + e) for e in ("gif", "png", "svg"))
            line = coral("mpe", "play", "--agents", "4", "--policy", "random", "--episodes", "3",
                         "--seed", "9", "--json", "--gif", gif, "--png", png).stdout
            self.assertEqual(json.loads(line)["episodes"], 3)
            self.assertEqual(gif_images(gif), (480, 480, 26))  # the reset and 25 steps
            with open(png, "rb") as f:
                head = f.read(24)
            self.assertEqual(head[:8], b"\x89PNG\r\n\x1a\n")
            self.assertEqual((int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")),
                             (480, 480))
            coral("mpe", "play", "--episodes", "1", "--png", svg)
            with open(svg) as f:
                self.assertIn("<svg", f.read(400))
            for args in (["--gif", png], ["--png", gif]):
                r = coral("mpe", "play", *args, check=False)
                self.assertEqual(r.returncode, 2, (args, r.stderr))
            r = coral("mpe", "play", "--episodes", "1", "--gif", "/no/such/dir/e.gif", check=False)
            self.assertEqual(r.returncode, 1)
            self.assertIn("/no/such/dir/e.gif", r.stderr)

    def test_train_writes_a_run_folder_whose_policy_eval_and_play_run(self):
        with tempfile.TemporaryDirectory() as tmp:
            runs = {}
            for threads in ("1", "2"):
                out = os.path.join(tmp, "run" + threads)
                # --preset paper: a policy file as every one trained before the presets.
                summary = json.loads(coral("mpe", "train", "--preset", "paper", "--algo", "ippo", "--agents", "2",
                                           "--steps", "2000", "--envs", "8", "--epochs", "2",
                                           "--threads", threads, "--seed", "3", "--out", out,
                                           "--json").stdout)
                self.assertEqual(summary["env_steps"], 2000)
                self.assertEqual(sorted(os.listdir(out)),
                                 ["config.json", "metrics.csv", "policy.json", "summary.json"])
                with open(os.path.join(out, "metrics.csv")) as f:
                    rows = f.read().splitlines()
                self.assertEqual(rows[0], "update,env_steps,mean_return,occupied,entropy")
                self.assertEqual(len(rows), 1 + 10)  # 2000 steps / (8 envs × 25 steps)
                with open(os.path.join(out, "policy.json")) as f:
                    runs[threads] = (f.read(), rows)
                self.assertEqual(load(os.path.join(out, "policy.json"))["kind"], "shared-actor")
                self.assertNotIn("input", load(os.path.join(out, "policy.json"))["policy"])
            self.assertEqual(runs["1"], runs["2"])  # the same run whatever --threads
            policy = os.path.join(tmp, "run1", "policy.json")
            line = json.loads(coral("mpe", "eval", "--policy", policy, "--agents", "2",
                                    "--episodes", "50", "--seed", "1", "--json").stdout)
            self.assertEqual(line["episodes"], 50)
            played = json.loads(coral("mpe", "play", "--policy", policy, "--agents", "2",
                                      "--episodes", "50", "--seed", "1", "--json").stdout)
            self.assertEqual(played["mean_return"], line["mean_return"])
            for args in (["--algo", "qtran"], ["--agents", "0"], ["--steps", "0"]):
                r = coral("mpe", "train", "--out", os.path.join(tmp, "x"), *args, check=False)
                self.assertEqual(r.returncode, 2, (args, r.stderr))
            r = coral("mpe", "eval", "--policy", "/no/such.json", check=False)
            self.assertEqual(r.returncode, 2)

    def test_value_based_training_writes_a_greedy_policy_per_group(self):
        with tempfile.TemporaryDirectory() as tmp:
            runs = {}
            for threads in ("1", "2"):
                out = os.path.join(tmp, "qmix" + threads)
                summary = json.loads(coral("mpe", "train", "--algo", "qmix", "--agents", "2",
                                           "--steps", "3000", "--envs", "8", "--batch", "64",
                                           "--threads", threads, "--seed", "3", "--out", out,
                                           "--json").stdout)
                self.assertEqual(summary["env_steps"], 3000)
                self.assertGreater(summary["updates"], 0)
                self.assertEqual(summary["policies"], ["policy.json"])
                with open(os.path.join(out, "metrics.csv")) as f:
                    rows = f.read().splitlines()
                self.assertEqual(rows[0], "env_steps,updates,episodes,mean_return,epsilon,loss")
                document = load(os.path.join(out, "policy.json"))
                self.assertEqual(document["kind"], "shared-actor")
                self.assertEqual(document["policy"]["action_rule"], "greedy")
                self.assertEqual(document["config"]["algo"], "qmix")
                runs[threads] = (json.dumps(document["policy"]), rows)
            self.assertEqual(runs["1"], runs["2"])  # the same run whatever --threads
            line = json.loads(coral("mpe", "eval", "--policy", os.path.join(tmp, "qmix1", "policy.json"),
                                    "--agents", "2", "--episodes", "20", "--json").stdout)
            self.assertEqual(line["episodes"], 20)
            # Two groups: a policy each, of the group's own sizes.
            out = os.path.join(tmp, "sl")
            summary = json.loads(coral("mpe", "train", "--algo", "vdn", "--scenario",
                                       "simple_speaker_listener_v4", "--steps", "1000", "--envs", "4",
                                       "--out", out, "--json").stdout)
            self.assertEqual(summary["policies"], ["policy_speaker.json", "policy_listener.json"])
            speaker = load(os.path.join(out, "policy_speaker.json"))["policy"]
            self.assertEqual((speaker["observation_size"], speaker["num_actions"]), (3, 3))
            # Each role its own policy, as eval and play take them (repeated or comma-separated).
            given = ["--policy", "speaker=" + os.path.join(out, "policy_speaker.json"),
                     "--policy", "listener=" + os.path.join(out, "policy_listener.json")]
            line = json.loads(coral("mpe", "eval", "--scenario", "simple_speaker_listener_v4", *given,
                                    "--episodes", "10", "--json").stdout)
            self.assertEqual(sorted(line["returns"]), ["listener", "speaker"])
            joined = ",".join(given[1::2])
            again = json.loads(coral("mpe", "play", "--scenario", "simple_speaker_listener_v4",
                                     "--policy", joined, "--episodes", "10", "--json").stdout)
            self.assertEqual(again["returns"], line["returns"])
            r = coral("mpe", "eval", "--scenario", "simple_speaker_listener_v4", *given[:2],
                      "--episodes", "2", check=False)
            self.assertEqual(r.returncode, 1)
            self.assertIn("no policy for listener", r.stderr)
            r = coral("mpe", "eval", "--scenario", "simple_speaker_listener_v4", "--policy",
                      os.path.join(out, "policy_speaker.json"), "--episodes", "2", check=False)
            self.assertEqual(r.returncode, 1)
            self.assertIn("listener_0", r.stderr)
            for args in (["--epochs", "2"], ["--option", "continuous_actions=true"], ["--steps", "0"]):
                r = coral("mpe", "train", "--algo", "iql", "--out", os.path.join(tmp, "x"), *args,
                          check=False)
                self.assertEqual(r.returncode, 2, (args, r.stderr))
            r = coral("mpe", "train", "--algo", "iql", "--epochs", "2", "--out", tmp, check=False)
            self.assertIn("--epochs", r.stderr)
            r = coral("mpe", "train", "--batch", "64", "--out", tmp, check=False)
            self.assertEqual(r.returncode, 2)
            self.assertIn("--batch", r.stderr)

    def test_actor_critic_training_writes_a_continuous_policy_per_group(self):
        with tempfile.TemporaryDirectory() as tmp:
            runs = {}
            for threads in ("1", "2"):
                out = os.path.join(tmp, "maddpg" + threads)
                summary = json.loads(coral("mpe", "train", "--algo", "maddpg", "--agents", "2",
                                           "--steps", "3000", "--envs", "8", "--batch", "64",
                                           "--warmup", "1000", "--threads", threads, "--seed", "3",
                                           "--out", out, "--json").stdout)
                self.assertGreater(summary["updates"], 0)
                with open(os.path.join(out, "metrics.csv")) as f:
                    rows = f.read().splitlines()
                self.assertEqual(rows[0], "env_steps,updates,episodes,mean_return,critic_loss,"
                                          "actor_loss,alpha")
                document = load(os.path.join(out, "policy.json"))
                self.assertEqual(document["policy"]["action_rule"], "deterministic")
                self.assertEqual(document["policy"]["num_actions"], 5)
                self.assertEqual(document["env"]["config"]["continuous_actions"], True)
                self.assertEqual(document["config"]["warmup"], 1000)
                runs[threads] = (json.dumps(document["policy"]), rows)
            self.assertEqual(runs["1"], runs["2"])  # the same run whatever --threads
            policy = os.path.join(tmp, "maddpg1", "policy.json")
            # The file's continuous actions are implied; saying otherwise is refused.
            line = json.loads(coral("mpe", "eval", "--policy", policy, "--agents", "2",
                                    "--episodes", "20", "--json").stdout)
            self.assertEqual((line["episodes"], line["episode_steps"]), (20, 25.0))
            stated = json.loads(coral("mpe", "eval", "--policy", policy, "--agents", "2",
                                      "--option", "continuous_actions=true", "--episodes", "20",
                                      "--json").stdout)
            self.assertEqual(stated["returns"], line["returns"])
            r = coral("mpe", "eval", "--policy", policy, "--agents", "2", "--option",
                      "continuous_actions=false", "--episodes", "2", check=False)
            self.assertEqual(r.returncode, 1)
            self.assertIn("continuous_actions=true", r.stderr)
            r = coral("mpe", "train", "--algo", "matd3", "--option", "continuous_actions=false",
                      "--out", os.path.join(tmp, "x"), check=False)
            self.assertEqual(r.returncode, 2)
            self.assertIn("continuous", r.stderr)
            r = coral("mpe", "train", "--algo", "masac", "--entropy", "0.1", "--out",
                      os.path.join(tmp, "x"), check=False)
            self.assertEqual(r.returncode, 2)
            self.assertIn("--entropy", r.stderr)
            # Two groups: a continuous actor each, of the group's own sizes.
            out = os.path.join(tmp, "sl")
            summary = json.loads(coral("mpe", "train", "--algo", "masac", "--scenario",
                                       "simple_speaker_listener_v4", "--steps", "1000", "--envs",
                                       "4", "--warmup", "300", "--out", out, "--json").stdout)
            self.assertEqual(summary["policies"], ["policy_speaker.json", "policy_listener.json"])
            speaker = load(os.path.join(out, "policy_speaker.json"))["policy"]
            self.assertEqual((speaker["observation_size"], speaker["num_actions"]), (3, 3))
            given = ["--policy", "speaker=" + os.path.join(out, "policy_speaker.json"),
                     "--policy", "listener=" + os.path.join(out, "policy_listener.json")]
            line = json.loads(coral("mpe", "eval", "--scenario", "simple_speaker_listener_v4",
                                    *given, "--episodes", "10", "--json").stdout)
            self.assertEqual(sorted(line["returns"]), ["listener", "speaker"])

    def test_ppo_on_the_learners_interface_trains_any_scenario(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "sl")
            summary = json.loads(coral("mpe", "train", "--algo", "mappo", "--scenario",
                                       "simple_speaker_listener_v4", "--steps", "800", "--envs",
                                       "4", "--out", out, "--json").stdout)
            self.assertEqual(summary["policies"], ["policy_speaker.json", "policy_listener.json"])
            self.assertEqual(summary["updates"], 8)  # 4 environments × 25 steps per update
            with open(os.path.join(out, "metrics.csv")) as f:
                self.assertEqual(f.readline().strip(), "update,env_steps,episodes,mean_return,entropy")
            document = load(os.path.join(out, "policy_listener.json"))
            self.assertEqual(document["config"]["critic"], "global state and agent index")
            out = os.path.join(tmp, "tag")
            summary = json.loads(coral("mpe", "train", "--algo", "ippo", "--scenario",
                                       "simple_tag_v3", "--opponent", "agent=scripted", "--steps",
                                       "500", "--envs", "4", "--out", out, "--json").stdout)
            self.assertEqual(summary["policies"], ["policy_adversary.json"])

    def test_a_team_trains_against_an_opponent_and_any_two_teams_play(self):
        with tempfile.TemporaryDirectory() as tmp:
            for algo in ("qmix", "maddpg"):
                out = os.path.join(tmp, algo)
                summary = json.loads(coral("mpe", "train", "--algo", algo, "--scenario",
                                           "simple_tag_v3", "--opponent", "agent=scripted",
                                           "--steps", "1500", "--envs", "4", "--warmup", "500",
                                           "--batch", "32", "--out", out, "--json").stdout)
                self.assertEqual(summary["policies"], ["policy_adversary.json"])
                self.assertGreater(summary["updates"], 0)
                document = load(os.path.join(out, "policy_adversary.json"))
                self.assertEqual(document["config"]["opponents"], ["agent=scripted"])
                self.assertEqual(document["config"]["group"], "adversary")
                predators = os.path.join(out, "policy_adversary.json")
                for prey in ("scripted", "random"):
                    line = json.loads(coral("mpe", "eval", "--scenario", "simple_tag_v3",
                                            "--policy", "adversary=" + predators, "--policy",
                                            "agent=" + prey, "--episodes", "5", "--json").stdout)
                    self.assertEqual(sorted(line["returns"]), ["adversary", "agent"])
            # Both teams at once: a policy each.
            out = os.path.join(tmp, "together")
            summary = json.loads(coral("mpe", "train", "--algo", "vdn", "--scenario",
                                       "simple_tag_v3", "--steps", "1000", "--envs", "4",
                                       "--warmup", "300", "--out", out, "--json").stdout)
            self.assertEqual(summary["policies"], ["policy_adversary.json", "policy_agent.json"])
            line = json.loads(coral("mpe", "eval", "--scenario", "simple_tag_v3", "--policy",
                                    "adversary=scripted", "--policy",
                                    "agent=" + os.path.join(out, "policy_agent.json"),
                                    "--episodes", "5", "--json").stdout)
            self.assertEqual(line["episodes"], 5)
            for args, says in ((["--opponent", "prey=scripted"], "no role prey"),
                               (["--opponent", "agent=scripted", "--opponent",
                                 "adversary=scripted"], "0 of"),
                               (["--opponent", "agent"], "ROLE=FILE"),
                               (["--opponent", "agent=/no/such.json"], "such.json")):
                r = coral("mpe", "train", "--algo", "iql", "--scenario", "simple_tag_v3", *args,
                          "--steps", "100", "--out", os.path.join(tmp, "x"), check=False)
                self.assertNotEqual(r.returncode, 0, args)
                self.assertIn(says, r.stderr, args)
            r = coral("mpe", "train", "--opponent", "agent=scripted", "--out",
                      os.path.join(tmp, "x"), check=False)
            self.assertEqual(r.returncode, 2)
            self.assertIn("--opponent", r.stderr)

    def test_continuous_scenarios_play_random_numbers_and_one_hot_scripted_choices(self):
        for scenario in ("simple_push_v3", "simple_speaker_listener_v4", "simple_spread_v3"):
            plays = [json.loads(coral("mpe", "play", "--scenario", scenario, "--policy",
                                      "scripted", "--option", "continuous_actions=" + flag,
                                      "--episodes", "30", "--json").stdout)
                     for flag in ("false", "true")]
            # simple_spread's discrete play reports its team's mean return, summed in another order
            plays = [p.get("returns") or {"agent": p["mean_return"]} for p in plays]
            for role in plays[0]:
                self.assertAlmostEqual(plays[0][role], plays[1][role], places=9)
            random = json.loads(coral("mpe", "play", "--scenario", scenario, "--option",
                                      "continuous_actions=true", "--episodes", "30",
                                      "--json").stdout)
            self.assertEqual(random["policy"], "random")
            self.assertEqual(sorted(random["returns"]), sorted(plays[0]))

    def test_train_starts_from_its_preset_and_the_command_line_overrides_it(self):
        def learner(*args):
            with tempfile.TemporaryDirectory() as tmp:
                coral("mpe", "train", "--steps", "3200", *args, "--out", tmp)
                with open(os.path.join(tmp, "config.json")) as f:
                    c = json.load(f)["learner"]
                return c["envs"], c["epochs"], c["time_feature"], c["assigned_landmark"]
        self.assertEqual(learner(), (32, 5, True, True))  # the recipe that reaches the baseline
        self.assertEqual(learner("--preset", "paper"), (128, 10, False, False))  # the MAPPO paper's
        self.assertEqual(learner("--preset", "paper", "--time-feature", "--envs", "8"), (8, 10, True, False))
        self.assertEqual(learner("--no-assigned-landmark", "--epochs", "2"), (32, 2, True, False))
        r = coral("mpe", "train", "--preset", "thesis", "--out", "x", check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("coral,paper", r.stderr)

    def test_train_with_the_assigned_landmark_writes_a_policy_eval_reads(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "run")
            coral("mpe", "train", "--algo", "mappo", "--agents", "3", "--steps", "2000",
                  "--envs", "8", "--epochs", "2", "--assigned-landmark", "--seed", "3",
                  "--out", out)
            with open(os.path.join(out, "config.json")) as f:
                self.assertIs(json.load(f)["learner"]["assigned_landmark"], True)
            body = load(os.path.join(out, "policy.json"))["policy"]
            self.assertEqual(body["input"], "assigned-landmark")
            self.assertEqual(body["observation_size"], 18)
            self.assertEqual(body["layout"]["sizes"][0], 20)
            policy = os.path.join(out, "policy.json")
            line = json.loads(coral("mpe", "eval", "--policy", policy, "--agents", "3",
                                    "--episodes", "20", "--seed", "1", "--json").stdout)
            self.assertEqual(line["episodes"], 20)
            r = coral("mpe", "eval", "--policy", policy, "--agents", "4", "--episodes", "2",
                      check=False)
            self.assertEqual(r.returncode, 1)
            self.assertIn("18", r.stderr)

    def test_bench_prints_one_json_line_of_steps_per_second(self):
        for threads in ("1", "2"):
            line = coral("mpe", "bench", "--agents", "4", "--envs", "6", "--steps", "200",
                         "--threads", threads, "--json").stdout
            result = json.loads(line)
            self.assertEqual((result["agents"], result["envs"], result["threads"], result["steps"]),
                             (4, 6, int(threads), 200))
            self.assertGreater(result["env_steps_per_s"], 0)
            self.assertAlmostEqual(result["agent_steps_per_s"], 4 * result["env_steps_per_s"],
                                   delta=1e-6 * result["agent_steps_per_s"])
        for args in (["--agents", "0"], ["--envs", "0"], ["--threads", "0"], ["--steps", "x"],
                     ["--agents", "3", "--bogus"]):
            r = coral("mpe", "bench", *args, check=False)
            self.assertEqual(r.returncode, 2, (args, r.stderr))

    def test_play_and_bench_run_every_scenario_and_draw_it(self):
        with tempfile.TemporaryDirectory() as tmp:
            for name in SCENARIOS:
                lines = {policy: json.loads(coral("mpe", "play", "--scenario", name, "--policy",
                                                  policy, "--episodes", "60", "--json").stdout)
                         for policy in ("random", "scripted")}
                if name == "simple_spread_v3":
                    self.assertGreater(lines["scripted"]["mean_return"],
                                       lines["random"]["mean_return"] + 5, name)
                else:
                    random, scripted = lines["random"]["returns"], lines["scripted"]["returns"]
                    self.assertEqual(set(random), set(scripted), name)
                    self.assertEqual(lines["random"]["scenario"], name)
                png = os.path.join(tmp, name + ".png")
                coral("mpe", "play", "--scenario", name, "--episodes", "1", "--png", png)
                with open(png, "rb") as f:
                    self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", name)
                line = json.loads(coral("mpe", "bench", "--scenario", name, "--envs", "4",
                                        "--steps", "50", "--threads", "2", "--json").stdout)
                self.assertEqual((line["scenario"], line["envs"], line["threads"]), (name, 4, 2))
        tag = json.loads(coral("mpe", "play", "--scenario", "simple_tag", "--option", "num_good=2",
                               "--option", "num_adversaries=2", "--policy", "scripted:adversary",
                               "--episodes", "100", "--json").stdout)["returns"]
        self.assertGreater(tag["adversary"], 10)  # predators that chase catch random prey
        gif = os.path.join(tempfile.gettempdir(), "coral_mpe_cli_test_treasure.gif")
        try:
            coral("mpe", "play", "--scenario", "collect_treasure_v1", "--policy", "scripted",
                  "--option", "max_cycles=30", "--episodes", "1", "--gif", gif)
            self.assertEqual(gif_images(gif)[2], 31)  # the reset and 30 steps
        finally:
            if os.path.exists(gif):
                os.remove(gif)

    def test_wrong_scenarios_options_and_policies_exit_2_naming_them(self):
        for args, says in (
                (["--scenario", "simple_nope"], "simple_tag_v3"),  # the known ones listed
                (["--scenario", "simple_tag", "--option", "N=3"], "num_good"),
                (["--scenario", "simple_tag", "--option", "num_good=-1"], "num_good"),
                (["--option", "local_ratio=2"], "local_ratio"),
                (["--option", "N"], "key=value"),
                (["--scenario", "simple_tag", "--policy", "scripted:prey"], "adversary, agent"),
                (["--scenario", "simple_tag", "--policy", "assignment"], "scripted")):
            r = coral("mpe", "play", *args, check=False)
            self.assertEqual(r.returncode, 2, (args, r.stderr))
            self.assertIn(says, r.stderr, args)
        r = coral("mpe", "train", "--scenario", "simple_tag", "--time-feature", "--out", "x",
                  check=False)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("simple_spread's recipe", r.stderr)

    def test_wrong_arguments_exit_2(self):
        for args in (["mpe", "replay"], ["mpe", "replay", "/no/such/file.json", "--out", "x.json"],
                     ["mpe", "replay", os.path.join(DATA, "mpe", "spread_N3_seed0.json")]):
            r = coral(*args, check=False)
            self.assertEqual(r.returncode, 2, (args, r.stderr))


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
