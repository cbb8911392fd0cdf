#pragma once
/// \file
/// MPE2's partial observability (`_mpe_utils/partial_observability.py`), shared by the scenarios
/// that have `num_agent_neighbors` / `num_landmark_neighbors`: an agent sees only the k entities
/// nearest to it among some, nearest first (|p_e − p_i| as MPE2's norm computes it; equal
/// distances in the candidates' order, as numpy's argsort of so few keeps them), and the slots
/// beyond the entities there are hold zeros.

#include <span>

#include "envs/mpe/world.h"

namespace coral::envs::mpe {

/// Up to k of `candidates` (entity indices) nearest to entity i of world e into `out`, nearest
/// first; returns how many (min(k, candidates)).
int nearest(const Worlds& worlds, int e, int i, std::span<const int> candidates, int k, int* out);

/// Writes p_c − p_i for each of `chosen`, then zero pairs up to `slots`; returns the end.
float* relative_positions(const Worlds& worlds, int e, int i, std::span<const int> chosen,
                          int slots, float* out);

/// The number of pairs `slots` needs for a set of `count` candidates when k (0: all) are kept.
inline int kept(int count, int k) { return k > 0 ? k : count; }

}  // namespace coral::envs::mpe
