#include "envs/mpe/scenario.h"

#include "core/error.h"

namespace coral::envs::mpe {

int Scenario::observation_offset(int i) const {
  int offset = 0;
  for (int k = 0; k < i; ++k) offset += observation_size(k);
  return offset;
}

int Scenario::observation_size() const {
  const int size = observation_size(0);
  for (int i = 1; i < agents(); ++i) {
    if (observation_size(i) != size)
      throw core::Error(name() + ": its agents observe different numbers (" + agent_name(0) + " " +
                            std::to_string(size) + ", " + agent_name(i) + " " +
                            std::to_string(observation_size(i)) + ")",
                        "read each agent's size (observation_size(agent))");
  }
  return size;
}

std::string role(const std::string& agent_name) {
  return agent_name.substr(0, agent_name.rfind('_'));
}

bool adversary_role(const std::string& role) {
  return role == "adversary" || role == "leadadversary" || role == "eve";
}

}  // namespace coral::envs::mpe
