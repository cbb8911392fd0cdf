#include "robots/agents/broker_agent.h"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "platform/agent_management.h"
#include "platform/df_client.h"
#include "platform/platform.h"
#include "platform/protocols/request_initiator.h"
#include "robots/agents/mission_content.h"

namespace coral::robots::agents {

BrokerAgent::BrokerAgent(BrokerConfig config,
                         std::function<void(const MissionOutcome&)> on_finished)
    : config_(std::move(config)), on_finished_(std::move(on_finished)) {
  if (config_.robots < 1) throw core::Error("broker: the mission needs at least one robot");
  if (config_.tasks.empty()) throw core::Error("broker: the mission has no task");
}

void register_broker_service(platform::Agent& agent) {
  platform::DfAgentDescription description;
  description.name = agent.aid();
  platform::ServiceDescription service;
  service.name = agent.local_name();
  service.type = kBrokerService;
  service.ontologies = {kArenaOntology};
  description.services.push_back(service);
  agent.send(platform::df_register_request(agent.platform().df_aid(), description));
}

void BrokerAgent::setup() {
  register_broker_service(*this);

  // Search until enough robots are registered.
  struct Search : platform::TickerBehaviour {
    BrokerAgent& broker;
    Search(BrokerAgent& b, std::chrono::milliseconds period) : TickerBehaviour(period), broker(b) {}
    void on_start() override {
      TickerBehaviour::on_start();
      on_tick();  // the first search at once
    }
    void on_tick() override {
      if (!broker.searching_) return stop();
      auto request = platform::df_search_request(broker.platform().df_aid(), kRobotService);
      request.conversation_id = broker.search_conversation_ = broker.new_conversation_id();
      broker.send(std::move(request));
    }
  };
  add_behaviour(std::make_unique<Search>(*this, config_.search_period));

  const auto df = platform().df_aid();
  add_behaviour(std::make_unique<platform::LambdaCyclic>([this, df](platform::Behaviour& b) {
    auto m = receive(acl::MessageTemplate::match_sender(df));
    if (!m) return b.block();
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
  if (static_cast<int>(found.size()) < config_.robots) return;  // search again at the next tick
  found.resize(static_cast<std::size_t>(config_.robots));
  robots_ = found;
  searching_ = false;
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
    h.refuse = fail("refuse");
    h.not_understood = fail("not-understood");
    h.failure = fail("failure");
    h.timeout = [this, name, task] {
      finish(false, name + " did not answer the " + task + " request in time");
    };
    h.inform = [this, index](const acl::AclMessage&) {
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
  MissionOutcome outcome{success, detail, {}};
  for (const auto& r : robots_) outcome.robots.push_back(r.name);
  if (on_finished_) on_finished_(outcome);
}

}  // namespace coral::robots::agents
