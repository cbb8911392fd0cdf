"""coral.mpe through its Python API reproduces the episodes recorded from MPE2 (data/mpe, the
format of MPE.md, and every file of format "mpe2-reference/2", tools/mpe2_episodes.py's, of
every scenario that is built) bit for bit: from each file's initial state (positions,
velocities, communication, the scenario's memory), its actions (and collect_treasure's recorded
draws) give its observations, rewards, flags and states exactly (float64 bits, -0.0 included).
And vector_env's environment e plays the episodes a parallel_env reset with e's episode seeds
plays."""
import importlib
import json

import numpy as np
import pytest

from coral import _coral
from coral.mpe import simple_spread_v3, simple_v3
from conftest import DATA
from mpe_cases import need

FILES = ["spread_N3_seed0.json", "spread_N3_seed0_continuous.json", "spread_N5_seed2_lr1.json",
         "spread_N8_seed1_continuous_crowded.json", "simple_seed1.json"]


def reference_2_files():
    """The names of data/mpe's files of format mpe2-reference/2."""
    names = []
    for path in sorted((DATA / "mpe").glob("*.json")):
        with open(path) as file:
            if json.load(file).get("format") == "mpe2-reference/2":
                names.append(path.name)
    return names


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


def state_bits(value):
    return bits(np.asarray(value, dtype=np.float64).reshape(-1))


@pytest.mark.parametrize("name", reference_2_files())
def test_parallel_env_replays_mpe2_reference_2_bit_for_bit(data_dir, name):
    reference = json.loads((data_dir / "mpe" / name).read_text())
    module = reference["env"]
    need(module)
    env = importlib.import_module(f"coral.mpe.{module}").parallel_env(**reference["params"])
    agents = env.possible_agents
    assert agents == reference["agents"]
    assert [env.observation_space(a).shape[0] for a in agents] == reference["observation_sizes"]
    spaces = [{"box": env.action_space(a).shape[0]} if env.continuous_actions
              else {"discrete": int(env.action_space(a).n)} for a in agents]
    assert spaces == reference["action_spaces"]
    if "curriculum_stage" in reference:
        env.unwrapped.set_curriculum_stage(reference["curriculum_stage"])
    observations, _ = env.reset(options={"initial_state": reference["initial_state"]})
    for agent, expected in zip(agents, reference["reset_obs"]):
        assert np.array_equal(bits(observations[agent]), bits(exact(expected, np.float32))), agent
    continuous = reference["params"]["continuous_actions"]
    for step in reference["steps"]:
        t = step["t"]
        actions = {a: (np.array(x, dtype=np.float32) if continuous else x)
                   for a, x in zip(agents, step["actions"])}
        env._core.set_draws(step.get("draws"))  # the numbers MPE2 drew in the step, if any
        observations, rewards, terminations, truncations, _ = env.step(actions)
        for agent, expected in zip(agents, step["obs"]):
            assert np.array_equal(bits(observations[agent]),
                                  bits(exact(expected, np.float32))), f"obs of {agent} at step {t}"
        assert np.array_equal(bits(np.array([rewards[a] for a in agents])),
                              bits(exact(step["rewards"]))), f"rewards at step {t}"
        assert [terminations[a] for a in agents] == step["terminations"], t
        assert [truncations[a] for a in agents] == step["truncations"], t
        ended = any(step["terminations"]) or any(step["truncations"])
        assert (env.agents == []) is ended
        after = step["state_after"]
        n = len(agents)
        positions = env._core.positions()
        for got, key in ((positions[:n], "agent_pos"), (env._core.velocities(), "agent_vel"),
                         (positions[n:], "landmark_pos"), (env._core.comm(), "agent_c")):
            assert np.array_equal(state_bits(got), state_bits(after[key])), f"{key} at step {t}"
        assert env._core.memory() == after["memory"], f"memory at step {t}"
    assert env.agents == []
