#!/usr/bin/env python3
"""MPE2's speed on any of its scenarios: the baseline loop a user would write (for
bench/run.d/mpe_scenarios.sh).

  mpe2_scenario_speed.py NAME SECONDS

NAME is MPE2's module name (simple_tag_v3, collect_treasure_v1, …). MPE2 (with PettingZoo and
Gymnasium) must be importable: PYTHONPATH reaching their sources (tools/mpe2_check.py says how
they are fetched). `parallel_env()` with its defaults (discrete actions, max_cycles 25),
reset(seed=0) and then reset() whenever the agents list empties, for about SECONDS of wall time
(resets included); prints one JSON line {"scenario", "agents", "env_steps_per_s",
"agent_steps_per_s", ...}, an env step being one parallel step of every agent. The actions are
drawn from a numpy Generator for a whole episode at each reset, each agent over its own
Discrete(n) (one `integers` call per agent per episode: the cheapest honest source, as
bench/mpe2_speed.py measures for simple_spread), so the time measured is MPE2's.
"""
import importlib
import json
import os
import sys
import time

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")  # one JSON line on stdout, no banner
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from mpe2_check import install_pygame_stand_in  # noqa: E402  (the one stand-in, shared)


def run(name, seconds, package="mpe2"):
    import numpy as np
    module = importlib.import_module(f"{package}.{name}")
    env = module.parallel_env()
    env.reset(seed=0)
    agents = list(env.possible_agents)
    choices = [env.action_space(a).n for a in agents]
    rng = np.random.default_rng(0)
    cycles = env.unwrapped.max_cycles if hasattr(env, "unwrapped") else 25
    block, row = None, cycles
    steps = 0
    start = time.perf_counter()
    deadline = start + seconds
    now = start
    while now < deadline:
        for _ in range(25):  # check the clock every 25 steps
            if not env.agents:
                env.reset()
                row = cycles  # a new episode: draw its actions
            if row >= cycles:
                block = [rng.integers(0, n, size=cycles).tolist() for n in choices]
                row = 0
            env.step({a: block[i][row] for i, a in enumerate(agents)})
            row += 1
            steps += 1
        now = time.perf_counter()
    elapsed = now - start
    n = len(agents)
    return {"scenario": name, "agents": n, "env_steps_per_s": steps / elapsed,
            "agent_steps_per_s": steps * n / elapsed, "env_steps": steps, "seconds": elapsed}


def main():
    if len(sys.argv) != 3:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    install_pygame_stand_in()
    print(json.dumps(run(sys.argv[1], float(sys.argv[2]))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
