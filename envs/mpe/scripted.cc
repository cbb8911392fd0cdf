#include "envs/mpe/scripted.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/assignment.h"
#include "core/error.h"
#include "envs/mpe/assignment_baseline.h"
#include "envs/mpe/env.h"
#include "envs/mpe/simple_tag.h"
#include "envs/mpe/simple_world_comm.h"

namespace coral::envs::mpe {
namespace {

Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
Vec2 operator*(double k, Vec2 a) { return {k * a.x, k * a.y}; }
double norm(Vec2 a) { return std::hypot(a.x, a.y); }

/// The index of the largest of n numbers (the first of equal ones); −1 when all are 0 (an agent
/// that has said nothing yet).
int loudest(const float* x, int n) {
  int best = -1;
  for (int k = 0; k < n; ++k)
    if (x[k] != 0 && (best < 0 || x[k] > x[best])) best = k;
  return best;
}

/// Agent i's discrete action for a movement and a word (world.h).
int action_of(const Worlds& w, int i, int move, int word) {
  const bool moves = w.spec().entities[static_cast<std::size_t>(i)].movable;
  return moves ? move + 5 * word : word;
}

/// The scenario's memory field `name` (its offset in the world's ints or reals).
MemoryField field(const Scenario& scenario, const std::string& name) {
  for (const MemoryField& f : scenario.memory())
    if (f.name == name) return f;
  throw core::Error("mpe scripted policy: " + scenario.name() + " has no memory field \"" + name +
                    "\"");
}

/// Keeps the observations of every agent (a policy's own buffer).
struct Observed {
  std::vector<float> all;
  const float* of(const Env& env, int agent) const {
    return all.data() + env.scenario().observation_offset(agent);
  }
  void read(const Env& env) {
    all.resize(static_cast<std::size_t>(env.observation_total()));
    env.observe_all(all);
  }
};

Vec2 at(const float* o) { return {o[0], o[1]}; }

/// Agent i's move to `target` in world 0 of env, from the true state.
int go(const Env& env, int i, Vec2 target, double dead_zone = kDeadZone) {
  return move_toward(target - env.position(i), env.velocity(i), body_of(env.world(), 0, i),
                     dead_zone);
}

/// Where entity m (agent or not) is after the lookahead when it coasts.
Vec2 coasting(const Env& env, int m) {
  const Worlds& w = env.world();
  if (m >= w.agents()) return env.position(m);
  return env.position(m) + coast(env.velocity(m), body_of(w, 0, m));
}

DiscretePolicy simple_policy() {
  return [seen = Observed{}](const Env& env, std::span<int> actions) mutable {
    seen.read(env);
    const float* o = seen.of(env, 0);  // velocity, landmark − position
    actions[0] = move_toward(at(o + 2), at(o), body_of(env.world(), 0, 0));
  };
}

DiscretePolicy spread_policy() {
  return [baseline = AssignmentBaseline{}](const Env& env, std::span<int> actions) mutable {
    baseline(env, actions);
  };
}

DiscretePolicy speaker_listener_policy() {
  return [seen = Observed{}](const Env& env, std::span<int> actions) mutable {
    seen.read(env);
    const float* speaker = seen.of(env, 0);  // the goal's colour (3)
    actions[0] = action_of(env.world(), 0, 0, std::max(0, loudest(speaker, 3)));
    const float* listener = seen.of(env, 1);  // velocity, 3 landmarks − position, the word (3)
    const int heard = loudest(listener + 8, 3);
    actions[1] = heard < 0 ? 0
                           : move_toward(at(listener + 2 + 2 * heard), at(listener),
                                         body_of(env.world(), 0, 1));
  };
}

DiscretePolicy reference_policy() {
  return [seen = Observed{}](const Env& env, std::span<int> actions) mutable {
    seen.read(env);
    const Worlds& w = env.world();
    for (int i = 0; i < 2; ++i) {
      // velocity, 3 landmarks − position, the colour of the other's goal (3), its word (10)
      const float* o = seen.of(env, i);
      const int word = std::max(0, loudest(o + 8, 3));
      const int heard = loudest(o + 11, w.dim_c());
      const int move =
          heard < 0 || heard >= 3 ? 0 : move_toward(at(o + 2 + 2 * heard), at(o), body_of(w, 0, i));
      actions[static_cast<std::size_t>(i)] = action_of(w, i, move, word);
    }
  };
}

DiscretePolicy crypto_policy() {
  // eve_0, bob_0, alice_0 (simple_crypto.h).
  return [seen = Observed{}](const Env& env, std::span<int> actions) mutable {
    seen.read(env);
    const int c = env.world().dim_c();
    actions[0] = 0;                                             // eve: always word 0
    actions[1] = std::max(0, loudest(seen.of(env, 1) + c, c));  // bob: key, alice's word
    actions[2] = std::max(0, loudest(seen.of(env, 2), c));      // alice: the goal's colour
  };
}

DiscretePolicy push_policy(const Scenario& scenario) {
  const MemoryField goal = field(scenario, "goal");
  constexpr int kAdversary = 0, kGood = 1;  // simple_push.h
  return [seen = Observed{}, goal](const Env& env, std::span<int> actions) mutable {
    seen.read(env);
    const Worlds& w = env.world();
    const float* o = seen.of(env, kGood);  // velocity, goal − position, …
    actions[kGood] = move_toward(at(o + 2), at(o), body_of(w, 0, kGood));
    const Vec2 g = env.position(w.agents() + w.ints(0)[goal.offset]);
    const Vec2 toward = env.position(kGood) - g;
    const double d = norm(toward);
    const Vec2 guard = d > kPushGuard ? g + (kPushGuard / d) * toward : env.position(kGood);
    actions[kAdversary] = go(env, kAdversary, guard);
  };
}

DiscretePolicy adversary_policy(const Scenario& scenario) {
  const MemoryField goal = field(scenario, "goal");
  struct State {
    core::AssignmentSolver solver;
    std::vector<double> costs;
    std::vector<int> landmark_of;  // per good agent
  };
  return [s = State{}, goal](const Env& env, std::span<int> actions) mutable {
    const Worlds& w = env.world();
    const int n = w.agents(), good = n - 1, landmarks = w.entities() - n;
    if (env.steps() == 0 || s.landmark_of.size() != static_cast<std::size_t>(good)) {
      s.landmark_of.assign(static_cast<std::size_t>(good), 0);
      if (good > 0 && landmarks > 0) {
        // More good agents than landmarks: the first `landmarks` of them are assigned, the
        // others go to the goal.
        const int rows = std::min(good, landmarks);
        s.costs.resize(static_cast<std::size_t>(rows * landmarks));
        for (int i = 0; i < rows; ++i)
          for (int j = 0; j < landmarks; ++j)
            s.costs[static_cast<std::size_t>(i * landmarks + j)] =
                norm(env.position(1 + i) - env.position(n + j));
        const auto& column = s.solver.solve(s.costs, rows, landmarks).column_of_row;
        for (int i = 0; i < good; ++i)
          s.landmark_of[static_cast<std::size_t>(i)] =
              i < rows ? column[static_cast<std::size_t>(i)] : w.ints(0)[goal.offset];
      }
    }
    for (int i = 0; i < good; ++i)
      actions[static_cast<std::size_t>(1 + i)] =
          landmarks > 0
              ? go(env, 1 + i, env.position(n + s.landmark_of[static_cast<std::size_t>(i)]))
              : 0;
    int nearest = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < landmarks; ++j) {
      const double d = norm(env.position(n + j) - env.position(0));
      if (d < best) best = d, nearest = j;
    }
    actions[0] = nearest < 0 ? 0 : go(env, 0, env.position(n + nearest));
  };
}

/// The agent in [first, last) nearest to agent i now (−1 for none).
int nearest_agent(const Env& env, int i, int first, int last) {
  int nearest = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int k = first; k < last; ++k) {
    if (k == i) continue;
    const double d = norm(env.position(k) - env.position(i));
    if (d < best) best = d, nearest = k;
  }
  return nearest;
}

/// A predator's move: to where the nearest prey (in [first, last)) will be.
int chase(const Env& env, int i, int first, int last) {
  const int prey = nearest_agent(env, i, first, last);
  return prey < 0 ? 0 : go(env, i, coasting(env, prey), 0.0);
}

/// The least distance from `p` to the coasting positions of the agents in [first, last).
double nearest_threat(const Env& env, Vec2 p, int first, int last) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = first; k < last; ++k) best = std::min(best, norm(coasting(env, k) - p));
  return best;
}

/// A prey's move away from the predators [first, last): the least Σ 1/distance to their coasting
/// positions plus kBoundWeight × `bound_scale` × MPE2's bound penalty, at its lookahead.
int flee(const Env& env, int i, int first, int last, double bound_scale) {
  const Vec2 p = env.position(i);
  return best_move(env.velocity(i), body_of(env.world(), 0, i), [&](Vec2 d) {
    const Vec2 q = p + d;
    double threat = 0;
    for (int k = first; k < last; ++k) threat += 1.0 / std::max(1e-3, norm(coasting(env, k) - q));
    return threat +
           kBoundWeight * bound_scale * (tag_bound(std::abs(q.x)) + tag_bound(std::abs(q.y)));
  });
}

DiscretePolicy tag_policy(int adversaries) {
  return [adversaries](const Env& env, std::span<int> actions) {
    const int n = env.num_agents();
    for (int i = 0; i < n; ++i)
      actions[static_cast<std::size_t>(i)] =
          i < adversaries ? chase(env, i, adversaries, n) : flee(env, i, 0, adversaries, 1.0);
  };
}

DiscretePolicy world_comm_policy(int adversaries, int obstacles, int food) {
  return [=](const Env& env, std::span<int> actions) {
    const Worlds& w = env.world();
    const int n = env.num_agents();
    const int first_food = n + obstacles;
    for (int i = 0; i < n; ++i) {
      int move = 0;
      if (i < adversaries) {
        move = chase(env, i, adversaries, n);
      } else {
        const Vec2 ahead = coasting(env, i);
        if (adversaries > 0 && nearest_threat(env, ahead, 0, adversaries) < kFleeRadius) {
          move = flee(env, i, 0, adversaries, 2.0);  // MPE2: 2 × bound
        } else {
          int nearest = -1;
          double best = std::numeric_limits<double>::infinity();
          for (int f = first_food; f < first_food + food; ++f) {
            const double d = norm(env.position(f) - env.position(i));
            if (d < best) best = d, nearest = f;
          }
          move = nearest < 0 ? 0 : go(env, i, env.position(nearest));
        }
      }
      actions[static_cast<std::size_t>(i)] = action_of(w, i, move, 0);  // the leader says 0
    }
  };
}

DiscretePolicy collect_treasure_policy(const Scenario& scenario) {
  const MemoryField holding = field(scenario, "holding"), alive = field(scenario, "alive");
  const int collectors = holding.count, treasures = alive.count;
  return [=, claimed = std::vector<char>()](const Env& env, std::span<int> actions) mutable {
    const Worlds& w = env.world();
    const int n = w.agents(), deposits = n - collectors, first_treasure = n;
    const int* mem = w.ints(0);
    const auto holds = [&](int c) { return mem[holding.offset + c]; };
    const auto live = [&](int t) { return mem[alive.offset + t] != 0; };
    claimed.assign(static_cast<std::size_t>(treasures), 0);
    for (int c = 0; c < collectors; ++c) {
      Vec2 target = env.position(c);
      if (holds(c) >= 0 && holds(c) < deposits) {
        target = coasting(env, collectors + holds(c));
      } else {
        // The nearest live treasure nobody has claimed, else the nearest live one.
        int pick = -1, any = -1;
        double best = std::numeric_limits<double>::infinity(), best_any = best;
        for (int t = 0; t < treasures; ++t) {
          if (!live(t)) continue;
          const double d = norm(env.position(first_treasure + t) - env.position(c));
          if (d < best_any) best_any = d, any = t;
          if (!claimed[static_cast<std::size_t>(t)] && d < best) best = d, pick = t;
        }
        if (pick < 0) pick = any;
        if (pick >= 0) {
          claimed[static_cast<std::size_t>(pick)] = 1;
          target = env.position(first_treasure + pick);
        }
      }
      const Vec2 p = env.position(c);
      const double size = w.spec().entities[static_cast<std::size_t>(c)].size;
      actions[static_cast<std::size_t>(c)] =
          best_move(env.velocity(c), body_of(w, 0, c), [&](Vec2 d) {
            const Vec2 q = p + d;
            double cost = norm(target - q);
            for (int k = 0; k < collectors; ++k) {
              if (k == c) continue;
              const double touch = size + w.spec().entities[static_cast<std::size_t>(k)].size;
              cost +=
                  kTouchWeight * std::max(0.0, touch + kTouchMargin - norm(coasting(env, k) - q));
            }
            return cost;
          });
    }
    for (int d = 0; d < deposits; ++d) {
      const int i = collectors + d;
      int carrier = -1;
      double best = std::numeric_limits<double>::infinity();
      Vec2 centroid;
      for (int c = 0; c < collectors; ++c) {
        centroid = centroid + env.position(c);
        if (holds(c) != d) continue;
        const double dist = norm(env.position(c) - env.position(i));
        if (dist < best) best = dist, carrier = c;
      }
      const Vec2 target = carrier >= 0 ? coasting(env, carrier) : (1.0 / collectors) * centroid;
      actions[static_cast<std::size_t>(i)] = go(env, i, target);
    }
  };
}

/// Goes to targets assigned at every step by the Hungarian method on the distances; `targets`
/// writes the n targets of the present state.
template <typename Targets>
DiscretePolicy assigned_policy(Targets targets) {
  struct State {
    core::AssignmentSolver solver;
    std::vector<double> costs;
    std::vector<Vec2> points;
  };
  return [targets, s = State{}](const Env& env, std::span<int> actions) mutable {
    const int n = env.num_agents();
    s.points.resize(static_cast<std::size_t>(n));
    targets(env, s.points);
    s.costs.resize(static_cast<std::size_t>(n * n));
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k)
        s.costs[static_cast<std::size_t>(i * n + k)] =
            norm(s.points[static_cast<std::size_t>(k)] - env.position(i));
    const auto& column = s.solver.solve(s.costs, n, n).column_of_row;
    for (int i = 0; i < n; ++i)
      actions[static_cast<std::size_t>(i)] =
          go(env, i, s.points[static_cast<std::size_t>(column[static_cast<std::size_t>(i)])]);
  };
}

DiscretePolicy formation_policy() {
  // The circle of radius 0.5 around the landmark, anchored at the agents' smallest angle
  // (simple_formation.h).
  return assigned_policy([](const Env& env, std::vector<Vec2>& points) {
    const int n = env.num_agents();
    const Vec2 l = env.position(n);
    double theta_min = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      const Vec2 r = env.position(i) - l;
      double theta = std::atan2(r.y, r.x);
      if (theta < 0) theta += 2 * std::numbers::pi;
      theta_min = std::min(theta_min, theta);
    }
    for (int k = 0; k < n; ++k) {
      const double a = theta_min + k * (2 * std::numbers::pi / n);
      points[static_cast<std::size_t>(k)] = l + 0.5 * Vec2{std::cos(a), std::sin(a)};
    }
  });
}

DiscretePolicy line_policy() {
  // Evenly spaced from landmark 0 to landmark 1 (MPE2's TOTAL_SEP 1.25 apart: the points are
  // landmark 0 + k·(landmark 1 − landmark 0)/(N − 1)).
  return assigned_policy([](const Env& env, std::vector<Vec2>& points) {
    const int n = env.num_agents();
    const Vec2 a = env.position(n), b = env.position(n + 1);
    for (int k = 0; k < n; ++k)
      points[static_cast<std::size_t>(k)] =
          n > 1 ? a + (static_cast<double>(k) / (n - 1)) * (b - a) : a;
  });
}

}  // namespace

Body body_of(const Worlds& worlds, int e, int agent) {
  const WorldSpec& spec = worlds.spec();
  Body body;
  body.accel = worlds.accel(e, agent);
  body.mass = spec.entities[static_cast<std::size_t>(agent)].mass;
  body.max_speed = worlds.max_speed(e, agent);
  body.dt = spec.dt;
  body.damping = spec.damping;
  return body;
}

namespace {

Vec2 clamp_speed(Vec2 v, double max_speed) {
  if (max_speed <= 0) return v;
  const double speed = norm(v);
  return speed > max_speed ? (max_speed / speed) * v : v;
}

Vec2 integrate(Vec2 v, Vec2 push, const Body& body) {
  Vec2 p;
  const double keep = 1 - body.damping;
  for (int s = 0; s < kLookahead; ++s) {
    p = p + body.dt * v;
    v = keep * v;
    if (s == 0) v = v + (body.accel / body.mass * body.dt) * push;
    v = clamp_speed(v, body.max_speed);
  }
  return p;
}

}  // namespace

Vec2 lookahead(Vec2 v, int move, const Body& body) {
  return integrate(v, {kDiscreteUx[move], kDiscreteUy[move]}, body);
}

Vec2 coast(Vec2 v, const Body& body) { return integrate(v, {0, 0}, body); }

int best_move(Vec2 velocity, const Body& body, const std::function<double(Vec2)>& cost) {
  int best = 0;
  double least = 0;
  for (int a = 0; a < 5; ++a) {
    const double c = cost(lookahead(velocity, a, body));
    if (a == 0 || c < least) best = a, least = c;
  }
  return best;
}

int move_toward(Vec2 offset, Vec2 velocity, const Body& body, double dead_zone) {
  if (norm(offset - coast(velocity, body)) < dead_zone) return 0;
  return best_move(velocity, body, [offset](Vec2 d) { return norm(offset - d); });
}

DiscretePolicy noop_policy() {
  return [](const Env&, std::span<int> actions) { std::fill(actions.begin(), actions.end(), 0); };
}

DiscretePolicy scripted_policy(const Scenario& scenario) {
  const std::string name = scenario.name();
  if (name == "simple_v3") return simple_policy();
  if (name == "simple_spread_v3") return spread_policy();
  if (name == "simple_speaker_listener_v4") return speaker_listener_policy();
  if (name == "simple_reference_v3") return reference_policy();
  if (name == "simple_crypto_v3") return crypto_policy();
  if (name == "simple_push_v3") return push_policy(scenario);
  if (name == "simple_adversary_v3") return adversary_policy(scenario);
  if (name == "simple_tag_v3") {
    const auto* tag = dynamic_cast<const TagScenario*>(&scenario);
    core::require(tag != nullptr, "mpe scripted policy: simple_tag_v3 is not a TagScenario");
    return tag_policy(tag->config().adversaries);
  }
  if (name == "simple_world_comm_v3") {
    const auto* comm = dynamic_cast<const WorldCommScenario*>(&scenario);
    core::require(comm != nullptr,
                  "mpe scripted policy: simple_world_comm_v3 is not a WorldCommScenario");
    const WorldCommConfig& c = comm->config();
    return world_comm_policy(c.adversaries, c.obstacles, c.food);
  }
  if (name == "collect_treasure_v1") return collect_treasure_policy(scenario);
  if (name == "simple_formation_v1") return formation_policy();
  if (name == "simple_line_v1") return line_policy();
  throw core::Error("mpe: no scripted policy for the scenario " + name,
                    "scripted policies exist for MPE2's scenarios (registry.h)");
}

DiscretePolicy team_policy(const Scenario& scenario, const std::set<std::string>& roles,
                           core::Rng& rng) {
  std::vector<char> ours;
  std::set<std::string> known;
  for (int i = 0; i < scenario.agents(); ++i) {
    known.insert(role(scenario.agent_name(i)));
    ours.push_back(roles.count(role(scenario.agent_name(i))) > 0);
  }
  for (const auto& r : roles) {
    if (known.count(r)) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw core::Error(scenario.name() + " has no role \"" + r + "\"", "its roles: " + list);
  }
  return [ours, scripted = scripted_policy(scenario), random = random_policy(rng),
          other = std::vector<int>()](const Env& env, std::span<int> actions) mutable {
    other.resize(actions.size());
    scripted(env, actions);
    random(env, other);
    for (std::size_t i = 0; i < actions.size(); ++i)
      if (!ours[i]) actions[i] = other[i];
  };
}

}  // namespace coral::envs::mpe
