#pragma once
/// \file
/// The fleet's broker (issue 16): it registers with the DF as a `broker`, subscribes to the
/// AMS's dead agents (ams_agent.h), searches the DF for `robot`s until it has found as many as
/// the fleet has (or, after search_limit, at least as many as there are goals), then allocates
/// the task's goals by Contract Net (FIPA SC00029; contents in fleet_content.h):
///
///  1. a round sends one `cfp` with the goals still to allocate to every robot alive that has
///     not failed, reply-by the proposal deadline;
///  2. robots `propose` their cost of every goal or `refuse` (busy, no fix); a robot that has
///     not answered by the deadline (platform clock), or dies meanwhile, is left out;
///  3. the broker solves the assignment of goals to proposers that minimizes the total cost
///     (core/assignment.h, Hungarian, O(n²m)) and sends `accept-proposal` with its goal to each
///     robot chosen and `reject-proposal` to the other proposers;
///  4. a robot `inform`s when it holds its goal. A goal whose robot answers `failure` or dies
///     before it informs (the AMS's inform) goes back to the pool, and a new round offers it to
///     the robots left; goals reached stay reached. A `failure` goal-blocked (another robot, a
///     dead one say, stands on the goal) ends the mission as failed, naming the goal.
///
/// The mission succeeds when every goal was reached; it fails when a goal cannot be allocated
/// (after a round, goals are left and no free robot remains alive) or results take longer than
/// the result deadline. One round at a time; goals returned meanwhile wait for the next.

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/assignment.h"
#include "platform/agent.h"
#include "robots/agents/broker_agent.h"
#include "robots/agents/fleet_content.h"

namespace coral::robots::agents {

/// One allocation round, as it ended (for the timeline, the dashboard and tests).
struct AllocationRound {
  int round = 0;
  std::vector<int> goals;  ///< the goals offered
  struct Award {
    std::string robot;  ///< local name
    int goal = 0;
    double cost = 0;
  };
  std::vector<Award> awards;
  std::vector<std::string> proposed, refused, silent;  ///< robots by their answer
  double total_cost = 0;
  double seconds = 0;     ///< simulated time from the cfp to the acceptances
  double started_at = 0;  ///< when the cfp went out (the platform clock, seconds)
};

/// Settings of the fleet broker.
struct FleetBrokerConfig {
  std::vector<FleetGoal> goals;
  int robots = 1;  ///< robots the fleet has (the DF search waits for them)
  std::chrono::milliseconds search_period{100};
  /// After this long, the broker starts with the robots found if they are at least the goals.
  std::chrono::milliseconds search_limit{10000};
  /// Fewer robots than goals registered after this long: the mission fails, naming how many.
  std::chrono::milliseconds search_deadline{60000};
  std::chrono::milliseconds proposal_deadline{5000};  ///< reply-by of a cfp
  std::chrono::milliseconds result_deadline{300000};  ///< every goal reached by then
  /// Rounds in a row that award nothing (every free robot refused) before the mission fails;
  /// each waits proposal_deadline after the one before.
  int max_empty_rounds = 5;
  /// Called on the broker's thread when a round has sent its acceptances.
  std::function<void(const AllocationRound&)> on_round;
  /// The DF to register in and search, as BrokerConfig::remote_df: another platform's (its
  /// robots JADE ContractNetResponders or coral robots registered there), or unset, this one's.
  std::optional<acl::AgentId> remote_df;
  /// The robots' search's max-depth: ≥ 1 also finds those of the DFs federated with that DF.
  int search_depth = 0;
  /// The robots found, and the remote DF's registration events: one line each.
  std::function<void(const std::string&)> on_event;
};

/// The fleet broker agent.
class FleetBrokerAgent : public platform::Agent {
 public:
  /// `on_finished` is called once, on the broker's thread, when the mission ends.
  FleetBrokerAgent(FleetBrokerConfig config,
                   std::function<void(const MissionOutcome&)> on_finished);

 protected:
  void setup() override;

 private:
  void search_result(const acl::AclMessage& inform);
  void start_round();
  void round_step(platform::Behaviour& behaviour);
  void close_round();
  void handle(const acl::AclMessage& m);
  void robot_died(const std::string& name);
  void goal_returned(int goal, const std::string& why);
  void finish(bool success, const std::string& detail);
  const FleetGoal& goal(int id) const;
  acl::AgentId df() const;

  FleetBrokerConfig config_;
  std::function<void(const MissionOutcome&)> on_finished_;
  std::vector<acl::AgentId> robots_;
  std::set<std::string> dead_, failed_;
  std::set<int> pending_;                // goals to allocate
  std::map<int, std::string> carrying_;  // goal → robot driving to it
  std::set<int> reached_;                // goals held
  std::map<std::string, int> assigned_;  // robot → goal it drives to
  std::set<std::string> holding_;        // robots that reached their goal
  bool searching_ = true, finished_ = false, subscribed_ = false;
  std::string search_conversation_, subscription_conversation_;
  platform::Clock::time_point search_started_, next_search_, results_deadline_, next_round_;
  platform::Behaviour* timer_ = nullptr;
  platform::RemoteDfRegistration* registration_ = nullptr;  ///< with a remote DF, until it ends
  MissionOutcome outcome_;
  int empty_rounds_ = 0, found_ = 0;
  // The open round.
  struct Round {
    AllocationRound record;
    std::string conversation;
    std::vector<int> goals;
    std::map<std::string, std::optional<acl::AclMessage>> answers;  // robot → its answer
    platform::Clock::time_point started, deadline;
  };
  std::optional<Round> round_;
  int rounds_ = 0;
  core::AssignmentSolver solver_;
  std::vector<double> costs_;
};

}  // namespace coral::robots::agents
