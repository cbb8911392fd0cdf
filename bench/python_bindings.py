#!/usr/bin/env python3
"""coral.mpe driven from a Python loop vs MPE2, in one run (issue 17; bench/run.d/python_bindings.sh).

  python_bindings.py --build BUILD [--mpe2 PYTHONPATH] [--seconds S] [--repeats R] [--json]

Agent-steps per second of simple_spread_v3 at N = 3 and 8 for:
- MPE2's parallel_env (when --mpe2 gives a PYTHONPATH reaching MPE2's, PettingZoo's and
  Gymnasium's sources; see tools/mpe2_check.py) and coral.mpe's parallel_env, both driven by
  the one loop of bench/mpe2_speed.py (dicts of predrawn random actions, reset when the agents
  list empties);
- coral.mpe's vector_env at E = 1, 64 and 1024 on one thread: step() with an (E, N) int32
  array, one of 25 predrawn per episode, the outputs read in place.
- for reference, the same batch stepped by C++ alone: `coral mpe bench --envs 1024 --threads 1`
  (when BUILD/coral exists), so that the table shows what the Python loop costs.
Each runner runs R times (default 3) for about S seconds (default 2), interleaved in that
order, and its best run is kept (the machine is shared; the best run is the least disturbed).
Prints a Markdown table with the ratios to MPE2's parallel_env (per agent-step), or JSON lines.
Debian's /usr/bin/python3 (numpy); MPE2 needs python3-cloudpickle and a pygame stand-in (the
one of tools/mpe2_check.py).
"""
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "tools"))

ENVS = (1, 64, 1024)


def vector_run(simple_spread_v3, n, envs, seconds):
    import numpy as np
    env = simple_spread_v3.vector_env(num_envs=envs, N=n, seed=0)
    env.reset()
    rng = np.random.default_rng(0)
    blocks = [rng.integers(0, 5, size=(envs, n)).astype(np.int32) for _ in range(25)]
    steps = 0
    start = time.perf_counter()
    deadline, now = start + seconds, start
    while now < deadline:
        for actions in blocks:  # an episode; the clock is read every 25 steps
            env.step(actions)
        steps += 25
        now = time.perf_counter()
    elapsed = now - start
    return {"agents": n, "envs": envs, "env_steps": steps * envs, "seconds": elapsed,
            "agent_steps_per_s": steps * envs * n / elapsed}


def cpp_run(binary, n, envs, seconds):
    """`coral mpe bench`: the batch stepped by a C++ loop (about `seconds` of steps)."""
    steps = max(25, int(seconds * 2e7 / (n * envs)))  # ~20 M agent-steps/s on a quiet core
    out = subprocess.run([binary, "mpe", "bench", "--agents", str(n), "--envs", str(envs),
                          "--threads", "1", "--steps", str(steps), "--json"], check=True,
                         capture_output=True, text=True).stdout
    result = json.loads(out)
    return {"agents": n, "envs": envs, "agent_steps_per_s": result["agent_steps_per_s"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default="build", help="the build folder (its python/ has coral)")
    parser.add_argument("--mpe2", default="", help="PYTHONPATH of MPE2, PettingZoo and Gymnasium")
    parser.add_argument("--seconds", type=float, default=2.0)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", action="store_true", help="one JSON line per runner")
    args = parser.parse_args()
    sys.path.insert(0, os.path.join(os.path.abspath(args.build), "python"))
    from coral.mpe import simple_spread_v3 as coral_spread  # noqa: E402
    from mpe2_speed import run as parallel_run  # noqa: E402  (the loop MPE2 is measured with)
    mpe2_spread = None
    if args.mpe2:
        sys.path[:0] = args.mpe2.split(":")
        from mpe2_check import install_pygame_stand_in  # noqa: E402
        install_pygame_stand_in()
        from mpe2 import simple_spread_v3 as mpe2_spread  # noqa: E402

    runners = []  # (label, envs, function)
    for n in (3, 8):
        if mpe2_spread is not None:
            runners.append((n, "MPE2 parallel_env", 1, lambda n=n: parallel_run(n, args.seconds, "predrawn", mpe2_spread)))
        runners.append((n, "coral parallel_env", 1, lambda n=n: parallel_run(n, args.seconds, "predrawn", coral_spread)))
        for envs in ENVS:
            runners.append((n, "coral vector_env", envs, lambda n=n, e=envs: vector_run(coral_spread, n, e, args.seconds)))
        binary = os.path.join(args.build, "coral")
        if os.path.exists(binary):
            runners.append((n, "C++ loop (coral mpe bench)", 1024,
                            lambda n=n: cpp_run(binary, n, 1024, args.seconds)))
    best = {}
    for _ in range(args.repeats):
        for n, label, envs, function in runners:
            result = function()
            key = (n, label, envs)
            if key not in best or result["agent_steps_per_s"] > best[key]["agent_steps_per_s"]:
                best[key] = result
    if args.json:
        for (n, label, envs), result in best.items():
            print(json.dumps({"runner": label, "N": n, "E": envs, **result}))
        return 0
    print("| N | runner | E | agent-steps/s | µs per agent-step | × MPE2 parallel_env |")
    print("|---:|---|---:|---:|---:|---:|")
    for (n, label, envs), result in best.items():
        rate = result["agent_steps_per_s"]
        baseline = best.get((n, "MPE2 parallel_env", 1))
        ratio = f"{rate / baseline['agent_steps_per_s']:,.0f}×" if baseline else "–"
        if label.startswith("MPE2"):
            ratio = "1×"
        print(f"| {n} | {label} | {envs} | {rate:,.0f} | {1e6 / rate:.3f} | {ratio} |")
    if mpe2_spread is None:
        print("\nMPE2 not measured: give --mpe2 PYTHONPATH (see tools/mpe2_check.py).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
