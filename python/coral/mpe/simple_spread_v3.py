"""MPE's cooperative navigation, ``simple_spread_v3``, number for number with MPE2: N agents
must cover N landmarks without colliding. ``from coral.mpe import simple_spread_v3`` replaces
``from mpe2 import simple_spread_v3``.

parallel_env(N=3, local_ratio=0.5, max_cycles=25, continuous_actions=False, render_mode=None)
env(...)            the AEC API, as MPE2's env()
vector_env(num_envs=1, N=3, ..., threads=1, seed=None)   E environments, numpy views
"""
from coral.mpe._make import constructors, spread_arguments

parallel_env, env, raw_env, vector_env = constructors(spread_arguments)

__all__ = ["env", "parallel_env", "raw_env", "vector_env"]
