"""coral.mpe through its Python API reproduces the episodes recorded from MPE2 (data/mpe, the
format of MPE.md) bit for bit: from each file's initial state, its actions give its
observations, rewards, flags and states exactly (float64 bits, -0.0 included). And vector_env's
environment e plays the episodes a parallel_env reset with e's episode seeds plays."""
import json

import numpy as np
import pytest

from coral import _coral
from coral.mpe import simple_spread_v3, simple_v3

FILES = ["spread_N3_seed0.json", "spread_N3_seed0_continuous.json", "spread_N5_seed2_lr1.json",
         "spread_N8_seed1_continuous_crowded.json", "simple_seed1.json"]


def exact(values, dtype=np.float64):
    return np.asarray(values, dtype=np.float64).astype(dtype)


def bits(array):
    array = np.ascontiguousarray(array)
    return array.view(np.int32 if array.dtype == np.float32 else np.int64)


def make_env(reference):
    params = reference["params"]
    kwargs = {"max_cycles": params["max_cycles"], "continuous_actions": params["continuous_actions"]}
    if reference["env"] == "simple_v3":
        return simple_v3.parallel_env(**kwargs)
    return simple_spread_v3.parallel_env(N=params["N"], local_ratio=params["local_ratio"], **kwargs)


@pytest.mark.parametrize("name", FILES)
def test_python_api_replays_mpe2_bit_for_bit(data_dir, name):
    reference = json.loads((data_dir / "mpe" / name).read_text())
    start = reference["initial_state"]
    from_hex = {key: np.array([[float.fromhex(x) for x in row] for row in start[key + "_hex"]])
                for key in ("agent_pos", "agent_vel", "landmark_pos")}
    env = make_env(reference)
    assert env.possible_agents == reference["agents"]
    observations, _ = env.reset(options={"initial_state": from_hex})
    agents = env.possible_agents
    expected = exact(reference["reset_obs"], np.float32)
    assert np.array_equal(bits(np.stack([observations[a] for a in agents])), bits(expected))
    continuous = reference["params"]["continuous_actions"]
    for step in reference["steps"]:
        actions = {a: (np.array(x, dtype=np.float32) if continuous else x)
                   for a, x in zip(agents, step["actions"])}
        observations, rewards, terminations, truncations, _ = env.step(actions)
        t = step["t"]
        got = np.stack([observations[a] for a in agents])
        assert np.array_equal(bits(got), bits(exact(step["obs"], np.float32))), f"obs at step {t}"
        assert np.array_equal(bits(np.array([rewards[a] for a in agents])),
                              bits(exact(step["rewards"]))), f"rewards at step {t}"
        assert [terminations[a] for a in agents] == step["terminations"]
        assert [truncations[a] for a in agents] == step["truncations"]
        assert env.agents == step["agents_alive_after"]
        n = len(agents)
        assert np.array_equal(bits(env._core.positions()[:n]), bits(exact(step["state_after"]["agent_pos"])))
        assert np.array_equal(bits(env._core.velocities()), bits(exact(step["state_after"]["agent_vel"])))
        if reference["env"] != "simple_v3":
            assert [env._core.collisions(i) for i in range(n)] == step["collisions"]
    assert env.agents == []


@pytest.mark.parametrize("continuous", [False, True])
def test_vector_env_plays_the_parallel_envs_episodes(continuous):
    envs, seed, n = 5, 123, 3
    vector = simple_spread_v3.vector_env(num_envs=envs, N=n, seed=seed, threads=2,
                                         continuous_actions=continuous)
    observations, _ = vector.reset()
    singles = [simple_spread_v3.parallel_env(N=n, continuous_actions=continuous) for _ in range(envs)]
    seeds = [_coral.mpe.episode_seeds(seed, e, 2) for e in range(envs)]
    for e, single in enumerate(singles):
        first, _ = single.reset(seed=seeds[e][0])
        assert np.array_equal(np.stack(list(first.values())), observations[e])
    rng = np.random.default_rng(5)
    for t in range(30):  # through the auto-reset at step 25
        if continuous:
            actions = rng.random((envs, n, 5), dtype=np.float32)
        else:
            actions = rng.integers(0, 5, size=(envs, n))
        observations, rewards, terminations, truncations, infos = vector.step(actions)
        for e, single in enumerate(singles):
            obs, rew, term, trunc, _ = single.step(dict(zip(single.possible_agents, actions[e])))
            assert np.array_equal(rewards[e], list(rew.values()))
            assert list(truncations[e]) == list(trunc.values())
            if t == 24:  # the episode ended: its last observation is final_obs
                assert infos["_final_obs"][e]
                assert np.array_equal(infos["final_obs"][e], np.stack(list(obs.values())))
                obs, _ = single.reset(seed=seeds[e][1])
            else:
                assert not infos["_final_obs"][e]
            assert np.array_equal(observations[e], np.stack(list(obs.values())))
