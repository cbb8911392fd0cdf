"""MPE scenarios under PettingZoo's agent-environment-cycle (AEC) API
(coral.mpe.simple_spread_v3.env), played as MPE2 plays it: the agents act one after another in
order, and the world steps when the last of them has acted; the rewards of that step go to
every agent (accumulated into ``_cumulative_rewards``, which ``last()`` reports and an agent's
own step clears). At max_cycles every agent is truncated; each must then be stepped with None,
which removes it, until ``agents`` is empty.
"""
import operator

import numpy as np

from coral import _api
from coral.mpe._parallel import ParallelEnv


class AECEnv(_api.AECEnv):
    def __init__(self, scenario, name, N, local_ratio, max_cycles, continuous_actions, render_mode):
        self._parallel = ParallelEnv(scenario, name, N, local_ratio, max_cycles, continuous_actions,
                                     render_mode)
        p = self._parallel
        self.metadata = p.metadata
        self.render_mode = render_mode
        self.max_cycles = max_cycles
        self.continuous_actions = continuous_actions
        self.possible_agents = p.possible_agents[:]
        self.observation_spaces = p.observation_spaces
        self.action_spaces = p.action_spaces
        self.state_space = p.state_space
        self.agents = []
        self.agent_selection = None
        self.rewards, self._cumulative_rewards = {}, {}
        self.terminations, self.truncations, self.infos = {}, {}, {}
        self._actions = {}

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
        self._actions[agent] = self._checked_action(agent, action)
        index = self.possible_agents.index(agent)
        if index == len(self.possible_agents) - 1:
            _, rewards, terminations, truncations, infos = self._parallel.step(self._actions)
            self._actions = {}
            self.rewards = rewards
            self.terminations.update(terminations)
            self.truncations.update(truncations)
            self.infos.update(infos)
        else:
            self.rewards = {a: 0.0 for a in self.agents}
        self.agent_selection = self.possible_agents[(index + 1) % len(self.possible_agents)]
        self._cumulative_rewards[agent] = 0.0
        for a, reward in self.rewards.items():
            self._cumulative_rewards[a] += reward

    def render(self):
        return self._parallel.render()

    def close(self):
        self._parallel.close()

    def _checked_action(self, agent, action):
        """The action as the world will take it, checked now (so the error names this step)."""
        if self.continuous_actions:
            array = np.asarray(action, dtype=np.float32)
            if array.shape != (5,):
                raise ValueError(f"the action of {agent} has shape {array.shape}; Box(0, 1, (5,), "
                                 "float32) actions have shape (5,)")
            return array
        try:
            value = operator.index(action)
        except TypeError:
            raise TypeError(f"the action of {agent} is {action!r}; Discrete(5) actions are the "
                            "ints 0 to 4") from None
        if not 0 <= value <= 4:
            raise ValueError(f"the action of {agent} is {value}, outside Discrete(5): 0 none, "
                             "1 -x, 2 +x, 3 -y, 4 +y")
        return value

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
