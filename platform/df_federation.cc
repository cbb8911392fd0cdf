#include "platform/df_federation.h"

#include <algorithm>
#include <atomic>

#include <spdlog/spdlog.h>

#include "platform/agent.h"
#include "platform/ams_agent.h"
#include "platform/df_client.h"
#include "platform/platform.h"

namespace coral::platform {

namespace {
constexpr const char* kConversationPrefix = "df-federation-";

std::string next_conversation() {
  static std::atomic<std::uint64_t> counter{0};
  return kConversationPrefix + std::to_string(++counter);
}
}  // namespace

DfAgentDescription df_description(const acl::AgentId& df) {
  DfAgentDescription d;
  d.name = df;
  ServiceDescription service;
  service.name = df.name;
  service.type = kDfServiceType;
  d.services = {service};
  return d;
}

std::unique_ptr<RemoteDfRegistration> federate(Platform& platform, const acl::AgentId& remote,
                                               std::function<void(const std::string&)> on_event,
                                               std::function<void()> on_finished) {
  try {
    platform.df().register_agent(df_description(remote));
  } catch (const DfError& e) {  // the same DF federated twice
    if (on_event) on_event(e.what());
  }
  RemoteDfOptions options;
  options.df = remote;
  options.description = df_description(platform.df_aid());
  options.description.name = {};  // the DF's AID with this platform's addresses
  return std::make_unique<RemoteDfRegistration>(options, std::move(on_event),
                                                std::move(on_finished));
}

std::vector<acl::AgentId> federated_dfs(DfDirectory& directory, const std::string& self) {
  std::vector<acl::AgentId> out;
  for (const auto& d : directory.search({}, SearchConstraints{std::nullopt, -1, {}})) {
    if (d.services.empty() || d.services.front().type != kDfServiceType) continue;
    if (d.name.name != self) out.push_back(d.name);
  }
  return out;
}

FederatedSearch::FederatedSearch(Search search, std::vector<acl::AgentId> dfs,
                                 Clock::duration timeout,
                                 std::shared_ptr<std::set<std::string>> open)
    : search_(std::move(search)), dfs_(std::move(dfs)), timeout_(timeout), open_(std::move(open)) {
  for (const auto& d : search_.results) names_.insert(d.name.name);
}

void FederatedSearch::start() {
  started_ = true;
  deadline_ = now() + timeout_;
  for (const auto& df : dfs_) {
    acl::AclMessage request = df_search_request(df, search_.tpl, search_.forwarded);
    request.conversation_id = request.reply_with = next_conversation();
    request.reply_by =
        acl::DateTime::relative(std::chrono::duration_cast<std::chrono::milliseconds>(timeout_));
    waiting_.insert(request.conversation_id);
    open_->insert(request.conversation_id);
    agent().send(std::move(request));
  }
}

void FederatedSearch::take(const acl::AclMessage& answer) {
  if (answer.performative == acl::Performative::kAgree) return;  // the result follows
  waiting_.erase(answer.conversation_id);
  open_->erase(answer.conversation_id);
  if (answer.performative != acl::Performative::kInform) return;  // a loop, or unreachable
  try {
    for (auto& d : df_search_result(answer)) {
      if (search_.max_results >= 0 &&
          static_cast<int>(search_.results.size()) >= search_.max_results)
        break;
      if (names_.insert(d.name.name).second) search_.results.push_back(std::move(d));
    }
  } catch (const std::exception& e) {
    spdlog::warn("{}: unreadable answer of {} to a federated search: {}", agent().local_name(),
                 answer.sender ? answer.sender->name : "?", e.what());
  }
}

void FederatedSearch::reply() {
  finished_ = true;
  for (const auto& c : waiting_) open_->erase(c);  // a late answer goes to the DF's own loop
  reply_management(agent(), search_.request, acl::Performative::kInform,
                   result_content(search_.action, to_sl(search_.results)));
}

void FederatedSearch::action() {
  if (finished_) return;
  if (!started_) start();
  const auto mine = acl::MessageTemplate::match_custom(
      [this](const acl::AclMessage& m) { return waiting_.count(m.conversation_id) > 0; },
      "this federated search");
  while (!waiting_.empty()) {
    auto answer = agent().receive(mine);
    if (!answer) break;
    take(*answer);
  }
  if (waiting_.empty() || now() >= deadline_) return reply();
  block_until(deadline_);
}

}  // namespace coral::platform
