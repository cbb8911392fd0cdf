"""E environments of an MPE scenario stepped together (coral.mpe.simple_spread_v3.vector_env),
the batch learners consume, with numpy arrays that are views of coral's own buffers.

    env = simple_spread_v3.vector_env(num_envs=1024, N=3)
    observations, infos = env.reset(seed=0)              # (E, N, 6N) float32
    observations, rewards, terminations, truncations, infos = env.step(actions)

- Actions: an (E, N) integer array (values 0..4), or with continuous_actions an (E, N, 5)
  float array. int32 (discrete) or float32 (continuous), C-contiguous, are read in place; other
  integer or float dtypes are converted into a buffer kept for that (no allocation after the
  first step either way).
- Outputs: observations (E, N, 6N) float32, rewards (E, N) float64 (MPE2's numbers),
  terminations and truncations (E, N) bool. They are the SAME arrays at every call, views of
  the buffers the C++ batch writes (``array.base`` is the batch): each ``step`` and ``reset``
  overwrites them in place. Copy what you keep (``observations.copy()``) before the next call.
- Auto-reset in the same step (Gymnasium's AutoresetMode.SAME_STEP): when environment e's
  episode ends, its rewards and flags are the final step's, ``infos["final_obs"][e]`` its final
  observation (a view as well) and ``infos["_final_obs"][e]`` True, and ``observations[e]`` is
  the first observation of its next episode. MPE episodes all end at max_cycles, so with one
  reset every environment ends at the same step.
- Seeds: environment e draws its episodes from its own stream of the batch's seed (envs/mpe
  Batch), so numbers do not depend on ``threads``.
"""
import numpy as np

from coral import _api, _coral, spaces


class VectorEnv:
    def __init__(self, scenario, name, num_envs, N, local_ratio, max_cycles, continuous_actions,
                 threads=1, seed=None):
        if seed is None:
            seed = _api.next_seed(_api.episode_seeds(None))
        self._core = _coral.mpe.Vector(scenario, num_envs, N, local_ratio, max_cycles,
                                       continuous_actions, seed, threads)
        (self.observations, self.rewards, self.terminations, self.truncations,
         self.final_observations, self._ended) = self._core.views()
        self.infos = {"final_obs": self.final_observations, "_final_obs": self._ended}
        self._result = (self.observations, self.rewards, self.terminations, self.truncations,
                        self.infos)
        self.metadata = {"name": name, "autoreset_mode": "SameStep"}
        self.num_envs = num_envs
        self.num_agents = self._core.num_agents
        self.max_cycles = max_cycles
        self.continuous_actions = continuous_actions
        self.possible_agents = [f"agent_{i}" for i in range(self.num_agents)]
        size = self._core.observation_size
        self.single_observation_space = spaces.Box(-np.float32(np.inf), np.float32(np.inf), (size,),
                                                   np.float32)
        self.observation_space = spaces.Box(-np.float32(np.inf), np.float32(np.inf),
                                            (num_envs, self.num_agents, size), np.float32)
        if continuous_actions:
            self.single_action_space = spaces.Box(0.0, 1.0, (5,), np.float32)
            self.action_space = spaces.Box(0.0, 1.0, (num_envs, self.num_agents, 5), np.float32)
        else:
            self.single_action_space = spaces.Discrete(5)
            self.action_space = spaces.MultiDiscrete(np.full((num_envs, self.num_agents), 5))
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
        self._core.step(actions)
        return self._result

    def close(self):
        pass

    def __repr__(self):
        return (f"vector_env({self.metadata['name']}, num_envs={self.num_envs}, "
                f"N={self.num_agents}, threads={self.threads})")
