"""MPE scenarios under PettingZoo's parallel API (coral.mpe.<module>.parallel_env).

The numbers are MPE2's for the same state and actions (envs/mpe reproduces MPE2 bit for bit);
the episodes differ for the same seed, since coral draws its resets with its own generator.
Every step returns new dicts and arrays (a caller may keep them, as with MPE2); the dicts are
built in C++, one call per step.
"""
import warnings

import numpy as np

from coral import _api, _coral
from coral.mpe._benchmark import benchmark
from coral.mpe._render import Renderer
from coral.mpe._spec import Spec

RENDER_MODES = ("human", "rgb_array")
_STATE_KEYS = ("agent_pos", "agent_vel", "landmark_pos", "agent_c", "memory")


class ParallelEnv(_api.ParallelEnv):
    """One environment of an MPE scenario, all agents acting at once (MPE2's parallel_env).

    reset(seed=None, options=None) → (observations, infos); step({agent: action}) →
    (observations, rewards, terminations, truncations, infos). The agents, their names and their
    spaces are MPE2's: ``observation_space(agent)`` Box(-inf, inf, (obs,), float32),
    ``action_space(agent)`` Discrete(moves × words) or, with continuous_actions, Box(0, 1,
    (width,), float32) (a discrete action is movement + 5 × word), ``state()`` in
    ``state_space``, the observations concatenated. The max_cycles-th step truncates every agent;
    with terminate_on_success the scenario's success terminates every agent; either way
    ``agents`` is then empty until the next reset.

    ``options={"initial_state": {"agent_pos": (N, 2), "agent_vel": (N, 2), "landmark_pos":
    (L, 2), "agent_c": (N, dim_c), "memory": {field: [numbers]}}}`` starts the episode from that
    state instead of a random one (the ``initial_state`` of data/mpe's reference files), so that
    an episode of MPE2 can be replayed exactly: agent_c is optional (zeros, as after MPE2's
    reset); memory holds every field of the scenario's (what its reset draws besides positions,
    e.g. simple_push's {"goal": [1]}; none for a scenario without). The files' ``*_hex`` copies
    are ignored; other options are ignored too (PettingZoo's API test passes made-up ones).

    Curriculum (MPE2's raw_env methods, here on every scenario; ``env.unwrapped`` is the
    environment itself): ``curriculum_stage``, ``advance_curriculum()``,
    ``set_curriculum_stage(n)`` (clamped to MPE2's stages: simple_spread 2, simple_tag 3, others
    1), read by the scenario at the next step (simple_spread) or reset (simple_tag) when it was
    made with curriculum=True.

    benchmark_data=True: after each step ``infos[agent]["benchmark_data"]`` is MPE2's
    (coral.mpe._benchmark). render_mode "rgb_array": ``render()`` returns the current frame as
    MPE2 draws it, a (700, 700, 3) uint8 image; "human" shows it in a pygame window after every
    step (coral.mpe._render).
    """

    def __init__(self, module, options):
        render_mode = options["render_mode"]
        if render_mode not in (None,) + RENDER_MODES:
            raise ValueError(f"{module}: render_mode is {render_mode!r}; MPE2's are None, "
                             "'human' (a pygame window) and 'rgb_array' (an (H, W, 3) uint8 "
                             "image)")
        self._spec = spec = Spec(module, options)
        self._core = _coral.mpe.Parallel(spec.core)
        self.metadata = {"render_modes": list(RENDER_MODES), "is_parallelizable": True,
                         "render_fps": 10, "name": module}
        self.render_mode = render_mode
        self.max_cycles = spec.max_cycles
        self.continuous_actions = spec.continuous
        self.local_ratio = options.get("local_ratio")
        self.dynamic_rescaling = bool(options["dynamic_rescaling"])
        self.benchmark_data = bool(options["benchmark_data"])
        self.possible_agents = spec.agents[:]
        self.agents = []
        self.observation_spaces = spec.observation_spaces
        self.action_spaces = spec.action_spaces
        self.state_space = spec.state_space
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        self._seeds = None
        self._stage = 0
        self._renderer = (Renderer(spec, render_mode, self.dynamic_rescaling,
                                   self.metadata["render_fps"]) if render_mode else None)
        self._started = False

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
            observations = self._set_state(start)
        else:
            observations = self._core.reset(seed if seed is not None
                                            else _api.next_seed(self._seeds))
        self.agents = self.possible_agents[:]
        self._started = True
        if self._renderer is not None:
            self._renderer.start(self._core.positions())
        return observations, {a: {} for a in self.agents}

    def step(self, actions):
        if not self.agents:
            raise RuntimeError("step() with no live agents: the episode is over (or was never "
                               "started); call reset() first")
        result = self._core.step(actions)
        if self._core.done:
            self.agents = []
        if self.benchmark_data:
            data = benchmark(self._spec, self._core.positions(), self._core.comm(),
                             self._core.memory(), result[1])
            for agent, info in result[4].items():
                info["benchmark_data"] = data[agent]
        if self.render_mode == "human":
            self.render()
        return result

    def observe(self, agent):
        """The current observation of `agent` (a new float32 array)."""
        return self._core.observe(self._index[self._checked(agent)])

    def state(self):
        """The global state: every agent's observation, concatenated (float32)."""
        return self._core.state()

    @property
    def curriculum_stage(self):
        """The curriculum stage (0-based; MPE2's raw_env.curriculum_stage)."""
        return self._stage

    def set_curriculum_stage(self, stage):
        """Sets the curriculum stage, clamped to MPE2's stages of the scenario (simple_spread
        0..1, simple_tag 0..2, others 0)."""
        self._stage = max(0, min(int(stage), self._spec.mpe2_stages - 1))
        self._core.curriculum_stage = self._stage

    def advance_curriculum(self):
        """The next curriculum stage (none past the last)."""
        self.set_curriculum_stage(self._stage + 1)

    def render(self):
        """The current frame (render_mode "rgb_array": an (H, W, 3) uint8 image; "human": shown
        in the window, None returned); None with a warning without a render_mode."""
        if self.render_mode is None:
            warnings.warn("render() without a render_mode: make the environment with "
                          "render_mode='rgb_array' or 'human'", stacklevel=2)
            return None
        if not self._started:
            raise RuntimeError("render() before reset()")
        image = self._renderer.frame(self._core.positions(), self._core.comm(),
                                     self._core.colours())
        if self.render_mode == "human":
            self._renderer.show(image)
            return None
        return image

    def close(self):
        if self._renderer is not None:
            self._renderer.close()

    def _checked(self, agent):
        if agent not in self._index:
            raise KeyError(f"unknown agent {agent!r}: the agents are "
                           f"{', '.join(self.possible_agents)}")
        return agent

    def _set_state(self, start):
        unknown = [k for k in start if k not in _STATE_KEYS and not k.endswith("_hex")]
        if unknown:
            raise ValueError(f"initial_state has no field {unknown[0]!r}: its fields are "
                             f"{', '.join(_STATE_KEYS)} (agent_c optional; memory for a scenario "
                             "that keeps one)")
        missing = [k for k in ("agent_pos", "agent_vel", "landmark_pos") if k not in start]
        if missing:
            raise ValueError(f"initial_state lacks {missing}: it needs agent_pos, agent_vel and "
                             "landmark_pos")
        ints, reals = self._spec.memory_arrays(start.get("memory"))
        landmarks = start["landmark_pos"]
        if np.size(landmarks) == 0:  # [] for a world without landmarks
            landmarks = np.zeros((0, 2))
        return self._core.set_state(start["agent_pos"], start["agent_vel"], landmarks,
                                    start.get("agent_c"), ints, reals)
