"""MPE's one-agent warm-up, ``simple_v3``, number for number with MPE2: one agent must reach one
landmark. ``from coral.mpe import simple_v3`` replaces ``from mpe2 import simple_v3``.

parallel_env(max_cycles=25, continuous_actions=False, render_mode=None), env(...), vector_env(...)
"""
from coral.mpe._make import constructors, simple_arguments

parallel_env, env, raw_env, vector_env = constructors(simple_arguments)

__all__ = ["env", "parallel_env", "raw_env", "vector_env"]
