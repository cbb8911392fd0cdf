"""The benchmark arena of thesis §5.1 (SPEC §4): 400 × 400, moves of 4 units, two tasks —
"landmarks" (goals (200,200) and (300,200)) and "stations" (goals (100,100) and (100,300));
r = −0.1 a step, +100 when each robot is within < 5 of a different goal, −1000 when two are
closer than 10; 3000 steps; random starts with the stations as the fallback. Other robot counts
spread N goals as envs/arena says.

parallel_env(task="landmarks", robots=2, **options) (options as multigrid_v0's)."""
from coral.coverage._parallel import CoverageParallelEnv


def parallel_env(task="landmarks", robots=2, **options):
    return CoverageParallelEnv("arena_v0", "arena", robots, task, options)


__all__ = ["parallel_env"]
