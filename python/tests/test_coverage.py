"""coral.coverage's multigrid_v0 and arena_v0 against the PettingZoo parallel API contract,
their thesis configurations, and the thesis' Table 5.1 team policy (coral arena import-table)
driving the arena from Python as well as `coral arena eval` says it does."""
import numpy as np
import pytest

from coral import policy as policies
from coral.coverage import arena_v0, multigrid_v0


@pytest.mark.parametrize("make", [lambda: multigrid_v0.parallel_env(),
                                  lambda: arena_v0.parallel_env(task="stations"),
                                  lambda: multigrid_v0.parallel_env(N=4)])
def test_parallel_api_contract(make):
    env = make()
    n = len(env.possible_agents)
    observations, infos = env.reset(seed=0)
    assert env.agents == env.possible_agents and set(infos) == set(env.agents)
    for agent in env.agents:
        assert observations[agent].shape == (n, 2) and observations[agent].dtype == np.int64
        assert env.observation_space(agent).contains(observations[agent])
    rng = np.random.default_rng(0)
    steps = 0
    while env.agents:
        observations, rewards, terminations, truncations, infos = env.step(
            {a: int(rng.integers(4)) for a in env.agents})
        steps += 1
        assert len(set(rewards.values())) == 1  # the team reward
        for agent in observations:
            assert env.observation_space(agent).contains(observations[agent])
    assert env.agents == [] and steps <= env.config["max_steps"]
    outcome = next(iter(infos.values()))["outcome"]
    assert outcome in ("success", "collision", "truncated")
    assert all(terminations.values()) == (outcome != "truncated")
    # seeding
    first, _ = env.reset(seed=5)
    again, _ = make().reset(seed=5)
    assert all(np.array_equal(first[a], again[a]) for a in first)


def test_the_thesis_configurations():
    grid = multigrid_v0.parallel_env()
    observations, _ = grid.reset(seed=0)
    assert observations["agent_0"].tolist() == [[7, 7], [7, 21]]
    assert grid.goals.tolist() == [[14, 14], [21, 14]]
    _, rewards, *_ = grid.step({"agent_0": 0, "agent_1": 0})  # both +x
    assert rewards == {"agent_0": -1.0, "agent_1": -1.0}
    arena = arena_v0.parallel_env(task="landmarks")
    assert arena.goals.tolist() == [[200, 200], [300, 200]] and arena.config["move"] == 4
    assert arena_v0.parallel_env(max_steps=50).config["max_steps"] == 50
    with pytest.raises(TypeError, match='no option "max_step"'):
        arena_v0.parallel_env(max_step=50)


def test_bad_actions_raise_clear_errors():
    env = multigrid_v0.parallel_env()
    env.reset(seed=0)
    with pytest.raises(KeyError, match="no action for agent_1"):
        env.step({"agent_0": 0})
    with pytest.raises(KeyError, match="unknown agent 'agent_2'"):
        env.step({"agent_0": 0, "agent_1": 0, "agent_2": 0})
    with pytest.raises(ValueError, match="agent_1 is 4, outside Discrete"):
        env.step({"agent_0": 0, "agent_1": 4})
    with pytest.raises(TypeError, match="float"):
        env.step({"agent_0": 0.5, "agent_1": 1})


def test_table_5_1_drives_the_arena(coral_cli, data_dir, tmp_path):
    path = tmp_path / "landmarks.json"
    coral_cli("arena", "import-table", data_dir / "table5_1.csv", "--task", "landmarks", "--out", path)
    policy = policies.load(path, seed=3)
    assert policy.kind == "team-linear"
    env = arena_v0.parallel_env(task="landmarks")
    outcomes = []
    for episode in range(60):
        observations, _ = env.reset(seed=episode)
        while env.agents:
            actions = policy.act(observations["agent_0"])
            observations, rewards, terminations, truncations, infos = env.step(
                dict(zip(env.agents, actions.tolist())))
        outcomes.append(infos["agent_0"]["outcome"])
    assert outcomes.count("success") >= 54, outcomes  # `coral arena eval`: ≥ 95 %
    with pytest.raises(ValueError, match=r"drives 2 agents: \(2, 2\)"):
        policy.act(np.zeros((3, 2)))
