#include "web/platform_view.h"

#include <map>

namespace coral::web {

nlohmann::json platform_view(platform::Platform& platform) {
  std::map<std::string, nlohmann::json> containers;
  for (const auto& agent : platform.search_agents()) {
    auto& c = containers[agent.container];
    if (c.is_null()) c = {{"name", agent.container}, {"agents", nlohmann::json::array()}};
    c["agents"].push_back({{"name", agent.name.name}, {"state", platform::to_string(agent.state)}});
  }
  nlohmann::json container_list = nlohmann::json::array();
  for (auto& [name, c] : containers) container_list.push_back(std::move(c));

  platform::SearchConstraints constraints;
  constraints.max_results = 1000;
  nlohmann::json df = nlohmann::json::array();
  for (const auto& entry : platform.df().search({}, constraints)) {
    nlohmann::json services = nlohmann::json::array();
    for (const auto& service : entry.services) {
      services.push_back({{"name", service.name}, {"type", service.type}});
    }
    df.push_back({{"agent", entry.name.name}, {"services", std::move(services)}});
  }
  return {{"name", platform.name()},
          {"messages_routed", platform.messages_routed()},
          {"containers", std::move(container_list)},
          {"df", std::move(df)}};
}

}  // namespace coral::web
