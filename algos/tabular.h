#pragma once
/// \file
/// Pieces shared by the tabular learners (Monte Carlo, TD): the action-value table, ε-greedy
/// action selection, the ε schedule and the per-episode record.

#include <cstdint>
#include <functional>
#include <vector>

#include "core/error.h"
#include "core/rng.h"

namespace coral::algos {

/// q(s, a) for a finite MDP, row per state.
struct ActionValueTable {
  int num_states = 0;
  int num_actions = 0;
  std::vector<double> q;

  ActionValueTable() = default;
  ActionValueTable(int states, int actions, double initial = 0.0)
      : num_states(states),
        num_actions(actions),
        q(static_cast<std::size_t>(states) * actions, initial) {}

  double* row(int state) { return q.data() + static_cast<std::size_t>(state) * num_actions; }
  const double* row(int state) const {
    return q.data() + static_cast<std::size_t>(state) * num_actions;
  }
  /// The greedy action (ties go to the first action in the thesis' order).
  int greedy(int state) const {
    const double* r = row(state);
    int best = 0;
    for (int a = 1; a < num_actions; ++a) {
      if (r[a] > r[best]) best = a;
    }
    return best;
  }
  double max_value(int state) const { return row(state)[greedy(state)]; }
};

/// ε falling linearly from `start` (first episode) to `end` (last episode).
struct LinearEpsilon {
  double start = 0.8;
  double end = 0.3;
  double at(int episode, int episodes) const {
    if (episodes <= 1) return end;
    return start + (end - start) * static_cast<double>(episode) / (episodes - 1);
  }
};

/// ε-greedy (an ε-soft policy: the greedy action has probability 1 − ε + ε/|A|) from one random
/// draw: the high 32 bits decide exploration, the low bits pick the random action.
class EpsilonGreedy {
 public:
  void set_epsilon(double epsilon) {
    epsilon_ = epsilon;
    threshold_ = static_cast<std::uint64_t>(epsilon * 4294967296.0);
  }
  double epsilon() const { return epsilon_; }
  int choose(const ActionValueTable& table, int state, core::Rng& rng) const {
    const std::uint64_t u = rng.next();
    if ((u >> 32) < threshold_) return static_cast<int>((u & 0xFFFFFFFFu) % table.num_actions);
    return table.greedy(state);
  }
  /// The probability this policy gives `action` in `state`.
  double probability(const ActionValueTable& table, int state, int action) const {
    const double explore = epsilon_ / table.num_actions;
    return action == table.greedy(state) ? 1.0 - epsilon_ + explore : explore;
  }

 private:
  double epsilon_ = 0.0;
  std::uint64_t threshold_ = 0;
};

/// One training episode's outcome, as written to metrics.csv.
struct EpisodeRecord {
  int episode = 0;  ///< 1-based
  int steps = 0;
  double ret = 0.0;  ///< undiscounted sum of rewards
  bool terminated = false;
};

using EpisodeCallback = std::function<void(const EpisodeRecord&)>;

/// Ends an episode of `steps` steps: the record takes them, the result's total adds them, the
/// result keeps the record and `on_episode` (when set) is told.
template <class Result, class Record, class Callback>
void finish_episode(Result& result, Record& record, int steps, const Callback& on_episode) {
  record.steps = steps;
  result.total_steps += static_cast<std::uint64_t>(record.steps);
  result.episodes.push_back(record);
  if (on_episode) on_episode(record);
}

/// What a tabular learner returns.
struct TabularResult {
  ActionValueTable values;
  std::vector<EpisodeRecord> episodes;
  std::uint64_t total_steps = 0;
};

inline void check_common(int episodes, double gamma) {
  if (episodes < 1) throw core::Error("the number of episodes must be at least 1");
  if (!(gamma >= 0.0 && gamma <= 1.0)) throw core::Error("gamma must lie in [0, 1]");
}

}  // namespace coral::algos
