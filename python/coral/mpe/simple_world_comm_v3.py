"""MPE's world with communication, ``simple_world_comm_v3``: simple_tag with food, forests that
hide agents, and a leader adversary that sees everything and speaks to the others. Number for
number with MPE2 (envs/mpe): ``from coral.mpe import simple_world_comm_v3`` replaces ``from mpe2
import simple_world_comm_v3``. Agents: leadadversary_0, adversary_0 ..
adversary_{num_adversaries-2}, agent_0 .. agent_{num_good-1}.

parallel_env(num_good=2, num_adversaries=4, num_obstacles=1, num_food=2, max_cycles=25,
    num_forests=2, continuous_actions=False, render_mode=None, dynamic_rescaling=False,
    benchmark_data=False)
env(...), raw_env(...)   the AEC API, as MPE2's (raw_env also by position)
vector_env(num_envs=1, threads=1, seed=None, ...)   E environments at once, numpy views
"""
from coral.mpe._make import constructors

parallel_env, env, raw_env, vector_env = constructors("simple_world_comm_v3")

__all__ = ["env", "parallel_env", "raw_env", "vector_env"]
