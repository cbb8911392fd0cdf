#include "algos/marl/marl.h"

#include <gtest/gtest.h>

#include "envs/multigrid/multigrid.h"

namespace coral::algos::marl {
namespace {

std::vector<std::vector<MarlEpisode>> train_seeds(MarlMethod method, int seeds) {
  std::vector<std::vector<MarlEpisode>> runs;
  for (int seed = 0; seed < seeds; ++seed) {
    envs::CoverageWorld world(envs::thesis_multigrid());
    MarlConfig config;
    config.method = method;
    config.seed = seed;
    runs.push_back(train_marl(world, config).episodes);
  }
  return runs;
}

// SPEC §3 with 10 seeds: every method's last 200-episode block succeeds ≥ 95 %; MAAC's mean
// return is ≥ −12 (the optimum is −8).
TEST(Marl, ThesisComparisonWithTenSeeds) {
  for (auto method :
       {MarlMethod::kCentralizedQ, MarlMethod::kHystereticQ, MarlMethod::kActorCritic}) {
    const auto blocks = block_statistics(train_seeds(method, 10), 200);
    ASSERT_EQ(blocks.size(), 25u);
    const auto& last = blocks.back();
    std::printf("%s: last block %.2f ± %.2f, success %.3f\n", marl_method_name(method).c_str(),
                last.mean, last.std, last.success_rate);
    EXPECT_GE(last.success_rate, 0.95) << marl_method_name(method);
    EXPECT_LE(last.mean, -8.0) << "nothing beats the optimum";
    if (method == MarlMethod::kActorCritic) {
      EXPECT_GE(last.mean, -12.0);
    }
    EXPECT_LT(blocks.front().mean, last.mean) << "learning must improve the return";
  }
}

TEST(Marl, SameSeedSameRunBitForBit) {
  for (auto method :
       {MarlMethod::kCentralizedQ, MarlMethod::kHystereticQ, MarlMethod::kActorCritic}) {
    envs::CoverageWorld a_world(envs::thesis_multigrid()), b_world(envs::thesis_multigrid());
    MarlConfig config;
    config.method = method;
    config.episodes = 300;
    config.seed = 4;
    const auto a = train_marl(a_world, config);
    const auto b = train_marl(b_world, config);
    EXPECT_EQ(a.policy.to_json(), b.policy.to_json());
    ASSERT_EQ(a.episodes.size(), b.episodes.size());
    for (std::size_t k = 0; k < a.episodes.size(); ++k)
      EXPECT_EQ(a.episodes[k].ret, b.episodes[k].ret);
  }
}

TEST(Marl, BlockStatisticsPoolTheSeeds) {
  std::vector<std::vector<MarlEpisode>> runs = {{{1, 5, -4.0, 1}, {2, 5, -6.0, 0}},
                                                {{1, 5, -8.0, 1}, {2, 5, -2.0, -1}}};
  const auto blocks = block_statistics(runs, 2);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_DOUBLE_EQ(blocks[0].mean, -5.0);
  EXPECT_DOUBLE_EQ(blocks[0].std, std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(blocks[0].success_rate, 0.5);
}

TEST(Marl, TableThreeTwoDistancesAreANamedAlternative) {
  envs::CoverageWorld world(envs::thesis_multigrid());
  MarlConfig config;
  config.method = MarlMethod::kHystereticQ;
  config.features = policy::TeamFeatureSet::kDistances;
  config.episodes = 50;
  const auto result = train_marl(world, config);
  EXPECT_EQ(result.policy.features().set(), policy::TeamFeatureSet::kDistances);
  EXPECT_EQ(result.episodes.size(), 50u);
}

TEST(Marl, CentralizedQRejectsManyAgents) {
  envs::CoverageWorld world(envs::multigrid(4));
  MarlConfig config;
  config.method = MarlMethod::kCentralizedQ;
  config.features = policy::TeamFeatureSet::kLocal;
  EXPECT_THROW(train_marl(world, config), core::Error);
}

}  // namespace
}  // namespace coral::algos::marl

namespace coral::algos::marl {
namespace {

// Beyond the thesis: a decentralized method with the local features solves 4 agents and 4 goals
// on 30×30 (random starts) with ≥ 90 % success in the last block.
TEST(Marl, FourAgentsFourGoalsWithLocalFeatures) {
  envs::CoverageWorld world(envs::multigrid(4));
  MarlConfig config;
  config.method = MarlMethod::kHystereticQ;
  config.features = policy::TeamFeatureSet::kLocal;
  config.seed = 1;
  const auto result = train_marl(world, config);
  const auto blocks = block_statistics({result.episodes}, 200);
  std::printf("4 agents, hq/local: last block %.2f ± %.2f, success %.3f\n", blocks.back().mean,
              blocks.back().std, blocks.back().success_rate);
  EXPECT_GE(blocks.back().success_rate, 0.90);
  envs::CoverageWorld eval_world(envs::multigrid(4));
  auto policy = result.policy;
  policy.set_epsilon(0.0);
  const auto eval = evaluate_team(eval_world, policy, 200, 9, /*greedy=*/true);
  std::printf("greedy evaluation: success %.3f, collision %.3f\n", eval.success_rate,
              eval.collision_rate);
  EXPECT_GE(eval.success_rate, 0.85);
}

}  // namespace
}  // namespace coral::algos::marl
