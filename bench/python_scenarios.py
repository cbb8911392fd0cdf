#!/usr/bin/env python3
"""coral.mpe's vector_env on every MPE2 scenario, driven from a Python loop, beside MPE2's
parallel_env in one run (bench/RESULTS.md).

  python_scenarios.py --build BUILD [--mpe2 PYTHONPATH] [--seconds S] [--repeats R] [NAME ...]

For each scenario at MPE2's defaults (discrete actions, max_cycles 25): MPE2's parallel_env
(bench/mpe2_scenario_speed.py's loop; when --mpe2 gives a PYTHONPATH reaching MPE2's,
PettingZoo's and Gymnasium's sources) and coral.mpe's vector_env at E = 1024 on one thread,
step() with the batch's flat (E, N) int32 action layout (one of 25 predrawn arrays per
episode, each agent's over its own Discrete(n)), the outputs read in place. Each runner R times
(default 3) for about S seconds (default 2), interleaved, the best kept. Prints a Markdown table
of agent-steps per second and the ratio. MPE2 runs in its own process (bench/
mpe2_scenario_speed.py), so the two never share an interpreter.
"""
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIOS = ["simple_v3", "simple_adversary_v3", "simple_crypto_v3", "simple_push_v3",
             "simple_reference_v3", "simple_speaker_listener_v4", "simple_spread_v3",
             "simple_tag_v3", "simple_world_comm_v3", "collect_treasure_v1",
             "simple_formation_v1", "simple_line_v1"]
ENVS = 1024


def vector_run(name, seconds):
    import importlib
    import numpy as np
    module = importlib.import_module(f"coral.mpe.{name}")
    env = module.vector_env(num_envs=ENVS, seed=0)
    env.reset()
    probe = module.parallel_env()
    probe.reset(seed=0)
    choices = np.array([probe.action_space(a).n for a in probe.possible_agents])
    rng = np.random.default_rng(0)
    blocks = [(rng.random((ENVS, len(choices))) * choices).astype(np.int32) for _ in range(25)]
    steps, start = 0, time.perf_counter()
    deadline = start + seconds
    while time.perf_counter() < deadline:
        for block in blocks:
            env.step(block)
        steps += 25
    elapsed = time.perf_counter() - start
    return steps * ENVS * len(choices) / elapsed


def mpe2_run(mpe2_path, name, seconds):
    out = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "mpe2_scenario_speed.py"), name,
                          str(seconds)], env=dict(os.environ, PYTHONPATH=mpe2_path),
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])["agent_steps_per_s"]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", required=True)
    parser.add_argument("--mpe2")
    parser.add_argument("--seconds", type=float, default=2)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("names", nargs="*")
    args = parser.parse_intermixed_args()
    sys.path.insert(0, os.path.join(os.path.abspath(args.build), "python"))
    print("| scenario | MPE2 parallel_env agent-steps/s | coral vector_env (E = 1024) | "
          "coral / MPE2 |")
    print("|---|---:|---:|---:|")
    for name in args.names or SCENARIOS:
        best = {"mpe2": 0.0, "coral": 0.0}
        for _ in range(args.repeats):
            if args.mpe2:
                best["mpe2"] = max(best["mpe2"], mpe2_run(args.mpe2, name, args.seconds))
            best["coral"] = max(best["coral"], vector_run(name, args.seconds))
        mpe2 = best["mpe2"]
        ratio = f"{best['coral'] / mpe2:,.0f}×" if mpe2 else "–"
        shown = f"{mpe2:,.0f}" if mpe2 else "–"
        print(f"| {name} | {shown} | {best['coral']:,.0f} | {ratio} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
