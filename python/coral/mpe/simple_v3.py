"""MPE's one-agent warm-up, ``simple_v3``: one agent must reach one landmark. Number for number
with MPE2 (envs/mpe): ``from coral.mpe import simple_v3`` replaces ``from mpe2 import simple_v3``.
Agents: agent_0.

parallel_env(max_cycles=25, continuous_actions=False, render_mode=None, dynamic_rescaling=False,
    benchmark_data=False)
env(...), raw_env(...)   the AEC API, as MPE2's (raw_env also by position)
vector_env(num_envs=1, threads=1, seed=None, ...)   E environments at once, numpy views
"""
from coral.mpe._make import constructors

parallel_env, env, raw_env, vector_env = constructors("simple_v3")

__all__ = ["env", "parallel_env", "raw_env", "vector_env"]
