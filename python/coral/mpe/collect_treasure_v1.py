"""MPE2's treasure collection, ``collect_treasure_v1``: collectors pick up treasures of several
types and bring each to the deposit of its type. Number for number with MPE2 (envs/mpe): ``from
coral.mpe import collect_treasure_v1`` replaces ``from mpe2 import collect_treasure_v1``. Agents:
collector_0 .. collector_{num_collectors-1}, deposit_0 .. deposit_{num_deposits-1}.

parallel_env(num_collectors=6, num_deposits=2, num_treasures=6, max_cycles=25,
    continuous_actions=False, render_mode=None, dynamic_rescaling=False, benchmark_data=False)
env(...), raw_env(...)   the AEC API, as MPE2's (raw_env also by position)
vector_env(num_envs=1, threads=1, seed=None, ...)   E environments at once, numpy views
"""
from coral.mpe._make import constructors

parallel_env, env, raw_env, vector_env = constructors("collect_treasure_v1")

__all__ = ["env", "parallel_env", "raw_env", "vector_env"]
