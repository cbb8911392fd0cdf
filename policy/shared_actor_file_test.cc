// The shared-actor policy kind: greedy and sampled actions from the logits, a file round trip
// that acts the same, and bodies with the wrong sizes, rule or kind named.

#include "policy/shared_actor_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"

namespace coral::policy {
namespace {

// One linear layer: logits = W·obs + b with obs of 2 numbers and 3 actions.
SharedActorPolicy linear(SharedActorPolicy::Rule rule) {
  Mlp network({2, 3}, Activation::kIdentity);
  network.weight(0) << 1, 0, 0, 1, -1, -1;
  network.bias(0) << 0, 0, 0.5;
  return SharedActorPolicy(std::move(network), rule);
}

// What reading `body` as actor.json's throws ("accepted" when it reads).
std::string message(const core::Json& body) {
  try {
    SharedActorPolicy::from_json(body, "actor.json");
  } catch (const core::Error& error) {
    return std::string(error.what());
  }
  return std::string("accepted");
}

TEST(SharedActor, GreedyTakesTheLargestLogitAndSampleFollowsTheSoftmax) {
  auto greedy = linear(SharedActorPolicy::Rule::kGreedy);
  core::Rng rng(1);
  EXPECT_EQ(greedy.act(std::vector<float>{2, 1}, rng), 0);
  EXPECT_EQ(greedy.act(std::vector<float>{1, 2}, rng), 1);
  EXPECT_EQ(greedy.act(std::vector<float>{-1, -1}, rng), 2);
  EXPECT_EQ(greedy.act(std::vector<float>{1, 1}, rng), 0);  // a tie goes to the first
  auto sample = linear(SharedActorPolicy::Rule::kSample);
  std::vector<int> counts(3, 0);
  const int draws = 60000;
  for (int k = 0; k < draws; ++k)
    ++counts[static_cast<std::size_t>(sample.act(std::vector<float>{0, 1}, rng))];
  // logits (0, 1, −0.5): softmax 0.2312, 0.6285, 0.1402
  const double z = 1 + std::exp(1.0) + std::exp(-0.5);
  EXPECT_NEAR(counts[0] / double(draws), 1 / z, 0.01);
  EXPECT_NEAR(counts[1] / double(draws), std::exp(1.0) / z, 0.01);
  EXPECT_NEAR(counts[2] / double(draws), std::exp(-0.5) / z, 0.01);
  EXPECT_THROW(greedy.act(std::vector<float>{1, 2, 3}, rng), core::Error);
}

TEST(SharedActor, AFileRoundTripActsTheSame) {
  auto policy = linear(SharedActorPolicy::Rule::kSample);
  PolicyDocument document;
  document.kind = kSharedActorKind;
  document.env_name = "simple_spread_v3";
  document.body = policy.to_json();
  const auto back = read_shared_actor(policy_from_json(to_json(document), "actor.json"));
  EXPECT_EQ(back.rule(), SharedActorPolicy::Rule::kSample);
  EXPECT_EQ(back.observation_size(), 2);
  EXPECT_EQ(back.num_actions(), 3);
  EXPECT_EQ(back.network().weight(0), policy.network().weight(0));
  EXPECT_EQ(back.network().bias(0), policy.network().bias(0));
}

// The assigned-landmark input: the network reads the assigned landmark, then the observation.
TEST(SharedActor, TheAssignedLandmarkInputGoesBeforeTheObservation) {
  // N = 2 (12 numbers); logits = (input[0], input[1], 0, 0, 0): the landmark's x decides.
  Mlp network({14, 5}, Activation::kIdentity);
  network.weight(0).setZero();
  network.weight(0)(0, 0) = 1;
  network.weight(0)(1, 0) = -1;
  network.bias(0).setZero();
  SharedActorPolicy policy(std::move(network), SharedActorPolicy::Rule::kGreedy,
                           SharedActorPolicy::Input::kAssignedLandmark);
  EXPECT_EQ(policy.observation_size(), 12);
  core::Rng rng(1);
  // This agent takes landmark 1 (at −3; spread_assignment_test): its x is negative → action 1.
  const std::vector<float> far = {0, 0, 0.3f, -0.2f, 1, 0, -3, 0, 1.2f, 0, 0, 0};
  EXPECT_EQ(policy.act(far, rng), 1);
  // With the other agent behind, it takes landmark 0 (at +1) → action 0.
  const std::vector<float> near = {0, 0, 0.3f, -0.2f, 1, 0, -3, 0, -1.5f, 0, 0, 0};
  EXPECT_EQ(policy.act(near, rng), 0);
  PolicyDocument document;
  document.kind = kSharedActorKind;
  document.body = policy.to_json();
  EXPECT_EQ(document.body.at("input"), "assigned-landmark");
  EXPECT_EQ(document.body.at("observation_size"), 12);
  auto back = read_shared_actor(policy_from_json(to_json(document), "actor.json"));
  EXPECT_EQ(back.input(), SharedActorPolicy::Input::kAssignedLandmark);
  EXPECT_EQ(back.act(far, rng), 1);
  EXPECT_EQ(back.act(near, rng), 0);
  // A network too narrow for simple_spread's 6N numbers beside the landmark is refused.
  EXPECT_THROW(
      SharedActorPolicy(Mlp({9, 5}, Activation::kIdentity), SharedActorPolicy::Rule::kGreedy,
                        SharedActorPolicy::Input::kAssignedLandmark),
      core::Error);
}

TEST(SharedActor, BadBodiesAreNamed) {
  const core::Json good = linear(SharedActorPolicy::Rule::kGreedy).to_json();
  core::Json body = good;
  body["observation_size"] = 3;
  EXPECT_NE(message(body).find("actor.json.policy.observation_size is 3"), std::string::npos)
      << message(body);
  body = good;
  body["num_actions"] = 5;
  EXPECT_NE(message(body).find("num_actions is 5"), std::string::npos) << message(body);
  body = good;
  body["action_rule"] = "epsilon";
  EXPECT_NE(message(body).find("action_rule"), std::string::npos) << message(body);
  body = good;
  body["input"] = "landmarks";
  EXPECT_NE(message(body).find("actor.json.policy.input is \"landmarks\""), std::string::npos)
      << message(body);
  body = good;
  body["input"] = "assigned-landmark";  // 2 observation numbers, 2 wider than the network
  EXPECT_NE(message(body).find("the assigned-landmark input puts 2 numbers before it"),
            std::string::npos)
      << message(body);
  body = good;
  body["layers"][0]["biases"] = {0, 1};
  EXPECT_NE(message(body).find("biases"), std::string::npos) << message(body);
  PolicyDocument document;
  document.kind = "tabular";
  document.source = "table.json";
  EXPECT_THROW(read_shared_actor(document), core::Error);
}

// A deterministic continuous actor: tanh outputs mapped onto its bounds, a round trip that acts
// the same, and what it refuses.
TEST(SharedActor, AContinuousActorMapsItsTanhOntoTheBounds) {
  Mlp network({2, 2}, Activation::kIdentity, Activation::kTanh);
  network.weight(0) << 1, 0, 0, -2;
  network.bias(0) << 0, 0.5;
  auto actor = SharedActorPolicy::continuous(std::move(network), -1.0f, 3.0f);
  EXPECT_TRUE(actor.is_continuous());
  std::vector<float> action(2);
  actor.act_continuous(std::vector<float>{0.4f, 0.1f}, action);
  EXPECT_NEAR(action[0], -1 + 2 * (std::tanh(0.4) + 1), 1e-6);
  EXPECT_NEAR(action[1], -1 + 2 * (std::tanh(0.5 - 0.2) + 1), 1e-6);
  core::Rng rng(1);
  EXPECT_THROW(actor.act(std::vector<float>{0.4f, 0.1f}, rng), core::Error);
  std::vector<float> narrow(1);
  EXPECT_THROW(actor.act_continuous(std::vector<float>{0.4f, 0.1f}, narrow), core::Error);
  auto discrete = linear(SharedActorPolicy::Rule::kGreedy);
  std::vector<float> three(3);
  EXPECT_THROW(discrete.act_continuous(std::vector<float>{0, 1}, three), core::Error);

  PolicyDocument document;
  document.kind = kSharedActorKind;
  document.body = actor.to_json();
  EXPECT_EQ(document.body.at("action_rule"), "deterministic");
  auto back = read_shared_actor(policy_from_json(to_json(document), "actor.json"));
  EXPECT_EQ(back.action_low(), -1.0f);
  EXPECT_EQ(back.action_high(), 3.0f);
  std::vector<float> again(2);
  back.act_continuous(std::vector<float>{0.4f, 0.1f}, again);
  EXPECT_EQ(again, action);

  core::Json body = document.body;
  body.erase("action_high");
  EXPECT_NE(message(body).find("action_high"), std::string::npos) << message(body);
  body = document.body;
  body["action_low"] = 5;
  EXPECT_NE(message(body).find("action_low 5"), std::string::npos) << message(body);
  body = document.body;
  body["input"] = "assigned-landmark";
  EXPECT_NE(message(body).find("input"), std::string::npos) << message(body);
}

}  // namespace
}  // namespace coral::policy
