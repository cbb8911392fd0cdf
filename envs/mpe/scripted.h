#pragma once
/// \file
/// Hand-written (scripted) policies for every MPE2 scenario: the returns a learned policy should
/// approach, and the floor it should clear. They choose discrete actions (world.h: movement 0
/// none, 1 −x, 2 +x, 3 −y, 4 +y; movement + 5·word for an agent that moves and speaks, the word
/// alone for one that does not move).
///
/// They are BASELINES, not decentralized policies: where a rule needs more than an agent observes
/// (the goal the adversary of simple_push is not shown, the forests that hide prey, every agent's
/// place for an assignment), the policy reads the whole state through env.world() and the
/// scenario's memory (Scenario::memory(), by field name). Where the agent's own observation is
/// enough, the policy reads only that observation (Env::observe_all) and nothing else. Per
/// scenario (O: its own observation only; P: privileged, the world's state):
/// - simple_v3 (O): the agent goes to the landmark.
/// - simple_spread_v3 (P): AssignmentBaseline (assignment_baseline.h): the Hungarian assignment of
///   agents to landmarks at the reset, each to its own.
/// - simple_speaker_listener_v4 (O): the speaker says the goal's index (the largest channel of the
///   goal colour it sees); the listener goes to the landmark whose word it hears (the largest
///   channel of the communication it observes; it stays while it hears nothing, at the first
///   step).
/// - simple_reference_v3 (O): each agent says the index of the landmark it sees the colour of
///   (the OTHER agent's goal) and goes to the landmark whose word it hears.
/// - simple_crypto_v3 (O): alice says the goal (its colour's largest channel), bob repeats the word
///   he hears from alice (word 0 while she has said nothing), eve always says word 0. No key is
///   used: eve could learn to read alice.
/// - simple_push_v3: the good agent (O) goes to the goal; the adversary (P: it is not shown which
///   landmark is the goal) goes between them, to the point kPushGuard from the goal toward the
///   good agent (onto the good agent when it is nearer the goal than that).
/// - simple_adversary_v3 (P): the good agents are assigned to the landmarks, one each, by the
///   Hungarian method at the reset (so one covers the goal and the adversary cannot tell which);
///   the adversary goes to the landmark nearest to it (what it observes, without partial
///   observability).
/// - simple_tag_v3 (P; without partial observability all of it is in each agent's observation):
///   each predator goes to where the nearest prey will be (its position coasting for the
///   lookahead); each prey flees: the move whose lookahead has the least Σ 1/distance to the
///   predators' coasting positions (the nearest weighs most; fleeing the nearest alone lets the
///   others corner it: −39 against −18 per episode) plus kBoundWeight × the reward's bound penalty
///   there (tag_bound), so it keeps inside the arena.
/// - simple_world_comm_v3 (P: the predators see prey inside forests): the predators (the leader,
///   which always says word 0, among them) chase the nearest prey as in simple_tag; a prey flees as
///   in simple_tag (with the reward's 2 × bound) while a predator's coasting position is within
///   kFleeRadius of its own, else goes to the nearest food.
/// - collect_treasure_v1 (P): a collector holding nothing goes to the nearest live treasure no
///   earlier collector has chosen (the nearest at all when every one is chosen), one holding a
///   type to that type's deposit; each deposit goes to the nearest collector holding its type, or,
///   when none does, to the collectors' centroid (what its reward measures). A collector's move
///   also keeps its lookahead out of touching distance of the others' coasting positions
///   (kTouchWeight; MPE2 charges −5 a touch).
/// - simple_formation_v1, simple_line_v1 (P): at every step the targets the reward measures (the
///   circle anchored at the agents' smallest angle around the landmark; the evenly spaced points
///   from landmark 0 to landmark 1) are assigned to the agents by the Hungarian method on the
///   distances, and each goes to its own.
///
/// Moving to a point: the discrete move whose kLookahead-step lookahead (the move now, then
/// coasting, as AssignmentBaseline; with the agent's accel, mass and max speed) ends nearest to it;
/// ties to the lower move, and no move at all when coasting alone ends within kDeadZone of it, so
/// agents stop on their targets.
///
/// A policy keeps state between calls (an assignment made at the reset) and plays one Env at a
/// time; a copy of it is independent of it. It takes discrete actions only (a scenario with
/// continuous_actions cannot be played by it: play_scenario refuses one).

#include <functional>
#include <set>
#include <span>
#include <string>

#include "envs/mpe/play.h"
#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// The scripted policy of `scenario` (dispatched on its name()); throws core::Error naming the
/// scenario when there is none for it.
DiscretePolicy scripted_policy(const Scenario& scenario);

/// The agents of `roles` (play.h's role()) scripted, the others uniformly random from `rng`;
/// throws core::Error naming a role the scenario does not have.
DiscretePolicy team_policy(const Scenario& scenario, const std::set<std::string>& roles,
                           core::Rng& rng);

/// Every agent's action 0 (no move, word 0): the "no-op" policy the scripted ones are compared
/// with.
DiscretePolicy noop_policy();

/// How an agent's body answers a push, for the lookahead.
struct Body {
  double accel = 5.0, mass = 1.0;
  double max_speed = 0.0;  ///< 0: none
  double dt = 0.1, damping = 0.25;
};

/// Agent i's body in world e (the world's accel and max speed for it, which a curriculum may
/// change).
Body body_of(const Worlds& worlds, int e, int agent);

inline constexpr int kLookahead = 3;
inline constexpr double kDeadZone = 0.01;

/// How far an agent with velocity `v` moves in kLookahead steps of movement `move` (0..4) now and
/// coasting after, as the world integrates it without contacts (p += v·dt, v ·= 1 − damping,
/// v += (u·accel/mass)·dt at the first step only, then the max speed's clamp).
Vec2 lookahead(Vec2 v, int move, const Body& body);

/// How far an entity with velocity `v` moves in kLookahead steps of coasting.
Vec2 coast(Vec2 v, const Body& body);

/// The movement (0..4) whose lookahead ends nearest `offset` (the target minus the agent's
/// position); 0 when coasting ends within `dead_zone` of it; ties to the lower move.
int move_toward(Vec2 offset, Vec2 velocity, const Body& body, double dead_zone = kDeadZone);

/// The movement (0..4) whose lookahead displacement d gets the least cost(d); ties to the lower.
int best_move(Vec2 velocity, const Body& body, const std::function<double(Vec2)>& cost);

/// simple_push: how far from the goal, toward the good agent, its scripted adversary stands (the
/// landmark's size: on the goal's edge). On the goal itself scores +0.04 more, 0.1 away 0.3 less,
/// 0.3 away 1.2 less (2 000 episodes).
inline constexpr double kPushGuard = 0.05;
/// simple_tag / simple_world_comm: the weight of the reward's bound penalty against Σ 1/distance
/// to the predators in a fleeing prey's cost (best of 0.1 … 20 against the scripted predators).
inline constexpr double kBoundWeight = 2.5;
/// simple_world_comm: a prey flees while a predator's lookahead is within this of its own, and
/// goes to food otherwise (best of 0.2, 0.3, 0.4, 0.7, 1.0 against the scripted predators).
inline constexpr double kFleeRadius = 0.3;
/// collect_treasure: a collector's lookahead costs kTouchWeight × how far it is inside touching
/// distance + kTouchMargin of another collector's coasting position (MPE2 charges −5 a touch):
/// −0.94 per collector per episode against −3.0 with only a +1 per touch.
inline constexpr double kTouchWeight = 10.0, kTouchMargin = 0.03;

}  // namespace coral::envs::mpe
