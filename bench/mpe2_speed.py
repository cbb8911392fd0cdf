#!/usr/bin/env python3
"""MPE2's simple_spread_v3 speed: the baseline loop a user would write (for bench/run.d/mpe.sh).

  mpe2_speed.py N SECONDS [--actions predrawn|rng|sample]

MPE2 (with PettingZoo and Gymnasium) must be importable: PYTHONPATH reaching their sources (see
tools/mpe2_check.py). `parallel_env(N=N, max_cycles=25)`, discrete actions, reset(seed=0) and then
reset() whenever the agents list empties, for about SECONDS of wall time (resets included); prints
one JSON line {"agents", "env_steps_per_s", "agent_steps_per_s", ...}, an env step being one
parallel step of all N agents.

Actions: random discrete actions from a numpy Generator, drawn for a whole episode at each reset
(`predrawn`, the default: one rng.integers call per 25 steps). Measured alone on this 2-core VM
(timeit, per env step): predrawn 0.7 µs (N=3) / 1.0 µs (N=8), a per-step `rng.integers(0, 5, N)`
(`rng`) 6.1 / 6.6 µs, `env.action_space(a).sample()` for each agent (`sample`) 7.6 / 19 µs,
against ~250-350 / ~1250 µs for MPE2's step itself; so none of them dominates (at most ~2-3 %,
within run-to-run noise in whole runs) and predrawn, the cheapest, is used: the time measured is
MPE2's, not the action source's.

pygame (rendering only) is replaced by a stand-in when it cannot be imported: MPE2 builds an
off-screen Surface and a Font once in the constructor and draws nothing without render().
"""
import json
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from mpe2_check import install_pygame_stand_in  # noqa: E402  (the one stand-in, shared)


def run(n, seconds, actions="predrawn", simple_spread_v3=None):
    """The loop; `simple_spread_v3` is the module whose parallel_env runs (MPE2's by default,
    coral.mpe's for bench/python_bindings.py: the same loop for both)."""
    import numpy as np
    if simple_spread_v3 is None:
        from mpe2 import simple_spread_v3

    env = simple_spread_v3.parallel_env(N=n, max_cycles=25)
    env.reset(seed=0)
    agents = list(env.possible_agents)
    rng = np.random.default_rng(0)
    spaces = [env.action_space(a) for a in agents]
    for i, s in enumerate(spaces):
        s.seed(i)
    block, row = None, 0
    steps = 0
    start = time.perf_counter()
    deadline = start + seconds
    now = start
    while now < deadline:
        for _ in range(25):  # check the clock every 25 steps
            if not env.agents:
                env.reset()
                row = 25  # a new episode: draw its actions
            if actions == "predrawn":
                if block is None or row >= 25:
                    block, row = rng.integers(0, 5, size=(25, n)).tolist(), 0
                act = dict(zip(agents, block[row]))
                row += 1
            elif actions == "rng":
                act = dict(zip(agents, rng.integers(0, 5, size=n).tolist()))
            else:
                act = {a: s.sample() for a, s in zip(agents, spaces)}
            env.step(act)
            steps += 1
        now = time.perf_counter()
    elapsed = now - start
    return {"agents": n, "env_steps_per_s": steps / elapsed, "agent_steps_per_s": steps * n / elapsed,
            "env_steps": steps, "seconds": elapsed, "actions": actions}


def main():
    args = sys.argv[1:]
    actions = "predrawn"
    if "--actions" in args:
        i = args.index("--actions")
        actions = args[i + 1]
        del args[i:i + 2]
    if len(args) != 2 or actions not in ("predrawn", "rng", "sample"):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    install_pygame_stand_in()
    print(json.dumps(run(int(args[0]), float(args[1]), actions)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
