#include "policy/function_policy_file.h"

#include <cmath>

namespace coral::policy {

namespace {

core::Json feature_json(const char* set, int size) { return {{"set", set}, {"size", size}}; }

void check_features(const core::Json& body, const char* set, int size, const std::string& ctx) {
  const auto features = core::get_field<core::Json>(body, "features", ctx);
  const auto name = core::get_field<std::string>(features, "set", ctx + ".features");
  if (name != set) {
    throw core::Error(ctx + ".features.set is \"" + name + "\", expected \"" + set + "\"");
  }
  const int got = core::get_field_or<int>(features, "size", ctx + ".features", size);
  if (got != size) {
    throw core::Error(ctx + ".features.size is " + std::to_string(got) + ", expected " +
                      std::to_string(size));
  }
}

std::vector<double> finite_numbers(const core::Json& body, const char* key, std::size_t count,
                                   const std::string& ctx) {
  auto v = core::get_field<std::vector<double>>(body, key, ctx);
  if (v.size() != count) {
    throw core::Error(ctx + "." + key + " has " + std::to_string(v.size()) + " numbers, expected " +
                      std::to_string(count));
  }
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!std::isfinite(v[k])) {
      throw core::Error(ctx + "." + key + "[" + std::to_string(k) + "] is not a finite number");
    }
  }
  return v;
}

double read_epsilon(const core::Json& body, const std::string& ctx) {
  const double e = core::get_field<double>(body, "epsilon", ctx);
  if (!(e >= 0.0 && e <= 1.0)) throw core::Error(ctx + ".epsilon must lie in [0, 1]");
  return e;
}

void read_action_blocks(const core::Json& body, ActionBlockWeights& weights,
                        const std::string& ctx) {
  check_features(body, BearingFeatures::kName, BearingFeatures::kSize, ctx);
  const auto layout = core::get_field<std::string>(body, "layout", ctx);
  if (layout != kActionBlockLayout) {
    throw core::Error(ctx + ".layout is \"" + layout + "\", expected \"" + kActionBlockLayout +
                      "\"");
  }
  const int actions = core::get_field<int>(body, "num_actions", ctx);
  if (actions != weights.num_actions()) {
    throw core::Error(ctx + ".num_actions is " + std::to_string(actions) + ", expected " +
                      std::to_string(weights.num_actions()));
  }
  weights.set_weights(
      finite_numbers(body, "weights", static_cast<std::size_t>(weights.size()), ctx));
}

}  // namespace

core::Json LinearQPolicy::to_json() const {
  return {{"features", feature_json(BearingFeatures::kName, BearingFeatures::kSize)},
          {"layout", kActionBlockLayout},
          {"num_actions", values.num_actions()},
          {"weights", values.weights()},
          {"epsilon", epsilon}};
}

LinearQPolicy LinearQPolicy::from_json(const core::Json& body, const std::string& source) {
  const std::string ctx = source + ".policy";
  LinearQPolicy p;
  read_action_blocks(body, p.values, ctx);
  p.epsilon = read_epsilon(body, ctx);
  return p;
}

core::Json SoftmaxLinearPolicyBody::to_json() const {
  return {{"features", feature_json(BearingFeatures::kName, BearingFeatures::kSize)},
          {"layout", kActionBlockLayout},
          {"num_actions", actor.num_actions()},
          {"weights", actor.weights()},
          {"critic",
           {{"features", feature_json(DistanceFeatures::kName, DistanceFeatures::kSize)},
            {"weights", critic_weights}}}};
}

SoftmaxLinearPolicyBody SoftmaxLinearPolicyBody::from_json(const core::Json& body,
                                                           const std::string& source) {
  const std::string ctx = source + ".policy";
  SoftmaxLinearPolicyBody p;
  read_action_blocks(body, p.actor, ctx);
  const auto critic = core::get_field<core::Json>(body, "critic", ctx);
  check_features(critic, DistanceFeatures::kName, DistanceFeatures::kSize, ctx + ".critic");
  p.critic_weights = finite_numbers(critic, "weights", DistanceFeatures::kSize, ctx + ".critic");
  return p;
}

core::Json mlp_to_json(const Mlp& network) {
  core::Json layers = core::Json::array();
  for (int l = 0; l < network.num_layers(); ++l) {
    const Eigen::MatrixXd& w = network.weight(l);
    std::vector<double> row_major;
    row_major.reserve(static_cast<std::size_t>(w.size()));
    for (Eigen::Index r = 0; r < w.rows(); ++r) {
      for (Eigen::Index c = 0; c < w.cols(); ++c) row_major.push_back(w(r, c));
    }
    const Eigen::VectorXd& b = network.bias(l);
    layers.push_back(
        {{"weights", row_major}, {"biases", std::vector<double>(b.data(), b.data() + b.size())}});
  }
  return {{"layout",
           {{"sizes", network.sizes()},
            {"hidden", activation_name(network.hidden_activation())},
            {"output", activation_name(network.output_activation())}}},
          {"layers", layers}};
}

Mlp mlp_from_json(const core::Json& json, const std::string& ctx) {
  const auto layout = core::get_field<core::Json>(json, "layout", ctx);
  const auto sizes = core::get_field<std::vector<int>>(layout, "sizes", ctx + ".layout");
  if (sizes.size() < 2)
    throw core::Error(ctx + ".layout.sizes needs at least an input and an output size");
  for (int n : sizes) {
    if (n < 1 || n > 1'000'000)
      throw core::Error(ctx + ".layout.sizes has a size out of range: " + std::to_string(n));
  }
  Mlp network(sizes,
              activation_from_name(core::get_field<std::string>(layout, "hidden", ctx + ".layout"),
                                   ctx + ".layout.hidden"),
              activation_from_name(core::get_field<std::string>(layout, "output", ctx + ".layout"),
                                   ctx + ".layout.output"));
  const auto layers = core::get_field<core::Json>(json, "layers", ctx);
  if (!layers.is_array() || layers.size() != sizes.size() - 1) {
    throw core::Error(ctx + ".layers must be an array of " + std::to_string(sizes.size() - 1) +
                      " layers (one per pair of sizes)");
  }
  for (int l = 0; l < network.num_layers(); ++l) {
    const std::string lctx = ctx + ".layers[" + std::to_string(l) + "]";
    const std::size_t rows = static_cast<std::size_t>(sizes[l + 1]),
                      cols = static_cast<std::size_t>(sizes[l]);
    const auto w = finite_numbers(layers[l], "weights", rows * cols, lctx);
    const auto b = finite_numbers(layers[l], "biases", rows, lctx);
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < cols; ++c) network.weight(l)(r, c) = w[r * cols + c];
      network.bias(l)[r] = b[r];
    }
  }
  return network;
}

core::Json MlpQPolicy::to_json() const {
  core::Json body = mlp_to_json(network);
  body["features"] = {{"set", OneHotPlanes::kName},
                      {"planes", {"agent", "goal", "obstacle"}},
                      {"grid", grid.to_json()}};
  body["epsilon"] = epsilon;
  return body;
}

MlpQPolicy MlpQPolicy::from_json(const core::Json& body, const std::string& source) {
  const std::string ctx = source + ".policy";
  MlpQPolicy p;
  const auto features = core::get_field<core::Json>(body, "features", ctx);
  const auto set = core::get_field<std::string>(features, "set", ctx + ".features");
  if (set != OneHotPlanes::kName) {
    throw core::Error(ctx + ".features.set is \"" + set + "\", expected \"" + OneHotPlanes::kName +
                      "\"");
  }
  p.grid = GridGeometry::from_json(core::get_field<core::Json>(features, "grid", ctx + ".features"),
                                   ctx + ".features.grid");
  p.network = mlp_from_json(body, ctx);
  if (p.network.input_size() != 3 * p.grid.num_states()) {
    throw core::Error(ctx + ".layout.sizes[0] is " + std::to_string(p.network.input_size()) +
                      ", but one-hot planes of a " + std::to_string(p.grid.rows) + " × " +
                      std::to_string(p.grid.cols) + " grid have " +
                      std::to_string(3 * p.grid.num_states()) + " inputs");
  }
  p.epsilon = read_epsilon(body, ctx);
  return p;
}

}  // namespace coral::policy
