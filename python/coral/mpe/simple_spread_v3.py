"""MPE's cooperative navigation, ``simple_spread_v3``: N agents must cover N landmarks without
colliding. Number for number with MPE2 (envs/mpe): ``from coral.mpe import simple_spread_v3``
replaces ``from mpe2 import simple_spread_v3``. Agents: agent_0 .. agent_{N-1}.

parallel_env(N=3, local_ratio=0.5, max_cycles=25, continuous_actions=False, render_mode=None,
    dynamic_rescaling=False, benchmark_data=False, curriculum=False, terminate_on_success=False,
    num_agent_neighbors=None, num_landmark_neighbors=None)
env(...), raw_env(...)   the AEC API, as MPE2's (raw_env also by position)
vector_env(num_envs=1, threads=1, seed=None, ...)   E environments at once, numpy views
"""
from coral.mpe._make import constructors

parallel_env, env, raw_env, vector_env = constructors("simple_spread_v3")

__all__ = ["env", "parallel_env", "raw_env", "vector_env"]
