"""coral.policy loads the policy files the command line writes and acts with them from Python:
a tabular gridworld policy (coral grid learn), a shared actor (coral mpe train) and the
thesis' team policy (coral arena import-table, Table 5.1, driving coral.coverage's arena in
test_coverage); a corrupt or foreign file raises coral.Error naming the file."""
import json

import numpy as np
import pytest

import coral
from coral.gym import GridWorld
from coral.mpe import simple_spread_v3


def test_a_tabular_policy_acts_as_its_table_and_reaches_the_goal(coral_cli, tmp_path):
    out = tmp_path / "grid"
    summary = json.loads(coral_cli("grid", "learn", "--algo", "q-learning", "--episodes", "20000",
                                   "--seed", "1", "--out", out, "--json").stdout)
    policy = coral.policy.load(out / "policy.json")
    assert policy.kind == "tabular" and policy.env["name"] == "gridworld"
    table = json.loads((out / "policy.json").read_text())["policy"]["actions"]
    env = GridWorld(**{k: v for k, v in policy.env["config"].items() if k != "random_start"})
    for state, action in enumerate(table):
        if action >= 0:
            assert policy.act(state) == action
    successes = 0
    for episode in range(100):
        state, _ = env.reset(seed=episode)
        while True:
            state, reward, terminated, truncated, _ = env.step(policy.act(state))
            if terminated or truncated:
                successes += reward > 0
                break
    assert successes >= 90 and summary["evaluation"]["success_rate"] >= 0.9
    with pytest.raises(ValueError, match="state 900 is outside"):
        policy.act(900)
    with pytest.raises(TypeError, match="acts on a state"):
        policy.act(np.zeros(3))


def test_a_shared_actor_acts_on_parallel_env_observations(coral_cli, tmp_path):
    out = tmp_path / "mpe"
    coral_cli("mpe", "train", "--algo", "ippo", "--agents", "2", "--steps", "2000", "--envs", "8",
              "--epochs", "2", "--seed", "3", "--out", out)
    policy = coral.policy.load(out / "policy.json")
    assert policy.kind == "shared-actor" and "shared-actor" in repr(policy)
    env = simple_spread_v3.parallel_env(N=2)
    observations, _ = env.reset(seed=0)
    while env.agents:
        actions = policy.act(observations)  # {agent: observation} → {agent: action}
        assert set(actions) == set(env.agents) and all(0 <= a < 5 for a in actions.values())
        batch = policy.act(np.stack([observations[a] for a in env.possible_agents]))
        assert batch.tolist() == [actions[a] for a in env.possible_agents]  # greedy: the same
        observations, *_ = env.step(actions)
    with pytest.raises(ValueError, match=r"shape \(18,\); this policy acts on \(12,\)"):
        policy.act(np.zeros(18, np.float32))


def test_a_continuous_actor_acts_on_a_continuous_parallel_env(coral_cli, tmp_path):
    out = tmp_path / "maddpg"
    coral_cli("mpe", "train", "--algo", "maddpg", "--agents", "2", "--steps", "2000", "--envs",
              "8", "--seed", "3", "--out", out)
    policy = coral.policy.load(out / "policy.json")
    assert "deterministic continuous" in repr(policy)
    assert policy.env["config"]["continuous_actions"] is True
    env = simple_spread_v3.parallel_env(N=2, continuous_actions=True)
    observations, _ = env.reset(seed=0)
    steps = 0
    while env.agents:
        actions = policy.act(observations)
        for agent, action in actions.items():
            assert action.dtype == np.float32 and action.shape == (5,)
            assert env.action_space(agent).contains(action)
        batch = policy.act(np.stack([observations[a] for a in env.possible_agents]))
        assert batch.shape == (2, 5)
        assert np.array_equal(batch, np.stack([actions[a] for a in env.possible_agents]))
        observations, *_ = env.step(actions)
        steps += 1
    assert steps == 25


def test_a_corrupt_or_foreign_file_names_the_file(tmp_path):
    broken = tmp_path / "broken.json"
    broken.write_text('{"format": "coral-policy", "version": 1, "kind": ')
    with pytest.raises(coral.Error, match="broken.json"):
        coral.policy.load(broken)
    foreign = tmp_path / "foreign.json"
    foreign.write_text('{"format": "something-else"}')
    with pytest.raises(coral.Error, match="foreign.json"):
        coral.policy.load(foreign)
    with pytest.raises(coral.Error, match="missing.json"):
        coral.policy.load(tmp_path / "missing.json")
