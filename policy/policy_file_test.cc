#include "policy/policy_file.h"

#include <filesystem>

#include <gtest/gtest.h>

namespace coral::policy {
namespace {

PolicyDocument tabular_document() {
  TabularPolicy t;
  t.num_states = 3;
  t.num_actions = 2;
  t.actions = {0, 1, -1};
  t.action_values = {0.1, 0.0, 0.2, 0.30000000000000004, 0.0, 0.0};
  PolicyDocument d;
  d.kind = "tabular";
  d.env_name = "gridworld";
  d.env_config = {{"rows", 3}};
  d.learner_config = {{"algo", "q-learning"}};
  d.body = t.to_json();
  return d;
}

std::string error_of(const core::Json& json) {
  try {
    policy_from_json(json, "p.json");
    TabularPolicy::from_json(json["policy"], "p.json");
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

TEST(PolicyFile, RoundTripsExactly) {
  const auto path = std::filesystem::temp_directory_path() / "coral_policy_roundtrip.json";
  const auto d = tabular_document();
  write_policy_file(path, d);
  const auto back = read_policy_file(path);
  EXPECT_EQ(to_json(back), to_json(d));
  const auto t = TabularPolicy::from_json(back.body, back.source);
  EXPECT_EQ(t.action_values[3], 0.30000000000000004);  // bit-exact doubles
  std::filesystem::remove(path);
}

TEST(PolicyFile, ErrorsNameTheProblem) {
  auto json = to_json(tabular_document());
  auto bad = json;
  bad["format"] = "something";
  EXPECT_NE(error_of(bad).find("not a coral policy file"), std::string::npos);
  bad = json;
  bad["version"] = 7;
  EXPECT_NE(error_of(bad).find("version 7"), std::string::npos);
  bad = json;
  bad.erase("policy");
  EXPECT_NE(error_of(bad).find("\"policy\""), std::string::npos);
  bad = json;
  bad["policy"]["actions"] = {0, 1};
  EXPECT_NE(error_of(bad).find("p.json.policy.actions has 2 entries"), std::string::npos);
  bad = json;
  bad["policy"]["actions"][1] = 5;
  EXPECT_NE(error_of(bad).find("actions[1] = 5"), std::string::npos);
  bad = json;
  bad["policy"]["action_values"] = "nope";
  EXPECT_NE(error_of(bad).find("wrong type"), std::string::npos);
  EXPECT_EQ(error_of(json), "");
}

}  // namespace
}  // namespace coral::policy
