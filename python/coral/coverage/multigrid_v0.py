"""The two-agent gridworld of thesis §3.2 (SPEC §3), generalised to N agents: 30 × 30, moves of
one cell, r = −1 a step, +10 when each agent is within distance < 2 of a different goal, −100
when two share a cell; 3000 steps. N = 2 is the thesis' (starts (7,7) and (7,21), goals (14,14)
and (21,14)); other N place N goals on a circle and start at random distinct cells.

parallel_env(N=2, **options): options are the coverage configuration's fields (width, height,
move, goals, starts, random_start, step_reward, success_reward, collision_reward,
success_distance, collision_distance, max_steps)."""
from coral.coverage._parallel import CoverageParallelEnv


def parallel_env(N=2, **options):
    return CoverageParallelEnv("multigrid_v0", "multigrid", N, "", options)


__all__ = ["parallel_env"]
