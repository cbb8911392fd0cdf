#!/usr/bin/env python3
"""Opt-in check of the Python module coral against the real MPE2, PettingZoo and Gymnasium (not
run by CI; issue 17).

  tools/mpe2_python_check.py --build BUILD --peer PYTHONPATH [--episodes K]

PYTHONPATH reaches MPE2's, PettingZoo's and Gymnasium's sources, as for tools/mpe2_check.py
(whose load_peer and pygame stand-in this uses). With pettingzoo and gymnasium importable,
coral's environments subclass their base classes and use gymnasium's spaces, so:

1. Lockstep: MPE2's simple_spread_v3 (N in 1, 2, 3, 5, 8, discrete and continuous actions,
   local ratios cycling through 0.5, 0.0, 1.0) and simple_v3 parallel_env, and coral.mpe's, are
   stepped side by side for K episodes each (default 5) from MPE2's reset state (passed to coral
   as options={"initial_state": ...}) with the same random actions; every observation (float32
   bits), reward (float64 bits), flag and the agents list must be equal.
2. PettingZoo's own API tests: pettingzoo.test.parallel_api_test on coral.mpe's parallel_env and
   coral.coverage's environments, pettingzoo.test.api_test on coral.mpe's env().
3. Gymnasium's gymnasium.utils.env_checker.check_env on coral.gym.GridWorld.

Prints one line per check; exit status 0 when all pass, 1 otherwise, 2 on a usage or setup error.
"""
import argparse
import os
import sys
import traceback

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpe2_check import load_peer  # noqa: E402

LOCAL_RATIOS = (0.5, 0.0, 1.0)


def mpe2_state(env):
    world = env.unwrapped.world
    return {"agent_pos": [a.state.p_pos.tolist() for a in world.agents],
            "agent_vel": [a.state.p_vel.tolist() for a in world.agents],
            "landmark_pos": [l.state.p_pos.tolist() for l in world.landmarks]}


def lockstep(np, theirs, ours, seed, continuous):
    """Steps MPE2's env `theirs` and coral's `ours` together; the first difference, or None."""
    observations, _ = theirs.reset(seed=seed)
    mine, _ = ours.reset(options={"initial_state": mpe2_state(theirs)})
    rng = np.random.default_rng(1000 + seed)
    t = 0
    while True:
        for agent in theirs.possible_agents:
            a, b = np.asarray(observations[agent], np.float32), mine[agent]
            if a.tobytes() != b.tobytes():
                return f"step {t}: observation of {agent}: MPE2 {a.tolist()} coral {b.tolist()}"
        if theirs.agents != ours.agents:
            return f"step {t}: agents MPE2 {theirs.agents} coral {ours.agents}"
        if not theirs.agents:
            return None
        t += 1
        if continuous:
            actions = {a: rng.random(5, dtype=np.float32) for a in theirs.agents}
        else:
            actions = {a: int(rng.integers(0, 5)) for a in theirs.agents}
        observations, rewards, terminations, truncations, _ = theirs.step(actions)
        mine, my_rewards, my_terminations, my_truncations, _ = ours.step(actions)
        for agent in theirs.possible_agents:
            if np.float64(rewards[agent]).tobytes() != np.float64(my_rewards[agent]).tobytes():
                return f"step {t}: reward of {agent}: MPE2 {rewards[agent]!r} coral {my_rewards[agent]!r}"
            if (bool(terminations[agent]), bool(truncations[agent])) != (
                    my_terminations[agent], my_truncations[agent]):
                return f"step {t}: flags of {agent} differ"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", required=True, help="the build folder (its python/ has coral)")
    parser.add_argument("--peer", required=True, help="PYTHONPATH of MPE2, PettingZoo, Gymnasium")
    parser.add_argument("--episodes", type=int, default=5)
    args = parser.parse_args()
    try:
        peer = load_peer(args.peer)
    except ImportError as error:
        print(f"mpe2_python_check: cannot import the peer: {error}", file=sys.stderr)
        return 2
    sys.path.insert(0, os.path.join(os.path.abspath(args.build), "python"))
    import coral  # noqa: E402  (after pettingzoo and gymnasium are importable)
    from coral import _api, spaces
    if not (_api.PETTINGZOO and _api.GYMNASIUM and spaces.GYMNASIUM):
        print("mpe2_python_check: coral did not pick up pettingzoo and gymnasium", file=sys.stderr)
        return 2
    np = peer.np
    failures = 0

    def report(name, problem):
        nonlocal failures
        failures += problem is not None
        print(f"{'FAIL' if problem else 'ok  '} {name}{': ' + problem if problem else ''}")

    for continuous in (False, True):
        for k, n in enumerate((1, 2, 3, 5, 8)):
            ratio = LOCAL_RATIOS[k % len(LOCAL_RATIOS)]
            theirs = peer.spread.parallel_env(N=n, local_ratio=ratio, continuous_actions=continuous)
            ours = coral.mpe.simple_spread_v3.parallel_env(N=n, local_ratio=ratio,
                                                          continuous_actions=continuous)
            problem = None
            for seed in range(args.episodes):
                problem = problem or lockstep(np, theirs, ours, seed, continuous)
            report(f"lockstep simple_spread_v3 N={n} local_ratio={ratio} continuous={continuous}, "
                   f"{args.episodes} episodes", problem)
        theirs = peer.simple.parallel_env(continuous_actions=continuous)
        ours = coral.mpe.simple_v3.parallel_env(continuous_actions=continuous)
        problem = None
        for seed in range(args.episodes):
            problem = problem or lockstep(np, theirs, ours, seed, continuous)
        report(f"lockstep simple_v3 continuous={continuous}, {args.episodes} episodes", problem)

    from pettingzoo.test import api_test, parallel_api_test

    def attempt(name, check):
        try:
            check()
            report(name, None)
        except Exception as error:  # noqa: BLE001 (every failure of a foreign test is reported)
            report(name, f"{type(error).__name__}: {error}\n{traceback.format_exc()}")

    for continuous in (False, True):
        attempt(f"pettingzoo parallel_api_test coral.mpe simple_spread_v3 continuous={continuous}",
                lambda c=continuous: parallel_api_test(
                    coral.mpe.simple_spread_v3.parallel_env(continuous_actions=c), num_cycles=200))
        attempt(f"pettingzoo api_test coral.mpe simple_spread_v3.env continuous={continuous}",
                lambda c=continuous: api_test(coral.mpe.simple_spread_v3.env(continuous_actions=c),
                                              num_cycles=200))
    attempt("pettingzoo parallel_api_test coral.coverage multigrid_v0",
            lambda: parallel_api_test(coral.coverage.multigrid_v0.parallel_env(), num_cycles=200))
    attempt("pettingzoo parallel_api_test coral.coverage arena_v0",
            lambda: parallel_api_test(coral.coverage.arena_v0.parallel_env(), num_cycles=200))
    from gymnasium.utils.env_checker import check_env
    attempt("gymnasium check_env coral.gym.GridWorld",
            lambda: check_env(coral.gym.GridWorld(), skip_render_check=True))
    print(f"mpe2_python_check: {failures} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
