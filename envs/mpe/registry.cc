#include "envs/mpe/registry.h"

#include "core/error.h"
#include "envs/mpe/collect_treasure.h"
#include "envs/mpe/options.h"
#include "envs/mpe/simple.h"
#include "envs/mpe/simple_adversary.h"
#include "envs/mpe/simple_crypto.h"
#include "envs/mpe/simple_formation.h"
#include "envs/mpe/simple_line.h"
#include "envs/mpe/simple_push.h"
#include "envs/mpe/simple_reference.h"
#include "envs/mpe/simple_speaker_listener.h"
#include "envs/mpe/simple_spread.h"
#include "envs/mpe/simple_tag.h"
#include "envs/mpe/simple_world_comm.h"

namespace coral::envs::mpe {

namespace {

struct Entry {
  const char* name;
  std::shared_ptr<const Scenario> (*make)(Options&);
};

constexpr Entry kScenarios[] = {
    {"simple_v3", make_simple},
    {"simple_adversary_v3", make_simple_adversary},
    {"simple_crypto_v3", make_simple_crypto},
    {"simple_push_v3", make_simple_push},
    {"simple_reference_v3", make_simple_reference},
    {"simple_speaker_listener_v4", make_simple_speaker_listener},
    {"simple_spread_v3", make_simple_spread},
    {"simple_tag_v3", make_simple_tag},
    {"simple_world_comm_v3", make_simple_world_comm},
    {"collect_treasure_v1", make_collect_treasure},
    {"simple_formation_v1", make_simple_formation},
    {"simple_line_v1", make_simple_line},
};

// "simple_tag" for "simple_tag_v3".
bool names(const std::string& asked, const std::string& full) {
  return asked == full || asked == full.substr(0, full.rfind("_v"));
}

}  // namespace

std::vector<std::string> scenario_names() {
  std::vector<std::string> out;
  for (const auto& entry : kScenarios) out.push_back(entry.name);
  return out;
}

std::shared_ptr<const Scenario> make_scenario(const std::string& name, const core::Json& options,
                                              const std::string& where) {
  for (const auto& entry : kScenarios) {
    if (!names(name, entry.name)) continue;
    Options read(options, entry.name, where);
    auto scenario = entry.make(read);
    read.finish();
    return scenario;
  }
  std::string known;
  for (const auto& entry : kScenarios)
    known += (known.empty() ? "" : ", ") + std::string(entry.name);
  throw core::Error("mpe: no scenario \"" + name + "\"", "MPE2's scenarios: " + known);
}

}  // namespace coral::envs::mpe
