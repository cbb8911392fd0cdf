#pragma once
/// \file
/// The broker agent of SPEC §6.1: it registers with the DF as service type `broker`, searches
/// the DF (over ACL, every search period) for services of type `robot` until it has found as
/// many as the mission needs, then runs the mission's tasks in order — for each task one FIPA
/// request (protocol fipa-request, content `navigate`, see mission_content.h) to each robot —
/// and moves to the next task once every robot has informed. A refuse, not-understood,
/// failure or missed deadline ends the mission as failed.

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "platform/agent.h"

namespace coral::robots::agents {

/// Settings of the broker.
struct BrokerConfig {
  int robots = 2;                                              ///< robot agents the mission needs
  std::vector<std::string> tasks = {"landmarks", "stations"};  ///< run in this order
  std::chrono::milliseconds search_period{100};                ///< between two DF searches
  std::chrono::milliseconds answer_deadline{30000};            ///< reply-by of each request
};

/// How the mission ended.
struct MissionOutcome {
  bool success = false;
  std::string detail;               ///< what went wrong, or "every task done"
  std::vector<std::string> robots;  ///< the robot agents used (full names)
};

/// Registers `agent` with the DF as the `broker` service of the mission's ontology.
void register_broker_service(platform::Agent& agent);

/// The broker agent.
class BrokerAgent : public platform::Agent {
 public:
  /// `on_finished` is called once, on the broker's thread, when the mission ends.
  BrokerAgent(BrokerConfig config, std::function<void(const MissionOutcome&)> on_finished);

 protected:
  void setup() override;

 private:
  void search_result(const acl::AclMessage& inform);
  void start_task(std::size_t index);
  void finish(bool success, const std::string& detail);

  BrokerConfig config_;
  std::function<void(const MissionOutcome&)> on_finished_;
  std::vector<acl::AgentId> robots_;
  std::size_t task_ = 0;
  int informed_ = 0;
  bool searching_ = true, finished_ = false;
  std::string search_conversation_;
};

}  // namespace coral::robots::agents
