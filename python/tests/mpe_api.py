"""The PettingZoo API checks of coral.mpe's environments (the parallel and AEC API documentation,
without a PettingZoo dependency), shared by test_mpe_parallel.py and test_mpe_scenarios.py: agents
and spaces, reset/step return types, shapes and dtypes, truncation at max_cycles or termination
emptying the agents list, seeding, state(), and the AEC cycle against the parallel API."""
import numpy as np

from coral import spaces


def sample(space, rng):
    """A random action of `space` from the numpy Generator `rng` (reproducible, unlike
    space.sample() unseeded)."""
    if isinstance(space, spaces.Discrete):
        return int(rng.integers(int(space.n)))
    return rng.random(space.shape, dtype=np.float32)


def random_actions(env, rng):
    return {a: sample(env.action_space(a), rng) for a in env.agents}


def check_spaces(env, expected_agents, expected_state):
    """The agents' names and spaces are MPE2's: `expected_agents` (name, observation size,
    "discrete" or "box", choices or width), the state's size `expected_state`."""
    assert env.possible_agents == [a for a, *_ in expected_agents]
    for agent, size, kind, n in expected_agents:
        observation = env.observation_space(agent)
        assert observation.shape == (size,) and observation.dtype == np.float32, agent
        assert np.all(observation.low == -np.inf) and np.all(observation.high == np.inf)
        assert env.observation_space(agent) is observation  # the same object, for seeding
        action = env.action_space(agent)
        if kind == "discrete":
            assert action == spaces.Discrete(n), (agent, action)
        else:
            assert action == spaces.Box(0.0, 1.0, (n,), np.float32), (agent, action)
    assert env.state_space.shape == (expected_state,) and env.state_space.dtype == np.float32


def check_parallel_episode(env, seed, rng, cycles=None, terminates=False):
    """One episode of the parallel API from reset(seed) with random actions (terminations only
    where `terminates`, every agent at once, before max_cycles): returns its steps."""
    assert env.agents == []
    observations, infos = env.reset(seed=seed)
    assert env.agents == env.possible_agents and env.num_agents == env.max_num_agents
    assert set(observations) == set(infos) == set(env.agents)
    for agent in env.agents:
        assert observations[agent].dtype == np.float32
        assert env.observation_space(agent).contains(observations[agent])
        assert infos[agent] == {}
    assert env.state_space.contains(env.state())
    t = 0
    while env.agents:
        t += 1
        observations, rewards, terminations, truncations, infos = env.step(random_actions(env, rng))
        for table in (observations, rewards, terminations, truncations, infos):
            assert set(table) == set(env.possible_agents)
        for agent in env.possible_agents:
            assert env.observation_space(agent).contains(observations[agent])
            assert isinstance(rewards[agent], float) and np.isfinite(rewards[agent])
            assert isinstance(terminations[agent], bool)
            assert truncations[agent] is (t == env.max_cycles)
            assert terminations[agent] is terminations[env.possible_agents[0]]
            assert not terminations[agent] or (terminates and t < env.max_cycles)
            assert isinstance(infos[agent], dict)
        ended = any(terminations.values()) or any(truncations.values())
        assert (env.agents == []) is ended
        assert ended or t < env.max_cycles
        assert env.state_space.contains(env.state())
    if cycles is not None:
        assert t == cycles
    return t


def episode_trace(env, seed, action_seed):
    """Observations and rewards of an episode from reset(seed), actions from action_seed."""
    observations, _ = env.reset(seed=seed)
    trace = [np.concatenate([observations[a] for a in env.possible_agents])]
    rng = np.random.default_rng(action_seed)
    while env.agents:
        observations, rewards, *_ = env.step(random_actions(env, rng))
        trace.append(np.concatenate([observations[a] for a in env.possible_agents]))
        trace.append(np.array([rewards[a] for a in env.possible_agents]))
    return trace


def check_seeding(make):
    """The same seed gives the same episode; another seed another; reset() without a seed goes on
    from the last seed's stream."""
    a, b = make(), make()
    first = episode_trace(a, 3, 7)
    assert all(np.array_equal(x, y) for x, y in zip(first, episode_trace(b, 3, 7)))
    other = episode_trace(a, 4, 7)
    assert not all(np.array_equal(x, y) for x, y in zip(first, other))
    a.reset(seed=9), b.reset(seed=9)
    assert all(np.array_equal(x, y)
               for x, y in zip(episode_trace(a, None, 1), episode_trace(b, None, 1)))


def check_state(env):
    """state() is every agent's observation concatenated, in state_space; observe(agent) is the
    agent's."""
    observations, _ = env.reset(seed=5)
    state = env.state()
    assert state.dtype == np.float32 and env.state_space.contains(state)
    assert np.array_equal(state, np.concatenate([observations[a] for a in env.possible_agents]))
    for agent in env.possible_agents:
        assert np.array_equal(env.observe(agent), observations[agent])


def check_aec_cycle(aec, parallel, seed):
    """The AEC env cycles through the agents in order, steps the world after the last, gives the
    parallel env's rewards, and removes every agent with one dead step each at the end."""
    aec.reset(seed=seed)
    parallel.reset(seed=seed)
    n = len(aec.possible_agents)
    rng = np.random.default_rng(0)
    iterations, cycles, pending = 0, 0, {}
    for agent in aec.agent_iter():
        observation, reward, termination, truncation, info = aec.last()
        assert aec.observation_space(agent).contains(observation)
        assert isinstance(termination, bool) and isinstance(truncation, bool)
        if not pending and not (termination or truncation):
            assert agent == aec.possible_agents[0]
        iterations += 1
        if termination or truncation:
            action = None
        else:
            action = sample(aec.action_space(agent), rng)
            pending[agent] = action
        aec.step(action)
        if len(pending) == n:  # the world stepped: the parallel env steps the same actions
            _, rewards, terminations, truncations, _ = parallel.step(pending)
            assert aec.rewards == rewards
            assert aec.terminations == terminations and aec.truncations == truncations
            cycles += 1
            pending = {}
    assert iterations == cycles * n + n  # the cycles, then one dead step per agent
    assert aec.agents == [] and parallel.agents == []
    assert cycles <= aec.max_cycles
    return cycles
