"""E environments of an MPE scenario stepped together (coral.mpe.<module>.vector_env), the batch
learners consume, with numpy arrays that are views of coral's own buffers.

Scenarios whose agents all have the same spaces (simple_v3, simple_spread_v3,
simple_reference_v3, simple_formation_v1, simple_line_v1) are batched per agent::

    env = simple_spread_v3.vector_env(num_envs=1024, N=3)
    observations, infos = env.reset(seed=0)              # (E, N, 6N) float32
    observations, rewards, terminations, truncations, infos = env.step(actions)

- Actions: an (E, N) integer array (MPE2's Discrete values), or with continuous_actions an
  (E, N, width) float array. int32 (discrete) or float32 (continuous), C-contiguous, are read in
  place; other integer or float dtypes are converted into a buffer kept for that (no allocation
  after the first step either way).
- Outputs: observations (E, N, obs) float32, rewards (E, N) float64 (MPE2's numbers),
  terminations and truncations (E, N) bool.

Scenarios whose agents differ (simple_tag_v3: adversaries and good agents; simple_push_v3,
simple_world_comm_v3, ...) are batched per GROUP: consecutive agents with the same role (their
name before "_<k>": "adversary", "agent", "leadadversary", "speaker", ...) and the same spaces,
in agent order (``env.groups``: {group: [agent names]})::

    env = simple_tag_v3.vector_env(num_envs=1024)
    observations, infos = env.reset(seed=0)
    observations["adversary"]                            # (E, 3, 16) float32
    observations["agent"]                                # (E, 1, 14) float32
    actions = {"adversary": a, "agent": b}               # (E, 3) and (E, 1) ints
    observations, rewards, terminations, truncations, infos = env.step(actions)
    rewards["agent"]                                     # (E, 1) float64

- Every output is a dict {group: array}: observations[g] (E, n_g, obs_g) float32, rewards[g],
  terminations[g], truncations[g] (E, n_g); infos["final_obs"][g] likewise. Each array is a view
  into the one buffer the C++ batch writes (strided: the groups' blocks of each environment's
  row), so reading a group costs nothing and a step allocates nothing; ``env.observations_flat``
  is the whole (E, Σ obs) row per environment, agents one after another, for those who want it.
- Actions: a dict {group: array} with every group, (E, n_g) ints (discrete) or (E, n_g,
  width_g) floats (continuous), copied into a buffer kept for that; or, with no copy, the flat
  layout the C++ batch reads: (E, N) ints, or (E, Σ width) float32 (each agent's numbers after
  the previous agent's).
- Spaces per group: ``single_observation_spaces[g]``, ``observation_spaces[g]`` (batched),
  ``single_action_spaces[g]``, ``action_spaces[g]`` (MultiDiscrete of (E, n_g) or Box of (E, n_g,
  width_g); ``{g: s.sample() for g, s in env.action_spaces.items()}`` is a valid action).

For both:
- The outputs are the SAME arrays at every call: each ``step`` and ``reset`` overwrites them in
  place. Copy what you keep (``observations.copy()``) before the next call.
- Auto-reset in the same step (Gymnasium's AutoresetMode.SAME_STEP): when environment e's
  episode ends (max_cycles, or the scenario's success with terminate_on_success), its rewards
  and flags are the final step's, ``infos["final_obs"]`` holds its final observation (a view as
  well) and ``infos["_final_obs"][e]`` is True, and the observations of e are the first of its
  next episode.
- Seeds: environment e draws its episodes from its own stream of the batch's seed (envs/mpe
  Batch), so numbers do not depend on ``threads``.
- Curriculum: ``curriculum_stage``, ``set_curriculum_stage(n)``, ``advance_curriculum()`` for
  every environment at once (as parallel_env's).
- No rendering and no benchmark_data infos (parallel_env has them).
"""
import numpy as np

from coral import _api, _coral, spaces
from coral.mpe._spec import Spec, observation_box


class VectorEnv:
    """E environments of an MPE scenario in one C++ batch (see coral.mpe._vector)."""

    def __init__(self, module, options, num_envs=1, threads=1, seed=None):
        self._spec = spec = Spec(module, options)
        if seed is None:
            seed = _api.next_seed(_api.episode_seeds(None))
        self._core = _coral.mpe.Vector(spec.core, num_envs, seed, threads)
        self.metadata = {"name": module, "autoreset_mode": "SameStep"}
        self.num_envs = num_envs
        self.num_agents = spec.num_agents
        self.max_cycles = spec.max_cycles
        self.continuous_actions = spec.continuous
        self.possible_agents = spec.agents[:]
        self.heterogeneous = not spec.homogeneous
        self.groups = {g.name: g.agents[:] for g in spec.groups}
        self._stage = 0
        (observations, rewards, terminations, truncations, final_observations,
         self._ended) = self._core.views()
        e = num_envs
        self.single_observation_spaces = {g.name: observation_box(g.observation_size)
                                          for g in spec.groups}
        self.observation_spaces = {
            g.name: spaces.Box(-np.float32(np.inf), np.float32(np.inf),
                               (e, g.count, g.observation_size), np.float32) for g in spec.groups}
        self.single_action_spaces = {g.name: spec.action_space_of(g.first) for g in spec.groups}
        self.action_spaces = {
            g.name: (spaces.Box(0.0, 1.0, (e, g.count, g.width), np.float32) if spec.continuous
                     else spaces.MultiDiscrete(np.full((e, g.count), g.choices)))
            for g in spec.groups}
        if not self.heterogeneous:
            self.observations, self.rewards = observations, rewards
            self.terminations, self.truncations = terminations, truncations
            self.final_observations = final_observations
            # one layout for every agent, whatever their roles (groups)
            n, size = spec.num_agents, spec.observation_sizes[0]
            self.single_observation_space = observation_box(size)
            self.observation_space = spaces.Box(-np.float32(np.inf), np.float32(np.inf),
                                                (e, n, size), np.float32)
            self.single_action_space = spec.action_space_of(0)
            self.action_space = (spaces.Box(0.0, 1.0, (e, n, spec.action_widths[0]), np.float32)
                                 if spec.continuous else
                                 spaces.MultiDiscrete(np.full((e, n), spec.discrete_actions[0])))
        else:
            if observations.ndim == 3:  # agents of one observation size, other action spaces
                observations, final_observations = (a.reshape(e, -1) for a in
                                                    (observations, final_observations))
            self.observations_flat = observations
            self.observations = self._group_views(observations, "observation")
            self.final_observations = self._group_views(final_observations, "observation")
            self.rewards = self._group_views(rewards, "agent")
            self.terminations = self._group_views(terminations, "agent")
            self.truncations = self._group_views(truncations, "agent")
            if spec.continuous:
                self._actions = np.zeros((e, spec.core.action_width), np.float32)
            else:
                self._actions = np.zeros((e, spec.num_agents), np.int32)
            self._action_views = self._group_views(self._actions, "action")
        self.infos = {"final_obs": self.final_observations, "_final_obs": self._ended}
        self._result = (self.observations, self.rewards, self.terminations, self.truncations,
                        self.infos)
        self._started = False

    @property
    def threads(self):
        return self._core.threads

    def reset(self, seed=None, options=None):
        """New episodes everywhere → (observations, infos). With a seed, the environments' seed
        streams start again from it; without, they go on. `options` are ignored."""
        self._core.reset(seed)
        self._started = True
        return self.observations, {}

    def step(self, actions):
        """One step of every environment → (observations, rewards, terminations, truncations,
        infos), the same arrays each time (see the module's documentation)."""
        if not self._started:
            raise RuntimeError("step() before reset(): call reset() first")
        if self.heterogeneous and isinstance(actions, dict):
            self._gather(actions)
            actions = self._actions
        self._core.step(actions)
        return self._result

    @property
    def curriculum_stage(self):
        """Every environment's curriculum stage (ParallelEnv.curriculum_stage)."""
        return self._stage

    def set_curriculum_stage(self, stage):
        """Sets every environment's curriculum stage, clamped to MPE2's (see ParallelEnv)."""
        self._stage = max(0, min(int(stage), self._spec.mpe2_stages - 1))
        self._core.curriculum_stage = self._stage

    def advance_curriculum(self):
        self.set_curriculum_stage(self._stage + 1)

    def close(self):
        pass

    def __repr__(self):
        return (f"vector_env({self.metadata['name']}, num_envs={self.num_envs}, "
                f"agents={self.num_agents}, threads={self.threads})")

    def _group_views(self, array, kind):
        """{group: view} of a per-environment buffer: its observations' block, its agents'
        columns or its actions' block."""
        e, out = self.num_envs, {}
        for g in self._spec.groups:
            if kind == "observation":
                start, width = g.observation_offset, g.observation_size
            elif kind == "action" and self._spec.continuous:
                start, width = g.action_offset, g.width
            else:
                start, width = g.first, None
            if width is None:
                view = array[:, start:start + g.count]
            else:
                view = array[:, start:start + g.count * width]
                view = view.view()
                view.shape = (e, g.count, width)  # a view, never a copy (raises otherwise)
            out[g.name] = view
        return out

    def _gather(self, actions):
        """Copies {group: actions} into the flat action buffer, checking every group's."""
        missing = [g for g in self.groups if g not in actions]
        unknown = [g for g in actions if g not in self.groups]
        if missing or unknown:
            raise KeyError(f"the actions must hold every group ({', '.join(self.groups)}), "
                           + (f"not {unknown[0]!r}" if unknown else f"they lack {missing[0]!r}"))
        for name, view in self._action_views.items():
            given = actions[name]
            array = np.asarray(given)
            kind = array.dtype.kind
            if self._spec.continuous:
                form = f"(E, {view.shape[1]}, {view.shape[2]}) float array"
                ok = kind in "fiu"
            else:
                form = f"(E, {view.shape[1]}) int array"
                ok = kind in "iu"
            if not ok:
                raise TypeError(f"the actions of group {name!r} are an array of dtype "
                                f"{array.dtype}; it takes an {form}")
            if array.shape != view.shape:
                raise ValueError(f"the actions of group {name!r} have shape {array.shape}; it "
                                 f"takes an {form} of shape {view.shape}")
            np.copyto(view, array, casting="unsafe")
