"""coral's environments, policies and ACL codec for Python (issue 17).

Drop-in for MPE2 and PettingZoo/Gymnasium users::

    from coral.mpe import simple_spread_v3        # instead of: from mpe2 import simple_spread_v3
    env = simple_spread_v3.parallel_env(N=3)

Subpackages: ``coral.mpe`` (every MPE2 module: parallel_env, env, raw_env, vector_env),
``coral.gym`` (GridWorld), ``coral.coverage`` (multigrid_v0, arena_v0), ``coral.policy``
(policy files of the command line) and ``coral.acl`` (FIPA ACL parse/format). Only numpy is
needed; gymnasium and pettingzoo are used when importable (their spaces and base classes),
otherwise ``coral.spaces`` stands in for gymnasium.spaces.

Errors from coral's core raise ``coral.Error`` (a ValueError) with a message naming the file,
field or value that was wrong.
"""
from coral._coral import Error
from coral import acl, coverage, gym, mpe, policy, spaces

__version__ = "0.1.0"
__all__ = ["Error", "acl", "coverage", "gym", "mpe", "policy", "spaces", "__version__"]
