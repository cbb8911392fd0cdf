"""MPE scenarios under PettingZoo's agent-environment-cycle (AEC) API (coral.mpe.<module>.env
and raw_env), played as MPE2 plays it: the agents act one after another in order, and the world
steps when the last of them has acted; the rewards of that step go to every agent (accumulated
into ``_cumulative_rewards``, which ``last()`` reports and an agent's own step clears). At
max_cycles every agent is truncated, and when the scenario succeeds with terminate_on_success
every agent is terminated; each must then be stepped with None, which removes it, until
``agents`` is empty. Each action is checked when its agent steps (TypeError or ValueError naming
the agent, as MPE2's AssertOutOfBoundsWrapper refuses it); continuous actions are clipped to
[0, 1] (MPE2's ClipOutOfBoundsWrapper). With render_mode "human" every step is drawn, as MPE2's.
``raw_env`` is the same environment (coral has no wrappers to take off).
"""
from coral import _api
from coral.mpe._parallel import ParallelEnv


class AECEnv(_api.AECEnv):
    """One environment of an MPE scenario, one agent acting at a time (MPE2's env and raw_env).

    reset(seed=None, options=None); for agent in env.agent_iter(): observation, reward,
    termination, truncation, info = env.last(); env.step(action or None). Agents, spaces,
    options={"initial_state": ...}, state(), render(), benchmark_data infos and the curriculum
    methods are the parallel env's (coral.mpe._parallel.ParallelEnv); ``steps`` counts the
    world's steps since the reset, as MPE2's.
    """

    def __init__(self, module, options):
        self._parallel = p = ParallelEnv(module, options)
        self.metadata = p.metadata
        self.render_mode = p.render_mode
        self.max_cycles = p.max_cycles
        self.continuous_actions = p.continuous_actions
        self.local_ratio = p.local_ratio
        self.dynamic_rescaling = p.dynamic_rescaling
        self.benchmark_data = p.benchmark_data
        self.possible_agents = p.possible_agents[:]
        self.observation_spaces = p.observation_spaces
        self.action_spaces = p.action_spaces
        self.state_space = p.state_space
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        self.agents = []
        self.agent_selection = None
        self.rewards, self._cumulative_rewards = {}, {}
        self.terminations, self.truncations, self.infos = {}, {}, {}
        self._actions = {}
        self.steps = 0

    def observation_space(self, agent):
        return self._parallel.observation_space(agent)

    def action_space(self, agent):
        return self._parallel.action_space(agent)

    def reset(self, seed=None, options=None):
        self._parallel.reset(seed=seed, options=options)
        self.agents = self.possible_agents[:]
        self.rewards = {a: 0.0 for a in self.agents}
        self._cumulative_rewards = {a: 0.0 for a in self.agents}
        self.terminations = {a: False for a in self.agents}
        self.truncations = {a: False for a in self.agents}
        self.infos = {a: {} for a in self.agents}
        self.agent_selection = self.agents[0]
        self._actions = {}
        self.steps = 0

    def observe(self, agent):
        return self._parallel.observe(agent)

    def state(self):
        return self._parallel.state()

    def last(self, observe=True):
        agent = self.agent_selection
        if agent is None:
            raise RuntimeError("last() before reset()")
        observation = self.observe(agent) if observe else None
        return (observation, self._cumulative_rewards[agent], self.terminations[agent],
                self.truncations[agent], self.infos[agent])

    def step(self, action):
        agent = self.agent_selection
        if agent is None or not self.agents:
            raise RuntimeError("step() with no live agents: call reset() first")
        if self.terminations[agent] or self.truncations[agent]:
            self._dead_step(action)
            return
        self._parallel._core.check_action(self._index[agent], action)
        self._actions[agent] = action
        index = self._index[agent]
        if index == len(self.possible_agents) - 1:
            _, rewards, terminations, truncations, infos = self._parallel.step(self._actions)
            self._actions = {}
            self.steps += 1
            self.rewards = rewards
            self.terminations.update(terminations)
            self.truncations.update(truncations)
            self.infos.update(infos)
        else:
            self.rewards = {a: 0.0 for a in self.agents}
            if self.render_mode == "human":
                self._parallel.render()
        self.agent_selection = self.possible_agents[(index + 1) % len(self.possible_agents)]
        self._cumulative_rewards[agent] = 0.0
        for a, reward in self.rewards.items():
            self._cumulative_rewards[a] += reward

    @property
    def curriculum_stage(self):
        """The curriculum stage (ParallelEnv.curriculum_stage)."""
        return self._parallel.curriculum_stage

    def set_curriculum_stage(self, stage):
        """ParallelEnv.set_curriculum_stage."""
        self._parallel.set_curriculum_stage(stage)

    def advance_curriculum(self):
        """ParallelEnv.advance_curriculum."""
        self._parallel.advance_curriculum()

    def render(self):
        return self._parallel.render()

    def close(self):
        self._parallel.close()

    def _dead_step(self, action):
        """The step of an agent whose episode is over: removes it and clears the rewards
        (PettingZoo's dead step)."""
        agent = self.agent_selection
        if action is not None:
            raise ValueError(f"{agent} is done: the only action it takes is None")
        self.agents.remove(agent)
        for table in (self.rewards, self._cumulative_rewards, self.terminations, self.truncations,
                      self.infos):
            table.pop(agent, None)
        self.rewards = {a: 0.0 for a in self.agents}
        self.agent_selection = self.agents[0] if self.agents else None
