"""The coverage world (envs/coverage) under PettingZoo's parallel API.

Every agent observes the positions of all agents, an (N, 2) int64 array of (x, y) in agent
order (the joint state the thesis' learners see; the goals are fixed and in ``goals``). Actions
are Discrete(4): 0 +x, 1 +y, 2 −x, 3 −y (the thesis' order) by `move` units; a move off the
rectangle is not made. Every agent gets the team reward: step_reward, success_reward
(terminal) when every agent is within success_distance of a different goal, collision_reward
(terminal) when two agents are closer than collision_distance; max_steps truncates. At the end
``agents`` is empty until the next reset; the last infos say how it ended
(``{"outcome": "success" | "collision" | "truncated"}``).
"""
import numpy as np

from coral import _api, _coral, spaces

OUTCOMES = {1: "success", -1: "collision", 0: "truncated"}


class CoverageParallelEnv(_api.ParallelEnv):
    def __init__(self, name, world, agents, task, options):
        self._core = _coral.coverage.Coverage(world, agents, task, options)
        config = self._core.config
        self.metadata = {"render_modes": [], "name": name, "is_parallelizable": True}
        self.render_mode = None
        self.config = config
        self.goals = np.array(config["goals"], dtype=np.int64)
        n = self._core.num_agents
        self.possible_agents = [f"agent_{i}" for i in range(n)]
        self.agents = []
        high = np.tile(np.array([config["width"], config["height"]], dtype=np.int64), (n, 1))
        observation = spaces.Box(np.ones((n, 2), dtype=np.int64), high, (n, 2), np.int64)
        self.observation_spaces = {a: observation for a in self.possible_agents}
        self.action_spaces = {a: spaces.Discrete(4) for a in self.possible_agents}
        self.state_space = observation
        self._seeds = None
        self._positions = None

    def observation_space(self, agent):
        return self.observation_spaces[self._checked(agent)]

    def action_space(self, agent):
        return self.action_spaces[self._checked(agent)]

    def reset(self, seed=None, options=None):
        if seed is not None:
            self._seeds = _api.episode_seeds(seed)
            positions = self._core.reset(int(seed))
        else:
            if self._seeds is None:
                self._seeds = _api.episode_seeds(None)
            positions = self._core.reset(_api.next_seed(self._seeds))
        self.agents = self.possible_agents[:]
        self._positions = positions
        return {a: positions.copy() for a in self.agents}, {a: {} for a in self.agents}

    def step(self, actions):
        if not self.agents:
            raise RuntimeError("step() with no live agents: the episode is over (or was never "
                               "started); call reset() first")
        if not isinstance(actions, dict):
            raise TypeError(f"step takes a dict {{agent: action}}, not a {type(actions).__name__}")
        unknown = [a for a in actions if a not in self.agents]
        if unknown:
            raise KeyError(f"unknown agent {unknown[0]!r}: the live agents are {', '.join(self.agents)}")
        missing = [a for a in self.agents if a not in actions]
        if missing:
            raise KeyError(f"no action for {missing[0]}: step needs one for every live agent "
                           f"({', '.join(self.agents)})")
        try:
            joint = np.array([actions[a] for a in self.agents])
        except (TypeError, ValueError) as error:
            raise TypeError(f"the actions {actions!r} are not Discrete(4) ints: {error}") from None
        positions, reward, terminated, truncated = self._core.step(joint)
        self._positions = positions
        agents = self.agents
        info = {"outcome": OUTCOMES[self._core.outcome]} if terminated or truncated else {}
        observations = {a: positions.copy() for a in agents}
        rewards = {a: reward for a in agents}
        terminations = {a: terminated for a in agents}
        truncations = {a: truncated for a in agents}
        infos = {a: dict(info) for a in agents}
        if terminated or truncated:
            self.agents = []
        return observations, rewards, terminations, truncations, infos

    def state(self):
        return self._positions.copy()

    def render(self):
        return None

    def _checked(self, agent):
        if agent not in self.possible_agents:
            raise KeyError(f"unknown agent {agent!r}: the agents are {', '.join(self.possible_agents)}")
        return agent
