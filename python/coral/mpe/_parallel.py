"""MPE scenarios under PettingZoo's parallel API (coral.mpe.simple_spread_v3.parallel_env).

The numbers are MPE2's for the same state and actions (envs/mpe reproduces MPE2 bit for bit);
the episodes differ for the same seed, since coral draws its resets with its own generator.
Every step returns new dicts and arrays (a caller may keep them, as with MPE2); the dicts are
built in C++, one call per step.
"""
import warnings

import numpy as np

from coral import _api, _coral, spaces

RENDER_PIXELS = 700  # MPE2's screen


def _spaces(scenario_obs_size, continuous):
    observation = spaces.Box(-np.float32(np.inf), np.float32(np.inf), (scenario_obs_size,), np.float32)
    action = spaces.Box(0.0, 1.0, (5,), np.float32) if continuous else spaces.Discrete(5)
    return observation, action


class ParallelEnv(_api.ParallelEnv):
    """One environment of an MPE scenario, all agents acting at once.

    reset(seed=None, options=None) → (observations, infos); step({agent: action}) →
    (observations, rewards, terminations, truncations, infos). The max_cycles-th step truncates
    every agent, and ``agents`` is then empty until the next reset (MPE2 never terminates).

    ``options={"initial_state": {"agent_pos": (N, 2), "agent_vel": (N, 2), "landmark_pos":
    (L, 2)}}`` starts the episode from that state instead of a random one (the state after
    reset of data/mpe's reference files), so that an episode of MPE2 can be replayed exactly;
    other options are ignored (PettingZoo's API test passes made-up ones).
    """

    def __init__(self, scenario, name, N, local_ratio, max_cycles, continuous_actions, render_mode):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: coral.mpe renders rgb_array (an (H, W, 3) "
                             "uint8 image) or nothing (None)")
        self._core = _coral.mpe.Parallel(scenario, N, local_ratio, max_cycles, continuous_actions)
        self.metadata = {"render_modes": ["rgb_array"], "name": name, "is_parallelizable": True,
                         "render_fps": 10}
        self.render_mode = render_mode
        self.max_cycles = max_cycles
        self.continuous_actions = continuous_actions
        self.local_ratio = local_ratio
        n, size = self._core.num_agents, self._core.observation_size
        self.possible_agents = [f"agent_{i}" for i in range(n)]
        self.agents = []
        observation, action = _spaces(size, continuous_actions)
        self.observation_spaces = {a: observation for a in self.possible_agents}
        self.action_spaces = {a: action for a in self.possible_agents}
        self.state_space = spaces.Box(-np.float32(np.inf), np.float32(np.inf), (n * size,), np.float32)
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        self._seeds = None
        self._frames = None  # agent positions of the episode so far, when rendering

    def observation_space(self, agent):
        return self.observation_spaces[self._checked(agent)]

    def action_space(self, agent):
        return self.action_spaces[self._checked(agent)]

    def reset(self, seed=None, options=None):
        start = (options or {}).get("initial_state")  # other options are ignored, as PettingZoo's
        if seed is not None:
            self._seeds = _api.episode_seeds(seed)
        elif self._seeds is None:
            self._seeds = _api.episode_seeds(None)
        if start is not None:
            missing = {"agent_pos", "agent_vel", "landmark_pos"} - set(start)
            if missing:
                raise ValueError(f"initial_state lacks {sorted(missing)}")
            observations = self._core.set_state(start["agent_pos"], start["agent_vel"], start["landmark_pos"])
        else:
            observations = self._core.reset(seed if seed is not None else _api.next_seed(self._seeds))
        self.agents = self.possible_agents[:]
        if self.render_mode == "rgb_array":
            self._frames = [self._core.positions()[: len(self.agents)]]
        return observations, {a: {} for a in self.agents}

    def step(self, actions):
        if not self.agents:
            raise RuntimeError("step() with no live agents: the episode is over (or was never "
                               "started); call reset() first")
        result = self._core.step(actions)
        if self._core.truncated:
            self.agents = []
        if self._frames is not None:
            self._frames.append(self._core.positions()[: self._core.num_agents])
        return result

    def observe(self, agent):
        """The current observation of `agent` (a new float32 array)."""
        return self._core.observe(self._index[self._checked(agent)])

    def state(self):
        """The global state: every agent's observation, concatenated (float32, N × obs size)."""
        return self._core.state()

    def render(self):
        """The episode so far as an (H, W, 3) uint8 image (render_mode "rgb_array"): each agent's
        trail, its start ring and where it is now; the landmarks as crosses."""
        if self.render_mode is None:
            warnings.warn("render() without a render_mode: make the environment with "
                          "render_mode='rgb_array'", stacklevel=2)
            return None
        if self._frames is None:
            raise RuntimeError("render() before reset()")
        landmarks = self._core.positions()[self._core.num_agents:]
        steps = len(self._frames) - 1
        return _coral.mpe.render_rgb(np.stack(self._frames), landmarks, self._core.agent_size,
                                     self._core.landmark_size, RENDER_PIXELS,
                                     self.metadata["name"], f"t = {steps} / {self.max_cycles}")

    def close(self):
        self._frames = None

    def _checked(self, agent):
        if agent not in self._index:
            raise KeyError(f"unknown agent {agent!r}: the agents are {', '.join(self.possible_agents)}")
        return agent
