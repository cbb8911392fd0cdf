#!/usr/bin/env python3
"""MPE2's own mean per-agent return and landmarks occupied at the end for a fixed policy, the
figures `coral mpe play` reports (bench/RESULTS.md puts them side by side).

  PYTHONPATH=MPE2:PettingZoo:Gymnasium bench/mpe2_returns.py N random|noop EPISODES SEED

Episodes are MPE2's own resets (reset(seed=SEED + k)); random actions from
numpy.random.default_rng(SEED). Prints one JSON line."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from mpe2_check import install_pygame_stand_in  # noqa: E402


def main():
    n, policy, episodes, seed = int(sys.argv[1]), sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    install_pygame_stand_in()
    import numpy as np
    from mpe2 import simple_spread_v3
    env = simple_spread_v3.parallel_env(N=n, max_cycles=25)
    rng = np.random.default_rng(seed)
    total, occupied = 0.0, 0
    for k in range(episodes):
        env.reset(seed=seed + k)
        while env.agents:
            actions = {a: (int(rng.integers(0, 5)) if policy == "random" else 0) for a in env.agents}
            _, rewards, _, _, _ = env.step(actions)
            total += sum(rewards.values())
        world = env.unwrapped.world
        for landmark in world.landmarks:
            nearest = min(np.linalg.norm(a.state.p_pos - landmark.state.p_pos) for a in world.agents)
            occupied += nearest < 0.1
    print(json.dumps({"agents": n, "policy": policy, "episodes": episodes, "seed": seed,
                      "mean_return": total / (episodes * n), "occupied": occupied / (episodes * n)}))


if __name__ == "__main__":
    main()
