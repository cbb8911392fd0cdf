#pragma once
/// \file
/// A container: a named group of agents run by one scheduler (its own thread pool). The main
/// container of a platform also hosts the AMS and the DF. Agents in any container address each
/// other the same way.

#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "platform/agent.h"
#include "platform/scheduler.h"

namespace coral::platform {

class Platform;

/// The name of the main container (AMS and DF), as in JADE.
inline constexpr const char* kMainContainerName = "Main-Container";

/// A group of agents with its own scheduler.
class Container {
 public:
  Container(Platform& platform, std::string name, SchedulerOptions options);
  /// Stops the scheduler; agents left are dropped without take_down().
  ~Container();
  Container(const Container&) = delete;
  Container& operator=(const Container&) = delete;

  /// The container's name.
  const std::string& name() const { return name_; }
  /// The platform it belongs to.
  Platform& platform() const { return platform_; }

  /// Starts `agent` under `local_name` (unique on the platform, else core::Error); setup()
  /// runs soon on a worker. Returns the agent.
  std::shared_ptr<Agent> start_agent(const std::string& local_name, std::shared_ptr<Agent> agent);
  /// Constructs an A from `args` and starts it; returns it typed.
  template <class A, class... Args>
  std::shared_ptr<A> create_agent(const std::string& local_name, Args&&... args) {
    static_assert(std::is_base_of_v<Agent, A>, "agents derive from coral::platform::Agent");
    auto agent = std::make_shared<A>(std::forward<Args>(args)...);
    start_agent(local_name, agent);
    return agent;
  }
  /// Agents now in this container.
  std::vector<std::shared_ptr<Agent>> agents() const;
  /// Number of agents now in this container.
  size_t agent_count() const;
  /// Deletes every agent and waits (up to `timeout`) until they are gone; true if all went.
  bool shutdown(std::chrono::milliseconds timeout = std::chrono::seconds(10));
  /// The scheduler.
  Scheduler& scheduler() { return scheduler_; }

 private:
  friend class Agent;
  void agent_deleted(Agent& agent);

  Platform& platform_;
  std::string name_;
  mutable std::mutex mutex_;
  std::condition_variable empty_cv_;
  std::unordered_map<std::string, std::shared_ptr<Agent>> agents_;
  Scheduler scheduler_;
};

}  // namespace coral::platform
