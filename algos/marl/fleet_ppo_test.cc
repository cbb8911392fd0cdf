// MAPPO and IPPO on the fleet arena: the same seed gives the same run whatever the thread count;
// the curriculum runs its stages in order; a CI-sized run learns the assigned task; the
// evaluation counts every episode once; the platform's fleet observation (policy/fleet_policy.h)
// is the arena's, number for number.

#include "algos/marl/fleet_ppo.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "policy/fleet_policy.h"

namespace coral::algos::marl {
namespace {

FleetPpoConfig tiny(PpoVariant variant, int threads) {
  FleetPpoConfig config;
  config.variant = variant;
  config.env.task = envs::fleet::Task::kAssigned;
  config.env.robots = 2;
  config.env.side = 120;
  config.env.max_steps = 60;
  config.robots_per_step = 32;
  config.rollout = 16;
  config.robot_steps = 3 * 16 * 32;
  config.threads = threads;
  config.seed = 9;
  return config;
}

// A policy that always stays when greedy: its logits are its biases, action 4 the largest.
policy::SharedActorPolicy staying(int observation_size, bool uniform = false) {
  policy::Mlp network({observation_size, 5}, policy::Activation::kIdentity);
  core::Rng rng(3);
  network.initialize(rng);
  network.weight(0).setZero();
  network.bias(0) << 0, 0, 0, 0, uniform ? 0 : 1;
  return policy::SharedActorPolicy(network, policy::SharedActorPolicy::Rule::kGreedy);
}

TEST(FleetPpo, ThePlatformsObservationIsTheArenasBitForBit) {
  for (const double neighbour_scale : {40.0, 0.0}) {
    for (const double goal_scale : {8.0, 0.0}) {
      envs::fleet::FleetConfig config;
      config.task = envs::fleet::Task::kAssigned;
      config.robots = 12;
      config.neighbours = 4;
      config.neighbour_scale = neighbour_scale;
      config.goal_scale = goal_scale;
      const int envs = 3, n = config.robots, size = config.observation_size();
      envs::fleet::FleetBatch batch(config, envs, 5);
      const auto spec = policy::FleetObservationSpec::from_env_config(config.to_json(), "test");
      ASSERT_EQ(spec.observation_size(), size);
      std::vector<float> obs(static_cast<std::size_t>(envs * n * size)), mine(size);
      std::vector<float> rewards(static_cast<std::size_t>(envs * n));
      std::vector<std::uint8_t> ends(envs);
      std::vector<envs::fleet::Outcome> outcomes(envs);
      std::vector<int> lengths(envs), actions(static_cast<std::size_t>(envs * n)), scratch;
      batch.reset(obs);
      core::Rng rng(7);
      int compared = 0;
      for (int step = 0; step < 40; ++step) {
        for (int e = 0; e < envs; ++e) {
          const auto x = batch.robot_x(e), y = batch.robot_y(e);
          const auto gx = batch.goal_x(e), gy = batch.goal_y(e);
          const auto goal_of = batch.goal_of(e);
          for (int i = 0; i < n; ++i) {
            std::vector<policy::XY> others;
            for (int q = 0; q < n; ++q)
              if (q != i) others.push_back({double(x[q]), double(y[q])});
            const int g = goal_of[static_cast<std::size_t>(i)];
            policy::fleet_observation(spec, {double(x[i]), double(y[i])},
                                      {double(gx[g]), double(gy[g])}, others, mine, scratch);
            const float* theirs = obs.data() + (e * n + i) * size;
            for (int k = 0; k < size; ++k) {
              ASSERT_EQ(mine[static_cast<std::size_t>(k)], theirs[k])
                  << "env " << e << " robot " << i << " number " << k << " step " << step;
              ++compared;
            }
          }
        }
        for (auto& a : actions) a = rng.uniform_int(0, 4);
        batch.step(actions, {obs, rewards, ends, outcomes, lengths});
      }
      EXPECT_EQ(compared, 40 * envs * n * size);
    }
  }
}

TEST(FleetPpo, TheSameSeedGivesTheSameRunWhateverTheThreadCount) {
  for (auto variant : {PpoVariant::kMappo, PpoVariant::kIppo}) {
    for (auto task : {envs::fleet::Task::kAssigned, envs::fleet::Task::kAny}) {
      auto config = tiny(variant, 1);
      config.env.task = task;
      const auto one = train_fleet_ppo(config);
      config.threads = 2;
      const auto two = train_fleet_ppo(config);
      EXPECT_EQ(one.actor.to_json().dump(), two.actor.to_json().dump());
      ASSERT_EQ(one.updates.size(), 3u);
      ASSERT_EQ(two.updates.size(), 3u);
      for (std::size_t u = 0; u < one.updates.size(); ++u) {
        EXPECT_EQ(one.updates[u].episodes, two.updates[u].episodes);
        EXPECT_EQ(one.updates[u].mean_return, two.updates[u].mean_return);
        EXPECT_EQ(one.updates[u].entropy, two.updates[u].entropy);
      }
      config.seed = 10;  // and another seed gives another run
      EXPECT_NE(train_fleet_ppo(config).actor.to_json().dump(), one.actor.to_json().dump());
    }
  }
}

TEST(FleetPpo, TheCurriculumRunsItsTeamSizesInOrderWithTheSameSamplesARollout) {
  auto config = tiny(PpoVariant::kMappo, 1);
  config.curriculum = {1, 2};
  config.env.robots = 4;
  config.robot_steps = 3 * 2 * 16 * 32;  // two updates a stage
  const auto result = train_fleet_ppo(config);
  ASSERT_EQ(result.updates.size(), 6u);
  const int expected[] = {1, 1, 2, 2, 4, 4};
  long long robot_steps = 0;
  for (std::size_t u = 0; u < 6; ++u) {
    EXPECT_EQ(result.updates[u].robots, expected[u]);
    robot_steps += 16 * 32;
    EXPECT_EQ(result.updates[u].robot_steps, robot_steps);
  }
  // One network for every stage: the shared actor reads the same observation size.
  EXPECT_EQ(result.actor.observation_size(), config.env.observation_size());
  config.curriculum = {0};
  EXPECT_THROW(train_fleet_ppo(config), core::Error);
}

TEST(FleetPpo, ACiSizedRunLearnsTheAssignedTask) {
  FleetPpoConfig config;
  config.env.task = envs::fleet::Task::kAssigned;
  config.env.robots = 2;
  config.env.side = 100;
  config.env.max_steps = 100;
  config.env.shaping = true;
  config.robot_steps = 1'600'000;
  config.seed = 1;
  const auto result = train_fleet_ppo(config);
  auto env = config.env;
  env.shaping = false;
  const auto learned = evaluate_fleet(result.actor, env, 200, 4);
  // Sampled from equal logits, the staying policy's actions are uniform: random robots.
  const auto random = evaluate_fleet(staying(env.observation_size(), true), env, 200, 4);
  EXPECT_LE(random.success_rate, 0.05) << random.to_json().dump();
  EXPECT_GE(learned.success_rate, 0.8) << learned.to_json().dump();
  EXPECT_LE(learned.collision_rate, 0.1) << learned.to_json().dump();
}

TEST(FleetPpo, TheEvaluationPlaysEachEnvironmentsEpisodeOnce) {
  envs::fleet::FleetConfig env;
  env.task = envs::fleet::Task::kAny;
  env.robots = 5;
  env.max_steps = 37;
  const auto e = evaluate_fleet(staying(env.observation_size()), env, 50, 2, /*greedy=*/true);
  // Starts are never on a goal nor in contact, so staying ends every episode at the time limit.
  EXPECT_EQ(e.episodes, 50);
  EXPECT_EQ(e.timeout_rate, 1.0);
  EXPECT_EQ(e.success_rate, 0.0);
  EXPECT_EQ(e.collision_rate, 0.0);
  EXPECT_EQ(e.mean_steps, 37.0);
  env.task = envs::fleet::Task::kAssigned;  // another observation size: named, not run
  try {
    evaluate_fleet(staying(26), env, 10, 2, true);
    FAIL() << "a policy of another observation size was run";
  } catch (const core::Error& error) {
    EXPECT_NE(std::string(error.what()).find("26 numbers"), std::string::npos) << error.what();
  }
}

// The platform's recovery in the evaluation: a policy that only stays never reaches a goal, but
// with robots that plan a detour after standing 10 steps it reaches every goal, with the shield
// keeping them apart; it needs each robot's goal, so task any is refused without free goals.
TEST(FleetPpo, TheDetourRecoveryTakesStandingRobotsToTheirGoals) {
  envs::fleet::FleetConfig env;
  env.task = envs::fleet::Task::kAssigned;
  env.robots = 8;
  env.side = 200;
  env.shield = true;
  env.max_steps = 2000;
  const auto still = evaluate_fleet(staying(env.observation_size()), env, 40, 3, true);
  EXPECT_EQ(still.success_rate, 0.0);
  FleetRecovery recovery;
  recovery.escape_after = 10;
  const auto recovered =
      evaluate_fleet(staying(env.observation_size()), env, 40, 3, true, recovery);
  EXPECT_GE(recovered.success_rate, 0.9) << recovered.to_json().dump();
  EXPECT_EQ(recovered.collision_rate, 0.0) << recovered.to_json().dump();
  // The same seed, the same episodes.
  EXPECT_EQ(evaluate_fleet(staying(env.observation_size()), env, 40, 3, true, recovery).to_json(),
            recovered.to_json());
  env.task = envs::fleet::Task::kAny;
  EXPECT_THROW(evaluate_fleet(staying(env.observation_size()), env, 4, 3, true, recovery),
               core::Error);
  // Task any with free goals: each robot's goal is the first it sees, the nearest it claims or
  // nobody does; the detours alone cover every goal.
  env.free_goals = true;
  const auto covered = evaluate_fleet(staying(env.observation_size()), env, 40, 3, true, recovery);
  EXPECT_GE(covered.success_rate, 0.9) << covered.to_json().dump();
  EXPECT_EQ(covered.collision_rate, 0.0) << covered.to_json().dump();
}

}  // namespace
}  // namespace coral::algos::marl
