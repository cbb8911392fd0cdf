#include "robots/agents/broker_agent.h"

#include <algorithm>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "platform/agent_management.h"
#include "platform/df_client.h"
#include "platform/platform.h"
#include "platform/protocols/request_initiator.h"
#include "robots/agents/mission_content.h"

namespace coral::robots::agents {

namespace {
/// Between the broker's name and the tick in the conversation ids of its DF searches.
constexpr const char* kSearchInfix = "-search-";
}  // namespace

BrokerAgent::BrokerAgent(BrokerConfig config,
                         std::function<void(const MissionOutcome&)> on_finished)
    : config_(std::move(config)), on_finished_(std::move(on_finished)) {
  if (config_.robots < 1) throw core::Error("broker: the mission needs at least one robot");
  if (config_.tasks.empty()) throw core::Error("broker: the mission has no task");
}

namespace {
platform::DfAgentDescription broker_description(const platform::Agent& agent) {
  platform::DfAgentDescription description;
  description.name = agent.aid();
  platform::ServiceDescription service;
  service.name = agent.local_name();
  service.type = kBrokerService;
  service.ontologies = {kArenaOntology};
  description.services.push_back(service);
  return description;
}
}  // namespace

platform::RemoteDfRegistration* register_broker(platform::Agent& agent,
                                                const std::optional<acl::AgentId>& remote_df,
                                                std::function<void(const std::string&)> on_event,
                                                std::function<void()> on_left) {
  if (!remote_df) {
    agent.send(platform::df_register_request(agent.platform().df_aid(), broker_description(agent)));
    return nullptr;
  }
  platform::RemoteDfOptions options;
  options.df = *remote_df;
  options.description = broker_description(agent);
  options.description.name = {};  // the agent's AID with its platform's addresses
  return static_cast<platform::RemoteDfRegistration*>(
      agent.add_behaviour(std::make_unique<platform::RemoteDfRegistration>(
          options, std::move(on_event), std::move(on_left))));
}

std::string found_robots_line(const std::vector<acl::AgentId>& robots, const std::string& df) {
  std::string names;
  for (const auto& r : robots) names += (names.empty() ? "" : ", ") + r.name;
  return "found " + std::to_string(robots.size()) + " robots in " + df + ": " + names;
}

acl::AgentId BrokerAgent::df() const {
  return config_.remote_df ? *config_.remote_df : platform().df_aid();
}

void BrokerAgent::event(const std::string& line) const {
  if (config_.on_event) config_.on_event(line);
}

void BrokerAgent::setup() {
  registration_ = register_broker(
      *this, config_.remote_df, [this](const std::string& line) { event(line); },
      [this] {
        registration_ = nullptr;
        if (finished_ && on_finished_) on_finished_(outcome_);
      });

  // Search until enough robots are registered.
  struct Search : platform::TickerBehaviour {
    BrokerAgent& broker;
    Search(BrokerAgent& b, std::chrono::milliseconds period) : TickerBehaviour(period), broker(b) {}
    platform::Clock::time_point deadline{};
    void on_start() override {
      TickerBehaviour::on_start();
      const auto limit = broker.config_.search_deadline;
      deadline = limit.count() > 0 ? now() + limit : platform::Clock::time_point::max();
      on_tick();  // the first search at once
    }
    void on_tick() override {
      if (!broker.searching_) return stop();
      if (now() >= deadline) {
        broker.finish(false, fmt::format("found {} of {} robots in {} within {:g} s", broker.found_,
                                         broker.config_.robots, broker.df().name,
                                         broker.config_.search_deadline.count() / 1000.0));
        return stop();
      }
      auto request =
          platform::df_search_request(broker.df(), kRobotService, broker.config_.search_depth);
      request.conversation_id = broker.search_conversation_ =
          broker.local_name() + kSearchInfix + std::to_string(tick_count());
      broker.send(std::move(request));
    }
  };
  add_behaviour(std::make_unique<Search>(*this, config_.search_period));

  // The DF's answers but the remote registration's, and this platform's failures to deliver a
  // search (an unreachable remote DF: the registration says so once).
  const std::string searches = local_name() + kSearchInfix;
  const auto from_df = (acl::MessageTemplate::match_sender(df()) &&
                        !platform::RemoteDfRegistration::answers_for(aid())) ||
                       acl::MessageTemplate::match_custom([searches](const acl::AclMessage& m) {
                         return m.conversation_id.starts_with(searches);
                       });
  add_behaviour(std::make_unique<platform::LambdaCyclic>([this, from_df](platform::Behaviour& b) {
    auto m = receive(from_df);
    if (!m) return b.block();
    if (!m->sender || m->sender->name != df().name) return;  // undelivered search
    if (m->performative != acl::Performative::kInform) {
      spdlog::error("{}: the DF answered {}: {}", local_name(), acl::to_string(m->performative),
                    m->content);
      return;
    }
    if (searching_ && m->conversation_id == search_conversation_) search_result(*m);
  }));
}

void BrokerAgent::search_result(const acl::AclMessage& inform) {
  auto sorted = sorted_search_result(local_name(), inform);
  if (!sorted) return;
  std::vector<acl::AgentId>& found = *sorted;
  found_ = found.size();
  if (static_cast<int>(found.size()) < config_.robots) return;  // search again at the next tick
  found.resize(static_cast<std::size_t>(config_.robots));
  robots_ = found;
  searching_ = false;
  event(found_robots_line(robots_, df().name));
  start_task(0);
}

void BrokerAgent::start_task(std::size_t index) {
  task_ = index;
  informed_ = 0;
  const std::string task = config_.tasks[index];
  for (const auto& robot : robots_) {
    acl::AclMessage request(acl::Performative::kRequest);
    request.receivers = {robot};
    request.language = platform::kSlLanguage;
    request.ontology = kArenaOntology;
    request.content = navigate_content(robot, task);
    request.reply_by = acl::DateTime::relative(config_.answer_deadline);
    platform::RequestInitiator::Handlers h;
    const std::string name = robot.name;
    auto fail = [this, name, task](const char* what) {
      return [this, name, task, what](const acl::AclMessage& m) {
        finish(false, name + " answered " + what + " to task " + task + ": " + m.content);
      };
    };
    auto answered = [this, name, task](const char* what) {
      return [this, name, task, what](const acl::AclMessage& m) {
        event(task + ": " + name + " " + what + (m.content.empty() ? "" : " " + m.content));
      };
    };
    h.agree = answered("agree");
    h.refuse = fail("refuse");
    h.not_understood = fail("not-understood");
    h.failure = fail("failure");
    h.timeout = [this, name, task] {
      finish(false, name + " did not answer the " + task + " request in time");
    };
    h.inform = [this, index, inform = answered("inform")](const acl::AclMessage& m) {
      inform(m);
      if (finished_ || index != task_) return;
      if (++informed_ < static_cast<int>(robots_.size())) return;
      if (task_ + 1 < config_.tasks.size()) {
        start_task(task_ + 1);
      } else {
        finish(true, "every task done");
      }
    };
    add_behaviour(std::make_unique<platform::RequestInitiator>(std::move(request), std::move(h)));
  }
}

void BrokerAgent::finish(bool success, const std::string& detail) {
  if (finished_) return;
  finished_ = true;
  searching_ = false;
  outcome_ = MissionOutcome{success, detail, {}};
  for (const auto& r : robots_) outcome_.robots.push_back(r.name);
  // With a remote DF the end is reported once the broker has left its directory.
  if (registration_) return registration_->deregister();
  if (on_finished_) on_finished_(outcome_);
}

}  // namespace coral::robots::agents
