"""The multi-agent particle environments of MPE2, run by coral's C++ port (envs/mpe): the same
numbers, ~1000× faster. Each of MPE2's twelve modules is here under its name, with MPE2's
``parallel_env``, ``env`` and ``raw_env`` (MPE2's keyword arguments and defaults, agents, spaces,
terminations, benchmark_data infos, curriculum methods and rendering) and coral's
``vector_env`` (E environments as numpy arrays): ``from coral.mpe import simple_tag_v3``
replaces ``from mpe2 import simple_tag_v3``. ``all_modules.mpe_environments`` is MPE2's table of
them. A scenario whose C++ port is not finished raises NotImplementedError when made.
"""
from coral.mpe import (collect_treasure_v1, simple_adversary_v3, simple_crypto_v3,
                       simple_formation_v1, simple_line_v1, simple_push_v3, simple_reference_v3,
                       simple_speaker_listener_v4, simple_spread_v3, simple_tag_v3, simple_v3,
                       simple_world_comm_v3)
from coral.mpe import all_modules

__all__ = ["all_modules", "collect_treasure_v1", "simple_adversary_v3", "simple_crypto_v3",
           "simple_formation_v1", "simple_line_v1", "simple_push_v3", "simple_reference_v3",
           "simple_speaker_listener_v4", "simple_spread_v3", "simple_tag_v3", "simple_v3",
           "simple_world_comm_v3"]
