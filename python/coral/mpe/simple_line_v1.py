"""MPE2's line, ``simple_line_v1``: N agents must spread evenly on the segment between two
landmarks. Number for number with MPE2 (envs/mpe): ``from coral.mpe import simple_line_v1``
replaces ``from mpe2 import simple_line_v1``. Agents: agent_0 .. agent_{N-1}.

parallel_env(N=4, max_cycles=25, continuous_actions=False, render_mode=None,
    dynamic_rescaling=False, benchmark_data=False, terminate_on_success=False)
env(...), raw_env(...)   the AEC API, as MPE2's (raw_env also by position)
vector_env(num_envs=1, threads=1, seed=None, ...)   E environments at once, numpy views
"""
from coral.mpe._make import constructors

parallel_env, env, raw_env, vector_env = constructors("simple_line_v1")

__all__ = ["env", "parallel_env", "raw_env", "vector_env"]
