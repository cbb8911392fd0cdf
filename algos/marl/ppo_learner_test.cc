// MAPPO and IPPO on the learners' interface (ppo_learner.h): a bad config names its field; a
// continuous or mismatched batch is refused; the same seed gives the same networks whatever the
// batch's threads; short runs learn beyond chance; one learner on every implementation of the
// interface (MPE with two groups, the fleet arena, the coverage world with its masks).

#include "algos/marl/ppo_learner.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "algos/marl/learner_test_support.h"
#include "core/error.h"
#include "core/json.h"
#include "envs/arena/arena.h"
#include "envs/coverage/coverage_batch.h"
#include "envs/fleet/fleet_agents.h"
#include "envs/mpe/batch.h"
#include "envs/mpe/registry.h"

namespace coral::algos::marl {
namespace {

using testing::mpe_scenario;
using testing::play_return;

PpoLearnerConfig small(PpoVariant variant, long long steps) {
  PpoLearnerConfig c;
  c.variant = variant;
  c.env_steps = steps;
  c.envs = 8;
  c.seed = 3;
  return c;
}

TEST(PpoLearner, ABadConfigNamesItsFieldAndABatchThatDoesNotFitIsRefused) {
  PpoLearnerConfig c;
  EXPECT_NO_THROW(c.validate());
  c.epochs = 0;
  EXPECT_THROW(c.validate(), core::Error);
  try {
    c.validate();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("epochs"), std::string::npos);
  }
  c = {};
  c.gamma = 2;
  EXPECT_THROW(c.validate(), core::Error);
  envs::mpe::Batch continuous(mpe_scenario("simple_spread_v3", 2, true), 8, 0);
  EXPECT_THROW(train_ppo_learner(continuous, small(PpoVariant::kMappo, 100)), core::Error);
  envs::mpe::Batch other(mpe_scenario("simple_spread_v3", 2), 4, 0);
  EXPECT_THROW(train_ppo_learner(other, small(PpoVariant::kMappo, 100)), core::Error);
}

std::string fingerprint(const PpoLearnerResult& r) {
  std::string out;
  for (const auto& actor : r.actors) out += actor.to_json().dump();
  for (const auto& report : r.reports)
    out += std::to_string(report.mean_return) + std::to_string(report.entropy);
  return out;
}

TEST(PpoLearner, TheSameSeedGivesTheSameNetworksWhateverTheThreads) {
  for (const PpoVariant variant : {PpoVariant::kMappo, PpoVariant::kIppo}) {
    auto c = small(variant, 600);
    c.minibatches = 2;
    envs::mpe::Batch one(mpe_scenario("simple_speaker_listener_v4"), c.envs, 5, 1);
    envs::mpe::Batch two(mpe_scenario("simple_speaker_listener_v4"), c.envs, 5, 2);
    EXPECT_EQ(fingerprint(train_ppo_learner(one, c)), fingerprint(train_ppo_learner(two, c)))
        << ppo_variant_name(variant);
  }
}

TEST(PpoLearner, EachShortRunLearnsBeyondChance) {
  const auto simple = mpe_scenario("simple_v3");
  const double random = play_return(simple, nullptr, 200);
  for (const PpoVariant variant : {PpoVariant::kMappo, PpoVariant::kIppo}) {
    envs::mpe::Batch batch(simple, 8, 1);
    auto result = train_ppo_learner(batch, small(variant, 60'000));
    const double learned = play_return(simple, &result.actors, 200);
    EXPECT_GT(learned, random + 15) << ppo_variant_name(variant) << ", random " << random;
  }
  const auto listener = mpe_scenario("simple_speaker_listener_v4");
  envs::mpe::Batch batch(listener, 8, 1);
  auto result = train_ppo_learner(batch, small(PpoVariant::kMappo, 100'000));
  const double learned = play_return(listener, &result.actors, 200);
  const double random_listener = play_return(listener, nullptr, 200);
  EXPECT_GT(learned, random_listener + 8) << "random " << random_listener;
}

TEST(PpoLearner, OneLearnerOnEveryImplementationOfTheInterface) {
  envs::mpe::Batch listener(mpe_scenario("simple_speaker_listener_v4"), 8, 0);
  const auto sl = train_ppo_learner(listener, small(PpoVariant::kMappo, 400));
  ASSERT_EQ(sl.actors.size(), 2u);
  EXPECT_EQ(sl.actors[0].num_actions(), 3);
  EXPECT_EQ(sl.actors[1].observation_size(), 11);

  envs::fleet::FleetConfig arena;
  arena.robots = 3;
  arena.max_steps = 40;
  envs::fleet::FleetAgents robots(arena, 8, 0);
  const auto fleet = train_ppo_learner(robots, small(PpoVariant::kMappo, 640));
  ASSERT_EQ(fleet.actors.size(), 1u);
  EXPECT_EQ(fleet.actors[0].observation_size(), arena.observation_size());
  EXPECT_EQ(fleet.reports.size(), 2u);

  auto grid = envs::thesis_arena(envs::ArenaTask::kLandmarks);
  grid.max_steps = 50;
  envs::CoverageBatch coverage(grid, 8, 0);
  const auto cov = train_ppo_learner(coverage, small(PpoVariant::kIppo, 800));
  ASSERT_EQ(cov.actors.size(), 1u);
  EXPECT_EQ(cov.actors[0].num_actions(), 4);
  EXPECT_GT(cov.reports.back().episodes + fleet.reports.back().episodes, 0);
}

// A batch with masks: one agent, three actions, action 0 (reward 2) forbidden, action 1 rewarded
// 1, action 2 nothing; five-step episodes. A forbidden action taken fails the test.
class MaskedBandit final : public rl::MultiAgentBatch {
 public:
  explicit MaskedBandit(int envs) {
    spec_.envs = envs;
    spec_.agents = 1;
    spec_.groups = {{"agent", {0}, 1, 3, 0}};
    spec_.observation_offset = {0, 1};
    spec_.state_size = 1;
    spec_.max_steps = 5;
    spec_.masks = true;
    steps_.assign(static_cast<std::size_t>(envs), 0);
  }
  const rl::BatchSpec& spec() const override { return spec_; }
  void reset(std::span<float> observations) override {
    std::fill(observations.begin(), observations.end(), 1.0f);
  }
  void step(std::span<const int> actions, const rl::BatchStep& out) override {
    for (std::size_t e = 0; e < actions.size(); ++e) {
      EXPECT_NE(actions[e], 0) << "a forbidden action was taken";
      out.rewards[e] = actions[e] == 0 ? 2.0 : actions[e] == 1 ? 1.0 : 0.0;
      steps_[e] = (steps_[e] + 1) % spec_.max_steps;
      out.terminations[e] = 0;
      out.truncations[e] = steps_[e] == 0 ? 1 : 0;
      out.observations[e] = 1.0f;
    }
  }
  void step_continuous(std::span<const float>, const rl::BatchStep&) override {}
  void state(std::span<float> out) const override { std::fill(out.begin(), out.end(), 1.0f); }
  void action_masks(std::span<std::uint8_t> out) const override {
    for (std::size_t k = 0; k < out.size(); k += 3) {
      out[k] = 0;
      out[k + 1] = out[k + 2] = 1;
    }
  }

 private:
  rl::BatchSpec spec_;
  std::vector<int> steps_;
};

TEST(PpoLearner, AMaskedActionIsNeverTaken) {
  MaskedBandit bandit(8);
  const auto result = train_ppo_learner(bandit, small(PpoVariant::kMappo, 4'000));
  auto actor = result.actors.front();
  core::Rng rng(1);
  actor.act(std::vector<float>{1.0f}, rng);
  EXPECT_GT(actor.logits()[1], actor.logits()[2]);    // the allowed reward was learned
  EXPECT_GT(result.reports.back().mean_return, 4.0);  // five steps of action 1: 5
}

}  // namespace
}  // namespace coral::algos::marl
