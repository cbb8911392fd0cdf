#pragma once
/// \file
/// The policy-file bodies of the function-approximation kinds (the envelope is policy_file.h):
///
///     "linear-q":       {"features": {"set": "bearing-pairs", "size": 4},
///                        "layout": "bias+action-blocks", "num_actions": 4,
///                        "weights": [17 numbers], "epsilon": 0.3}
///     "softmax-linear": {"features": ..., "layout": ..., "num_actions": 4, "weights": [17],
///                        "critic": {"features": {"set": "distances", "size": 3}, "weights": [3]}}
///     "mlp-q":          {"features": {"set": "one-hot-planes", "planes": ["agent","goal",
///                        "obstacle"], "grid": {"rows","cols","goal","obstacle"}},
///                        "layout": {"sizes": [2700,40,40,4], "hidden": "sigmoid",
///                        "output": "identity"},
///                        "layers": [{"weights": [row-major], "biases": [...]}, ...],
///                        "epsilon": 0.3}
///
/// "epsilon" is the ε of the ε-greedy rule the policy is evaluated with (the thesis tests with
/// ε = 0.3). Doubles are written in their shortest round-trip form, so files round-trip exactly.
/// Reading names the file and the field that is wrong.

#include <string>

#include "core/json.h"
#include "policy/features.h"
#include "policy/linear.h"
#include "policy/mlp.h"

namespace coral::policy {

inline constexpr const char* kLinearQKind = "linear-q";
inline constexpr const char* kSoftmaxLinearKind = "softmax-linear";
inline constexpr const char* kMlpQKind = "mlp-q";

/// Linear action values over bearing features, applied ε-greedily.
struct LinearQPolicy {
  LinearActionValues values{BearingFeatures::kSize, 4};
  double epsilon = 0.3;
  core::Json to_json() const;
  static LinearQPolicy from_json(const core::Json& body, const std::string& source);
};

/// A softmax actor over bearing features with its linear critic over distances.
struct SoftmaxLinearPolicyBody {
  SoftmaxLinearPolicy actor{BearingFeatures::kSize, 4};
  std::vector<double> critic_weights = std::vector<double>(DistanceFeatures::kSize, 0.0);
  core::Json to_json() const;
  static SoftmaxLinearPolicyBody from_json(const core::Json& body, const std::string& source);
};

/// An MLP over one-hot planes giving one action value per output, applied ε-greedily.
struct MlpQPolicy {
  GridGeometry grid;
  Mlp network{{1, 1}, Activation::kIdentity};
  double epsilon = 0.3;
  core::Json to_json() const;
  static MlpQPolicy from_json(const core::Json& body, const std::string& source);
};

/// The MLP's layout and parameters as JSON ({"layout": ..., "layers": [...]}), and back.
core::Json mlp_to_json(const Mlp& network);
Mlp mlp_from_json(const core::Json& json, const std::string& context);

}  // namespace coral::policy
