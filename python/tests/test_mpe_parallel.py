"""coral.mpe's simple_spread_v3 and simple_v3 parallel_env and env against the PettingZoo API
contract (the parallel and AEC API documentation): agents and spaces, reset/step return types,
shapes and dtypes, seeding, truncation at max_cycles emptying the agents list, state(), render(),
and the errors of bad input. mpe_api.py holds the checks test_mpe_scenarios.py runs on every
MPE2 module."""
import numpy as np
import pytest

import coral
import mpe_api
from coral import spaces
from coral.mpe import simple_spread_v3, simple_v3


def random_actions(env, rng):
    return {a: env.action_space(a).sample() for a in env.agents} if rng is None else {
        a: int(rng.integers(5)) for a in env.agents}


@pytest.mark.parametrize("n", [1, 3, 8])
def test_reset_and_step_follow_the_parallel_api(n):
    env = simple_spread_v3.parallel_env(N=n)
    assert env.possible_agents == [f"agent_{i}" for i in range(n)]
    assert env.agents == []
    assert env.metadata["name"] == "simple_spread_v3" and env.metadata["is_parallelizable"]
    observations, infos = env.reset(seed=42)
    assert env.agents == env.possible_agents and env.num_agents == n == env.max_num_agents
    assert set(observations) == set(infos) == set(env.agents)
    for agent in env.agents:
        space = env.observation_space(agent)
        assert space.shape == (6 * n,) and space.dtype == np.float32
        assert env.action_space(agent) == spaces.Discrete(5)
        assert observations[agent].shape == (6 * n,) and observations[agent].dtype == np.float32
        assert space.contains(observations[agent])
        assert infos[agent] == {}
    rng = np.random.default_rng(0)
    for t in range(1, 26):
        assert env.agents == env.possible_agents
        observations, rewards, terminations, truncations, infos = env.step(random_actions(env, rng))
        for table in (observations, rewards, terminations, truncations, infos):
            assert set(table) == set(env.possible_agents)
        for agent in env.possible_agents:
            assert env.observation_space(agent).contains(observations[agent])
            assert isinstance(rewards[agent], float) and rewards[agent] <= 0
            assert terminations[agent] is False
            assert truncations[agent] is (t == 25)
    assert env.agents == []  # truncated by max_cycles: no live agent until the next reset
    with pytest.raises(RuntimeError, match="call reset"):
        env.step({})


def test_same_seed_same_episode_and_none_continues_the_stream():
    mpe_api.check_seeding(simple_spread_v3.parallel_env)


def test_observations_are_new_arrays_every_step():
    env = simple_spread_v3.parallel_env()
    first, _ = env.reset(seed=1)
    kept = {a: o.copy() for a, o in first.items()}
    second, *_ = env.step({a: 4 for a in env.agents})
    env.step({a: 4 for a in env.agents})
    assert all(np.array_equal(first[a], kept[a]) for a in kept)  # not overwritten
    assert all(second[a] is not first[a] for a in kept)


def test_state_is_the_observations_concatenated():
    env = simple_spread_v3.parallel_env(N=3)
    assert env.state_space.shape == (54,)
    mpe_api.check_state(env)


def test_continuous_actions_take_five_floats():
    env = simple_spread_v3.parallel_env(continuous_actions=True)
    env.reset(seed=0)
    space = env.action_space("agent_0")
    assert space.shape == (5,) and space.dtype == np.float32
    observations, *_ = env.step({a: env.action_space(a).sample() for a in env.agents})
    assert all(env.observation_space(a).contains(o) for a, o in observations.items())
    with pytest.raises(ValueError, match=r"agent_1 has shape \(4,\)"):
        env.step({"agent_0": np.zeros(5, np.float32), "agent_1": np.zeros(4, np.float32),
                  "agent_2": np.zeros(5, np.float32)})
    with pytest.raises(TypeError, match="agent_0"):
        env.step({a: "left" for a in env.agents})


def test_bad_actions_raise_clear_errors():
    env = simple_spread_v3.parallel_env()
    env.reset(seed=0)
    with pytest.raises(KeyError, match="no action for agent_2"):
        env.step({"agent_0": 1, "agent_1": 1})
    with pytest.raises(KeyError, match="unknown agent 'agent_7'"):
        env.step({"agent_0": 1, "agent_1": 1, "agent_2": 1, "agent_7": 1})
    with pytest.raises(ValueError, match="action of agent_1 is 5, outside Discrete"):
        env.step({"agent_0": 1, "agent_1": 5, "agent_2": 1})
    with pytest.raises(TypeError, match="action of agent_0 is a float"):
        env.step({"agent_0": 1.5, "agent_1": 1, "agent_2": 1})
    with pytest.raises(TypeError, match="dict"):
        env.step([1, 1, 1])
    with pytest.raises(KeyError, match="unknown agent 'adversary_0'"):
        env.observation_space("adversary_0")
    # numpy integers (what action_space.sample() gives) and one-element arrays are actions
    env.step({"agent_0": np.int64(1), "agent_1": np.array([2]), "agent_2": True})
    assert env.agents  # the failed steps did not count


def test_options_and_arguments_are_checked():
    with pytest.raises(coral.Error, match=r"option local_ratio is 1.5, not a number in \[0.0, 1.0\]"):
        simple_spread_v3.parallel_env(local_ratio=1.5)
    with pytest.raises(coral.Error, match="option N is 2.5, not an integer"):
        simple_spread_v3.parallel_env(N=2.5)
    with pytest.raises(TypeError, match="unexpected keyword argument 'n'.*N, local_ratio"):
        simple_spread_v3.parallel_env(n=3)
    with pytest.raises(ValueError, match="rgb_array"):
        simple_spread_v3.parallel_env(render_mode="ansi")
    # every MPE2 option is implemented: none is refused at a value other than its default
    env = simple_spread_v3.parallel_env(terminate_on_success=True, curriculum=True,
                                        num_agent_neighbors=1, num_landmark_neighbors=2,
                                        dynamic_rescaling=True, benchmark_data=True)
    assert env.observation_space("agent_0").shape == (2 + 2 + 2 * 2 + 2 * 1 + 2 * 1,)
    env = simple_spread_v3.parallel_env()
    env.reset(seed=0, options={"options": 1})  # unknown options are ignored, as PettingZoo tests
    with pytest.raises(ValueError, match=r"agent_pos must be 3 \(x, y\) pairs"):
        env.reset(options={"initial_state": {"agent_pos": [[0, 0]], "agent_vel": np.zeros((3, 2)),
                                             "landmark_pos": np.zeros((3, 2))}})
    with pytest.raises(ValueError, match="initial_state lacks \\['agent_vel'\\]"):
        env.reset(options={"initial_state": {"agent_pos": np.zeros((3, 2)),
                                             "landmark_pos": np.zeros((3, 2))}})


def test_render_returns_the_frame_mpe2_draws():
    env = simple_spread_v3.parallel_env(render_mode="rgb_array")
    env.reset(seed=0)
    for _ in range(3):
        env.step({a: 2 for a in env.agents})
    image = env.render()
    assert image.shape == (700, 700, 3) and image.dtype == np.uint8
    colours = {tuple(c) for c in np.unique(image.reshape(-1, 3), axis=0)}
    # a white screen, agents in MPE2's (0.35, 0.35, 0.85) × 200, landmarks in 0.25 × 200, black
    # borders
    assert {(255, 255, 255), (70, 70, 170), (50, 50, 50), (0, 0, 0)} <= colours
    with pytest.warns(UserWarning, match="render_mode"):
        assert simple_spread_v3.parallel_env().render() is None


def test_simple_v3_has_one_agent_and_four_numbers():
    env = simple_v3.parallel_env()
    observations, _ = env.reset(seed=0)
    assert env.agents == ["agent_0"] and observations["agent_0"].shape == (4,)
    _, rewards, *_ = env.step({"agent_0": 0})
    position = env._core.positions()
    assert rewards["agent_0"] == -float(np.sum(np.square(position[0] - position[1])))


def test_aec_env_cycles_through_the_agents():
    env = simple_spread_v3.env(N=3)
    env.reset(seed=11)
    parallel = simple_spread_v3.parallel_env(N=3)
    parallel.reset(seed=11)
    rng = np.random.default_rng(0)
    iterations, rewards_seen = 0, []
    pending = {}
    for agent in env.agent_iter():
        observation, reward, termination, truncation, info = env.last()
        assert env.observation_space(agent).contains(observation)
        iterations += 1
        if termination or truncation:
            action = None
        else:
            action = int(rng.integers(5))
            pending[agent] = action
        env.step(action)
        if len(pending) == 3:  # the world stepped: the parallel env steps the same actions
            _, rewards, *_ = parallel.step(pending)
            assert env.rewards == rewards
            rewards_seen.append(rewards)
            pending = {}
    assert iterations == 25 * 3 + 3  # 25 cycles, then one dead step per agent
    assert env.agents == [] and len(rewards_seen) == 25
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="agent_0 is 9"):
        env.step(9)
