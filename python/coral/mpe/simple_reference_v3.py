"""MPE's reference game, ``simple_reference_v3``: two agents, each knowing the other's goal
landmark, must tell each other where to go. Number for number with MPE2 (envs/mpe): ``from
coral.mpe import simple_reference_v3`` replaces ``from mpe2 import simple_reference_v3``. Agents:
agent_0, agent_1.

parallel_env(local_ratio=0.5, max_cycles=25, continuous_actions=False, render_mode=None,
    dynamic_rescaling=False, benchmark_data=False)
env(...), raw_env(...)   the AEC API, as MPE2's (raw_env also by position)
vector_env(num_envs=1, threads=1, seed=None, ...)   E environments at once, numpy views
"""
from coral.mpe._make import constructors

parallel_env, env, raw_env, vector_env = constructors("simple_reference_v3")

__all__ = ["env", "parallel_env", "raw_env", "vector_env"]
