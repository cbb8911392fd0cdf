"""MPE2's table of its modules (``mpe2.all_modules.mpe_environments``), with coral's."""
from coral.mpe import (collect_treasure_v1, simple_adversary_v3, simple_crypto_v3,
                       simple_formation_v1, simple_line_v1, simple_push_v3, simple_reference_v3,
                       simple_speaker_listener_v4, simple_spread_v3, simple_tag_v3, simple_v3,
                       simple_world_comm_v3)

mpe_environments = {
    "mpe/collect_treasure_v1": collect_treasure_v1,
    "mpe/simple_v3": simple_v3,
    "mpe/simple_adversary_v3": simple_adversary_v3,
    "mpe/simple_crypto_v3": simple_crypto_v3,
    "mpe/simple_formation_v1": simple_formation_v1,
    "mpe/simple_line_v1": simple_line_v1,
    "mpe/simple_push_v3": simple_push_v3,
    "mpe/simple_reference_v3": simple_reference_v3,
    "mpe/simple_speaker_listener_v4": simple_speaker_listener_v4,
    "mpe/simple_spread_v3": simple_spread_v3,
    "mpe/simple_tag_v3": simple_tag_v3,
    "mpe/simple_world_comm_v3": simple_world_comm_v3,
}

__all__ = ["mpe_environments"]
