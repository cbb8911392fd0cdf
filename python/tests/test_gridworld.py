"""coral.gym.GridWorld against Gymnasium's Env contract, its SPEC §2 options, and a short
tabular Q-learning loop in plain numpy, through the Python API only, that learns to beat the
random policy by a wide margin."""
import numpy as np
import pytest

import coral
from coral import spaces
from coral.gym import GridWorld


def test_reset_and_step_follow_the_gymnasium_api():
    env = GridWorld()
    assert env.observation_space == spaces.Discrete(900) and env.action_space == spaces.Discrete(4)
    state, info = env.reset(seed=0)
    assert env.observation_space.contains(state) and info == {"cell": (5, 5)}
    assert state == (5 - 1) * 30 + (5 - 1)
    state, reward, terminated, truncated, info = env.step(0)
    assert env.observation_space.contains(state)
    assert isinstance(reward, float) and isinstance(terminated, bool) and isinstance(truncated, bool)
    assert info["cell"] in {(6, 5), (5, 6), (5, 4)}  # +i, or slipped to a side


def test_seeding_is_deterministic():
    def trace(env, seed):
        env.reset(seed=seed)
        return [env.step(k % 4)[0] for k in range(200)]

    assert trace(GridWorld(), 1) == trace(GridWorld(), 1)
    assert trace(GridWorld(), 1) != trace(GridWorld(), 2)


def test_options_reach_the_world():
    env = GridWorld(rows=5, cols=5, start=(1, 1), goal=(1, 3), obstacle=(5, 5), slip=0.0,
                    step_reward=-0.5, max_steps=10)
    assert env.config["goal"] == [1, 3] and env.observation_space.n == 25
    env.reset(seed=0)
    _, reward, terminated, _, _ = env.step(1)  # +j
    assert (reward, terminated) == (-0.5, False)
    state, reward, terminated, truncated, info = env.step(1)
    assert (reward, terminated, truncated, info["cell"]) == (1.0, True, False, (1, 3))
    env.reset()
    for t in range(10):
        _, _, terminated, truncated, _ = env.step(2)  # -i: against the wall
    assert truncated and not terminated
    big = GridWorld(300)  # the thesis' transfer: everything × 10
    assert big.config["goal"] == [250, 250] and big.config["max_steps"] == 30000


def test_bad_input_raises_clear_errors():
    with pytest.raises(TypeError, match='no option "slipp"'):
        GridWorld(slipp=0.1)
    with pytest.raises(coral.Error, match="slip"):
        GridWorld(slip=1.5)
    with pytest.raises(coral.Error, match="not a multiple"):
        GridWorld(45)
    env = GridWorld()
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="outside Discrete"):
        env.step(4)
    with pytest.raises(TypeError, match="int 0 to 3"):
        env.step(0.5)


def test_ansi_render_shows_agent_goal_and_obstacle():
    env = GridWorld(render_mode="ansi")
    env.reset(seed=0)
    rows = env.render().splitlines()
    assert len(rows) == 30 and rows[4][4] == "A" and rows[24][24] == "G" and rows[14][14] == "X"


def greedy_success(env, q, episodes, rng):
    successes = 0
    for _ in range(episodes):
        state, _ = env.reset(seed=int(rng.integers(2**31)))
        for _ in range(env.config["max_steps"]):
            state, reward, terminated, truncated, _ = env.step(int(np.argmax(q[state])))
            if terminated or truncated:
                successes += reward > 0
                break
    return successes / episodes


def test_q_learning_in_numpy_beats_random():
    # A 10 × 10 version of the thesis' world (goal far corner, obstacle in the middle, 100 steps):
    # random actions rarely reach the goal in time; a Q-table learned in 300 episodes does.
    options = dict(rows=10, cols=10, start=(2, 2), goal=(9, 9), obstacle=(5, 5), max_steps=100)
    env = GridWorld(**options, random_start=True)
    rng = np.random.default_rng(0)
    q = np.zeros((env.observation_space.n, env.action_space.n))
    alpha, gamma, epsilon = 0.5, 0.95, 0.2
    env.reset(seed=0)
    for episode in range(300):
        state, _ = env.reset()
        while True:
            action = int(rng.integers(4)) if rng.random() < epsilon else int(np.argmax(q[state]))
            after, reward, terminated, truncated, _ = env.step(action)
            target = reward + (0.0 if terminated else gamma * q[after].max())
            q[state, action] += alpha * (target - q[state, action])
            state = after
            if terminated or truncated:
                break
    evaluation = GridWorld(**options)
    learned = greedy_success(evaluation, q, 100, np.random.default_rng(1))
    random_q = np.random.default_rng(2).random(q.shape)  # a fixed random policy
    baseline = greedy_success(evaluation, random_q, 100, np.random.default_rng(1))
    uniform = 0
    for k in range(100):
        evaluation.reset(seed=1000 + k)
        for _ in range(100):
            _, reward, terminated, truncated, _ = evaluation.step(int(rng.integers(4)))
            if terminated or truncated:
                uniform += reward > 0
                break
    print(f"Q-learning greedy success {learned:.2f}, uniform random {uniform / 100:.2f}, fixed random {baseline:.2f}")
    assert learned >= 0.9, learned
    assert learned >= uniform / 100 + 0.5 and learned >= baseline + 0.5, (learned, uniform, baseline)
