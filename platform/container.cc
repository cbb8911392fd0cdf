#include "platform/container.h"

#include "core/error.h"
#include "platform/platform.h"

namespace coral::platform {

Container::Container(Platform& platform, std::string name, SchedulerOptions options)
    : platform_(platform), name_(std::move(name)), scheduler_(options, platform.shared_clock()) {}

Container::~Container() {
  scheduler_.stop();
  std::unordered_map<std::string, std::shared_ptr<Agent>> left;
  {
    std::lock_guard lock(mutex_);
    left.swap(agents_);
  }
  for (auto& [name, agent] : left) platform_.unregister_agent(*agent);
}

std::shared_ptr<Agent> Container::start_agent(const std::string& local_name,
                                              std::shared_ptr<Agent> agent) {
  core::require(agent != nullptr, "start_agent was given no agent");
  core::require(
      !local_name.empty() && local_name.find_first_of(" \t\r\n()\"@") == std::string::npos,
      "agent name \"" + local_name + "\" is not valid",
      "use letters, digits, '-', '_' or '.', without '@'");
  acl::AgentId aid = platform_.make_aid(local_name);
  agent->bind(&platform_, this, &scheduler_, aid);
  platform_.register_agent(agent);  // Throws if the name is taken.
  {
    std::lock_guard lock(mutex_);
    agents_[aid.name] = agent;
  }
  agent->wake();
  return agent;
}

void Container::agent_deleted(Agent& agent) {
  platform_.unregister_agent(agent);
  std::shared_ptr<Agent> keep;  // Destroyed outside the lock.
  {
    std::lock_guard lock(mutex_);
    auto it = agents_.find(agent.aid().name);
    if (it != agents_.end()) {
      keep = std::move(it->second);
      agents_.erase(it);
    }
    if (agents_.empty()) empty_cv_.notify_all();
  }
}

std::vector<std::shared_ptr<Agent>> Container::agents() const {
  std::lock_guard lock(mutex_);
  std::vector<std::shared_ptr<Agent>> result;
  result.reserve(agents_.size());
  for (const auto& [name, agent] : agents_) result.push_back(agent);
  return result;
}

size_t Container::agent_count() const {
  std::lock_guard lock(mutex_);
  return agents_.size();
}

bool Container::shutdown(std::chrono::milliseconds timeout) {
  for (auto& agent : agents()) agent->do_delete();
  std::unique_lock lock(mutex_);
  return empty_cv_.wait_for(lock, timeout, [&] { return agents_.empty(); });
}

}  // namespace coral::platform
