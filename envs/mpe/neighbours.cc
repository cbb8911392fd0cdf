#include "envs/mpe/neighbours.h"
#include "envs/mpe/exact_fp.h"

#include <cmath>
#include <vector>

namespace coral::envs::mpe {

int nearest(const Worlds& worlds, int e, int i, std::span<const int> candidates, int k, int* out) {
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  constexpr int kStack = 64;
  double stack[kStack];
  thread_local std::vector<double> heap;
  double* dist = stack;
  if (k > kStack) {
    heap.resize(static_cast<std::size_t>(k));
    dist = heap.data();
  }
  int count = 0;
  for (const int c : candidates) {
    const double dx = px[c] - px[i], dy = py[c] - py[i];
    const double d = std::sqrt(dx * dx + dy * dy);
    // Insert after every kept entity at most as far (a stable order), if among the k nearest.
    int at = count;
    while (at > 0 && dist[at - 1] > d) --at;
    if (at >= k) continue;
    for (int q = (count < k ? count : k - 1); q > at; --q) {
      dist[q] = dist[q - 1];
      out[q] = out[q - 1];
    }
    dist[at] = d;
    out[at] = c;
    if (count < k) ++count;
  }
  return count;
}

float* relative_positions(const Worlds& worlds, int e, int i, std::span<const int> chosen,
                          int slots, float* out) {
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  int n = 0;
  for (const int c : chosen) {
    *out++ = static_cast<float>(px[c] - px[i]);
    *out++ = static_cast<float>(py[c] - py[i]);
    ++n;
  }
  for (; n < slots; ++n) {
    *out++ = 0.0f;
    *out++ = 0.0f;
  }
  return out;
}

}  // namespace coral::envs::mpe
