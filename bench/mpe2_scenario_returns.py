#!/usr/bin/env python3
"""MPE2's own returns per role under uniform random actions, for every scenario or the named
ones: the "random" column that coral's scripted baselines (envs/mpe/scripted.h) are reported
beside (bench/RESULTS.md), to check that coral's random returns are MPE2's.

  PYTHONPATH=MPE2:PettingZoo:Gymnasium /usr/bin/python3 bench/mpe2_scenario_returns.py \
      [--episodes K] [--seed S] [NAME ...]

NAME is MPE2's module name (simple_tag_v3, collect_treasure_v1, …; default: all twelve).
`parallel_env()` with its defaults (discrete actions, max_cycles 25); episode k is
reset(seed=S + k); each agent's action uniform over its own Discrete(n) from
numpy.random.default_rng(S). Prints one JSON line per scenario:
{"scenario", "episodes", "returns": {role: mean return per agent per episode}}, the role being
the agent's name without its trailing _k (adversary_0 → adversary, leadadversary_0 →
leadadversary). A pygame stand-in is installed when pygame cannot be imported (rendering only)."""
import argparse
import importlib
import json
import os
import sys

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")  # one JSON line a scenario, no banner
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from mpe2_check import install_pygame_stand_in  # noqa: E402  (the one stand-in, shared)

SCENARIOS = ["simple_v3", "simple_spread_v3", "simple_speaker_listener_v4", "simple_reference_v3",
             "simple_crypto_v3", "simple_push_v3", "simple_adversary_v3", "simple_tag_v3",
             "simple_world_comm_v3", "collect_treasure_v1", "simple_formation_v1",
             "simple_line_v1"]


def role(agent):
    return agent.rsplit("_", 1)[0]


def returns(name, episodes, seed):
    import numpy as np
    env = importlib.import_module(f"mpe2.{name}").parallel_env()
    rng = np.random.default_rng(seed)
    agents = list(env.possible_agents)
    total = {a: 0.0 for a in agents}
    for k in range(episodes):
        env.reset(seed=seed + k)
        while env.agents:
            actions = {a: int(rng.integers(0, env.action_space(a).n)) for a in env.agents}
            _, rewards, _, _, _ = env.step(actions)
            for a, r in rewards.items():
                total[a] += r
    env.close()
    by_role, count = {}, {}
    for a in agents:
        by_role[role(a)] = by_role.get(role(a), 0.0) + total[a]
        count[role(a)] = count.get(role(a), 0) + 1
    return {r: by_role[r] / (count[r] * episodes) for r in by_role}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("names", nargs="*", default=SCENARIOS)
    args = parser.parse_args()
    if args.episodes < 1:
        parser.error("--episodes must be at least 1")
    install_pygame_stand_in()
    for name in args.names:
        if name not in SCENARIOS:
            parser.error(f"unknown scenario {name!r}; MPE2's are {', '.join(SCENARIOS)}")
        print(json.dumps({"scenario": name, "episodes": args.episodes,
                          "returns": returns(name, args.episodes, args.seed)}), flush=True)


if __name__ == "__main__":
    main()
