#pragma once
/// \file
/// The broker agent of SPEC §6.1: it registers with the DF as service type `broker`, searches
/// the DF (over ACL, every search period) for services of type `robot` until it has found as
/// many as the mission needs, then runs the mission's tasks in order — for each task one FIPA
/// request (protocol fipa-request, content `navigate`, see mission_content.h) to each robot —
/// and moves to the next task once every robot has informed. A refuse, not-understood,
/// failure or missed deadline ends the mission as failed.
///
/// With a remote DF (issue 29) the broker registers in another platform's directory — a JADE
/// platform's df over the HTTP MTP — and finds its robots there: the thesis' JADE robot agents,
/// which agree to any request and inform "Job is done!", or coral robots registered there. It
/// stays registered while the mission runs (platform::RemoteDfRegistration) and deregisters
/// before it reports the end.

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "platform/agent.h"
#include "platform/remote_df.h"

namespace coral::robots::agents {

/// Settings of the broker.
struct BrokerConfig {
  int robots = 2;                                              ///< robot agents the mission needs
  std::vector<std::string> tasks = {"landmarks", "stations"};  ///< run in this order
  std::chrono::milliseconds search_period{100};                ///< between two DF searches
  std::chrono::milliseconds answer_deadline{30000};            ///< reply-by of each request
  /// The mission fails when the DF has not held enough robots by then; 0: search until it does.
  std::chrono::milliseconds search_deadline{0};
  /// The DF to register in and search: unset, this platform's own; else another platform's, with
  /// an address that reaches it (e.g. df@jadeplat, http://host:7778/acc).
  std::optional<acl::AgentId> remote_df;
  /// The robots' search's max-depth: ≥ 1 also finds those of the DFs federated with that DF.
  int search_depth = 0;
  /// One line per step, for a timeline: the robots found, each robot's answer with its task
  /// ("landmarks: robot1@jadeplat agree"), the remote DF's registration events.
  std::function<void(const std::string&)> on_event;
};

/// How the mission ended.
struct MissionOutcome {
  bool success = false;
  std::string detail;               ///< what went wrong, or "every task done"
  std::vector<std::string> robots;  ///< the robot agents used (full names)
};

/// Registers `agent` as the `broker` service of the mission's ontology: with this platform's DF,
/// or, given `remote_df`, with that one, kept by a RemoteDfRegistration the agent runs, which is
/// returned (nullptr for this platform's DF) so that the broker can deregister() at its end;
/// `on_event` gets its lines, `on_left` is called once it has ended. Call it on the agent's
/// thread (its setup()).
platform::RemoteDfRegistration* register_broker(platform::Agent& agent,
                                                const std::optional<acl::AgentId>& remote_df,
                                                std::function<void(const std::string&)> on_event,
                                                std::function<void()> on_left);

/// The timeline's line for the robots a broker found in `df`: "found 2 robots in df@P: a, b".
std::string found_robots_line(const std::vector<acl::AgentId>& robots, const std::string& df);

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
  void event(const std::string& line) const;
  acl::AgentId df() const;

  BrokerConfig config_;
  std::function<void(const MissionOutcome&)> on_finished_;
  std::vector<acl::AgentId> robots_;
  std::size_t found_ = 0;  ///< robots in the last search result
  MissionOutcome outcome_;
  std::size_t task_ = 0;
  int informed_ = 0;
  bool searching_ = true, finished_ = false;
  std::string search_conversation_;
  platform::RemoteDfRegistration* registration_ = nullptr;  ///< with a remote DF, until it ends
};

}  // namespace coral::robots::agents
