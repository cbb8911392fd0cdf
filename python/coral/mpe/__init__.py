"""The multi-agent particle environments of MPE2, run by coral's C++ port (envs/mpe): the same
numbers, ~1000× faster. Each scenario module has MPE2's ``parallel_env`` and ``env`` and
coral's ``vector_env`` (E environments as numpy arrays)."""
from coral.mpe import simple_spread_v3, simple_v3

__all__ = ["simple_spread_v3", "simple_v3"]
