"""The thesis' cooperative coverage tasks under PettingZoo's parallel API: N agents must each
reach a different goal without colliding, all rewarded with the team reward.

multigrid_v0.parallel_env(N=2, **options)   the two-agent grid of thesis §3.2 (SPEC §3)
arena_v0.parallel_env(task="landmarks", robots=2, **options)   the arena of thesis §5.1 (SPEC §4)
"""
from coral.coverage import arena_v0, multigrid_v0

__all__ = ["arena_v0", "multigrid_v0"]
