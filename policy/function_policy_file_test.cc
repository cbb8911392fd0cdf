#include "policy/function_policy_file.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "policy/grid_policy.h"

namespace coral::policy {
namespace {

PolicyDocument document(const std::string& kind, core::Json body) {
  PolicyDocument d;
  d.kind = kind;
  d.env_name = "gridworld";
  d.env_config = GridGeometry{}.to_json();
  d.learner_config = {{"algo", kind}};
  d.body = std::move(body);
  d.source = "p.json";
  return d;
}

PolicyDocument round_trip(const PolicyDocument& d) {
  const auto path =
      std::filesystem::temp_directory_path() / ("coral_" + d.kind + "_roundtrip.json");
  write_policy_file(path, d);
  auto back = read_policy_file(path);
  std::filesystem::remove(path);
  return back;
}

LinearQPolicy random_linear(std::uint64_t seed) {
  LinearQPolicy p;
  core::Rng rng(seed);
  for (double& w : p.values.weights()) w = rng.uniform();
  return p;
}

MlpQPolicy random_mlp() {
  MlpQPolicy p;
  p.network = Mlp({2700, 40, 40, 4}, Activation::kSigmoid);
  core::Rng rng(4);
  p.network.initialize(rng);
  p.network.bias(1)[3] = 0.1 + 0.2;  // 0.30000000000000004
  return p;
}

std::string error_of(const PolicyDocument& d, const GridGeometry& grid = {}) {
  try {
    GridPolicy::load(d, grid);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

TEST(FunctionPolicyFile, LinearKindsRoundTripExactly) {
  const auto linear = random_linear(1);
  const auto back = round_trip(document(kLinearQKind, linear.to_json()));
  EXPECT_EQ(LinearQPolicy::from_json(back.body, back.source).values.weights(),
            linear.values.weights());
  SoftmaxLinearPolicyBody ac;
  ac.actor.weights() = random_linear(2).values.weights();
  ac.critic_weights = {0.1, -1.0 / 3.0, 2e-300};
  const auto back2 = round_trip(document(kSoftmaxLinearKind, ac.to_json()));
  const auto ac2 = SoftmaxLinearPolicyBody::from_json(back2.body, back2.source);
  EXPECT_EQ(ac2.actor.weights(), ac.actor.weights());
  EXPECT_EQ(ac2.critic_weights, ac.critic_weights);
}

TEST(FunctionPolicyFile, MlpRoundTripsExactly) {
  const auto mlp = random_mlp();
  const auto back = round_trip(document(kMlpQKind, mlp.to_json()));
  const auto mlp2 = MlpQPolicy::from_json(back.body, back.source);
  EXPECT_EQ(mlp2.network.sizes(), mlp.network.sizes());
  EXPECT_EQ(mlp2.network.hidden_activation(), Activation::kSigmoid);
  for (int l = 0; l < 3; ++l) {
    EXPECT_TRUE(mlp2.network.weight(l) == mlp.network.weight(l)) << "layer " << l;
    EXPECT_TRUE(mlp2.network.bias(l) == mlp.network.bias(l));
  }
  EXPECT_EQ(mlp2.network.bias(1)[3], 0.30000000000000004);
  EXPECT_EQ(mlp2.grid, GridGeometry{});
}

TEST(FunctionPolicyFile, CorruptOrMismatchedFilesNameTheProblem) {
  auto d = document(kLinearQKind, random_linear(1).to_json());
  auto bad = d;
  bad.body["weights"].erase(bad.body["weights"].begin());
  EXPECT_NE(error_of(bad).find("p.json.policy.weights has 16 numbers, expected 17"),
            std::string::npos);
  bad = d;
  bad.body["weights"][3] = "x";
  EXPECT_NE(error_of(bad).find("p.json.policy.weights has the wrong type"), std::string::npos);
  bad = d;
  bad.body["features"]["set"] = "tiles";
  EXPECT_NE(error_of(bad).find("features.set is \"tiles\", expected \"bearing-pairs\""),
            std::string::npos);
  bad = d;
  bad.body["epsilon"] = 2;
  EXPECT_NE(error_of(bad).find("p.json.policy.epsilon must lie in [0, 1]"), std::string::npos);
  bad = d;
  bad.kind = "linear-v";
  EXPECT_NE(error_of(bad).find("unknown policy kind \"linear-v\""), std::string::npos);
  bad = document(kSoftmaxLinearKind, SoftmaxLinearPolicyBody{}.to_json());
  bad.body["critic"].erase("weights");
  EXPECT_NE(error_of(bad).find("p.json.policy.critic has no field \"weights\""), std::string::npos);

  auto mlp = document(kMlpQKind, random_mlp().to_json());
  EXPECT_NE(
      error_of(mlp, GridGeometry{300, 300, 250, 250, 150, 150}).find("learned on a 30 × 30 grid"),
      std::string::npos);
  bad = mlp;
  bad.body["layers"][1]["biases"][0] = nullptr;
  EXPECT_NE(error_of(bad).find("p.json.policy.layers[1].biases has the wrong type"),
            std::string::npos);
  bad = mlp;
  bad.body["layout"]["sizes"] = {2700, 40, 4};
  EXPECT_NE(error_of(bad).find("layers must be an array of 2 layers"), std::string::npos);
  bad = mlp;
  bad.body["layout"]["hidden"] = "swish";
  EXPECT_NE(error_of(bad).find("unknown activation \"swish\""), std::string::npos);
  bad = mlp;
  bad.body["features"]["grid"]["rows"] = 40;
  EXPECT_NE(error_of(bad).find("one-hot planes of a 40 × 30 grid have 3600 inputs"),
            std::string::npos);
}

TEST(GridPolicy, AppliesEachKind) {
  core::Rng rng(1);
  // A linear rule whose block for +j (action 1) has a large bias-like weight on cos(goal): greedy
  // +j.
  LinearQPolicy linear;
  linear.values.weights()[1 + 4 * 1 + 1] = 10.0;
  const auto greedy =
      GridPolicy::load(document(kLinearQKind, linear.to_json()), GridGeometry{}, 0.0);
  EXPECT_EQ(greedy.choose(GridGeometry{}.state_of(5, 5), rng), 1);
  EXPECT_EQ(greedy.description(), "linear-q, epsilon-greedy with epsilon 0");
  // The same file on the ×10 grid.
  const GridGeometry big{300, 300, 250, 250, 150, 150};
  EXPECT_EQ(GridPolicy::load(document(kLinearQKind, linear.to_json()), big, 0.0)
                .choose(big.state_of(50, 50), rng),
            1);
  // ε = 1: uniform actions.
  const auto uniform =
      GridPolicy::load(document(kLinearQKind, linear.to_json()), GridGeometry{}, 1.0);
  int counts[4] = {};
  for (int n = 0; n < 4000; ++n) ++counts[uniform.choose(0, rng)];
  for (int c : counts) EXPECT_GT(c, 850);
  const auto mlp =
      GridPolicy::load(document(kMlpQKind, random_mlp().to_json()), GridGeometry{}, 0.0);
  const int a = mlp.choose(100, rng);
  EXPECT_EQ(mlp.choose(100, rng), a);
  EXPECT_THROW(GridPolicy::load(document(kSoftmaxLinearKind, SoftmaxLinearPolicyBody{}.to_json()),
                                GridGeometry{}, 0.1),
               core::Error);
}

}  // namespace
}  // namespace coral::policy
