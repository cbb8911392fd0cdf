#include "robots/agents/fleet_broker_agent.h"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "core/error.h"
#include "platform/agent_management.h"
#include "platform/ams_agent.h"
#include "platform/df_client.h"
#include "platform/platform.h"
#include "platform/protocols/contract_net.h"
#include "platform/protocols/request_responder.h"
#include "robots/agents/mission_content.h"

namespace coral::robots::agents {

using acl::AclMessage;
using acl::Performative;

FleetBrokerAgent::FleetBrokerAgent(FleetBrokerConfig config,
                                   std::function<void(const MissionOutcome&)> on_finished)
    : config_(std::move(config)), on_finished_(std::move(on_finished)) {
  if (config_.goals.empty()) throw core::Error("fleet broker: the task has no goal");
  if (config_.robots < 1) throw core::Error("fleet broker: the fleet needs at least one robot");
  std::set<int> ids;
  for (const auto& g : config_.goals) {
    if (!ids.insert(g.id).second)
      throw core::Error("fleet broker: goal id " + std::to_string(g.id) + " appears twice");
    pending_.insert(g.id);
  }
}

const FleetGoal& FleetBrokerAgent::goal(int id) const {
  for (const auto& g : config_.goals)
    if (g.id == id) return g;
  throw core::Error("fleet broker: no goal " + std::to_string(id));
}

acl::AgentId FleetBrokerAgent::df() const {
  return config_.remote_df ? *config_.remote_df : platform().df_aid();
}

void FleetBrokerAgent::setup() {
  registration_ = register_broker(
      *this, config_.remote_df,
      [this](const std::string& line) {
        if (config_.on_event) config_.on_event(line);
      },
      [this] {
        registration_ = nullptr;
        if (finished_ && on_finished_) on_finished_(outcome_);
      });
  AclMessage subscribe(Performative::kSubscribe);
  subscribe.receivers = {platform().ams_aid()};
  subscribe.protocol = "fipa-subscribe";
  subscribe.language = platform::kSlLanguage;
  subscribe.content = platform::dead_agent_subscription_content();
  subscribe.conversation_id = subscription_conversation_ = new_conversation_id();
  send(std::move(subscribe));

  search_started_ = clock().now();
  // Every message but the remote registration's answers.
  const auto mine = !platform::RemoteDfRegistration::answers_for(aid());
  add_behaviour(std::make_unique<platform::LambdaCyclic>([this, mine](platform::Behaviour& b) {
    auto m = receive(mine);
    if (!m) return b.block();
    if (!finished_) handle(*m);
  }));
  // The DF searches, the round's proposal deadline, the pause before a round that follows an
  // empty one, and the results' deadline: all on the platform clock.
  timer_ = add_behaviour(std::make_unique<platform::LambdaCyclic>([this](platform::Behaviour& b) {
    if (finished_) return b.block();
    const auto now = clock().now();
    if (searching_) {
      if (now - search_started_ >= config_.search_deadline)
        return finish(false, "only " + std::to_string(found_) +
                                 " robots registered with the DF within " +
                                 std::to_string(config_.search_deadline.count() / 1000) +
                                 " s, for " + std::to_string(config_.goals.size()) + " goals");
      if (now >= next_search_) {
        auto request = platform::df_search_request(df(), kRobotService, config_.search_depth);
        request.conversation_id = search_conversation_ = new_conversation_id();
        send(std::move(request));
        next_search_ = now + config_.search_period;
      }
      return b.block_until(std::min(next_search_, search_started_ + config_.search_deadline));
    }
    if (now >= results_deadline_)
      return finish(false, "the goals were not all reached within the result deadline");
    if (round_ && now >= round_->deadline) close_round();
    if (!round_ && !pending_.empty() && now >= next_round_) start_round();
    if (finished_) return b.block();
    auto next = results_deadline_;
    if (round_) next = std::min(next, round_->deadline);
    if (!round_ && !pending_.empty()) next = std::min(next, next_round_);
    b.block_until(next);
  }));
}

void FleetBrokerAgent::handle(const AclMessage& m) {
  const std::string from = m.sender ? m.sender->name : "";
  if (m.sender && m.sender->name == df().name) {
    if (m.performative != Performative::kInform) {
      spdlog::error("{}: the DF answered {}: {}", local_name(), acl::to_string(m.performative),
                    m.content);
    } else if (searching_ && !search_conversation_.empty() &&
               m.conversation_id == search_conversation_) {
      search_result(m);
    }
    return;
  }
  if (m.conversation_id == subscription_conversation_) {
    if (m.performative == Performative::kInform) {
      try {
        robot_died(platform::dead_agent_from_inform(m).name);
      } catch (const std::exception& e) {
        spdlog::error("{}: unreadable dead-agent inform: {}", local_name(), e.what());
      }
    } else if (m.performative != Performative::kAgree) {
      spdlog::error("{}: the AMS answered the dead-agent subscription with {}: {}", local_name(),
                    acl::to_string(m.performative), m.content);
    }
    return;
  }
  if (round_ && m.conversation_id == round_->conversation) {
    // An answer to the cfp (the AMS's failure when a receiver is gone counts as a refusal).
    const bool ams = m.sender && m.sender->name == platform().ams_aid().name;
    std::string robot = from;
    if (ams && m.performative == Performative::kFailure) {
      for (const auto& [name, answer] : round_->answers)
        if (!answer && m.content.find(name) != std::string::npos) robot = name;
    }
    auto it = round_->answers.find(robot);
    const bool answer = m.performative == Performative::kPropose ||
                        m.performative == Performative::kRefuse ||
                        m.performative == Performative::kNotUnderstood ||
                        (ams && m.performative == Performative::kFailure);
    if (answer && it != round_->answers.end() && !it->second) {
      it->second = m;
      if (std::all_of(round_->answers.begin(), round_->answers.end(),
                      [](const auto& a) { return a.second.has_value(); }))
        close_round();
      return;
    }
  }
  if (m.protocol == platform::kFipaContractNet &&
      (m.performative == Performative::kInform || m.performative == Performative::kFailure)) {
    auto it = assigned_.find(from);
    if (it == assigned_.end()) return;  // not a robot carrying a goal (a late or stray result)
    const int g = it->second;
    if (m.performative == Performative::kInform) {
      assigned_.erase(it);
      carrying_.erase(g);
      reached_.insert(g);
      holding_.insert(from);
      if (reached_.size() == config_.goals.size())
        finish(true, "every goal reached: " + std::to_string(config_.goals.size()) + " goals, " +
                         std::to_string(rounds_) + " allocation round" + (rounds_ == 1 ? "" : "s"));
    } else if (m.content.find("goal-blocked") != std::string::npos) {
      finish(false, "goal " + std::to_string(g) + " cannot be reached: " + m.content);
    } else {
      failed_.insert(from);
      goal_returned(g, from + " failed: " + m.content);
    }
  }
}

void FleetBrokerAgent::search_result(const AclMessage& inform) {
  auto sorted = sorted_search_result(local_name(), inform);
  if (!sorted) return;
  std::vector<acl::AgentId>& found = *sorted;
  std::erase_if(found, [&](const acl::AgentId& a) { return dead_.count(a.name) > 0; });
  found_ = static_cast<int>(found.size());
  const bool all = static_cast<int>(found.size()) >= config_.robots;
  const bool enough = found.size() >= config_.goals.size() &&
                      clock().now() - search_started_ >= config_.search_limit;
  if (!all && !enough) return;  // search again at the next tick
  if (all) found.resize(static_cast<std::size_t>(config_.robots));
  robots_ = found;
  searching_ = false;
  if (config_.on_event) config_.on_event(found_robots_line(robots_, df().name));
  results_deadline_ = clock().now() + config_.result_deadline;
  start_round();
}

void FleetBrokerAgent::start_round() {
  if (finished_ || round_ || searching_ || pending_.empty()) return;
  if (clock().now() < next_round_) return timer_->restart();  // the timer starts it then
  Round round;
  round.conversation = new_conversation_id();
  round.goals.assign(pending_.begin(), pending_.end());
  std::vector<FleetGoal> goals;
  for (int g : round.goals) goals.push_back(goal(g));
  AclMessage cfp(Performative::kCfp);
  for (const auto& r : robots_) {
    if (dead_.count(r.name) || failed_.count(r.name)) continue;
    cfp.receivers.push_back(r);
    round.answers[r.name] = std::nullopt;
  }
  if (cfp.receivers.empty())
    return finish(false, "goal " + std::to_string(round.goals.front()) +
                             " cannot be allocated: no robot is left");
  cfp.protocol = platform::kFipaContractNet;
  cfp.language = platform::kSlLanguage;
  cfp.ontology = kArenaOntology;
  cfp.conversation_id = round.conversation;
  cfp.reply_with = round.conversation + "-cfp";
  cfp.reply_by = acl::DateTime::relative(config_.proposal_deadline);
  cfp.content = cfp_content(goals);
  round.started = clock().now();
  round.deadline = round.started + config_.proposal_deadline;
  round.record.round = ++rounds_;
  round.record.goals = round.goals;
  round_ = std::move(round);
  send(std::move(cfp));
  timer_->restart();
}

void FleetBrokerAgent::close_round() {
  Round round = std::move(*round_);
  round_.reset();
  AllocationRound& record = round.record;
  // The proposers and their costs, in the round's goal order.
  std::vector<const AclMessage*> proposals;
  std::vector<std::vector<double>> cost_rows;
  for (const auto& [robot, answer] : round.answers) {
    const std::string name(acl::AgentId(robot).local_name());
    if (!answer || dead_.count(robot)) {
      record.silent.push_back(name);
      continue;
    }
    // A robot the broker knows to be busy is left out even if it proposed.
    if (answer->performative != Performative::kPropose || assigned_.count(robot) ||
        holding_.count(robot)) {
      record.refused.push_back(name);
      continue;
    }
    std::vector<double> row(round.goals.size(), -1.0);
    try {
      for (const auto& c : parse_costs(*answer)) {
        auto at = std::find(round.goals.begin(), round.goals.end(), c.goal);
        if (at != round.goals.end() && c.value >= 0)
          row[static_cast<std::size_t>(at - round.goals.begin())] = c.value;
      }
    } catch (const platform::NotUnderstood& e) {
      spdlog::warn("{}: {}'s proposal is unreadable: {}", local_name(), name, e.what());
      row.assign(row.size(), -1.0);
    }
    if (std::any_of(row.begin(), row.end(), [](double v) { return v < 0; })) {
      record.refused.push_back(name);  // a proposal without a cost for every goal is left out
      continue;
    }
    record.proposed.push_back(name);
    proposals.push_back(&*answer);
    cost_rows.push_back(std::move(row));
  }
  const int goals = static_cast<int>(round.goals.size());
  const int proposers = static_cast<int>(proposals.size());
  std::vector<int> goal_of_proposer(static_cast<std::size_t>(proposers), -1);
  if (proposers > 0) {
    // rows ≤ columns: goals × proposers, or proposers × goals when goals outnumber them.
    const bool by_goal = goals <= proposers;
    const int rows = by_goal ? goals : proposers, columns = by_goal ? proposers : goals;
    costs_.assign(static_cast<std::size_t>(rows * columns), 0.0);
    for (int p = 0; p < proposers; ++p)
      for (int g = 0; g < goals; ++g)
        costs_[static_cast<std::size_t>(by_goal ? g * columns + p : p * columns + g)] =
            cost_rows[static_cast<std::size_t>(p)][static_cast<std::size_t>(g)];
    const auto& assignment = solver_.solve(costs_, rows, columns);
    for (int r = 0; r < rows; ++r) {
      const int c = assignment.column_of_row[static_cast<std::size_t>(r)];
      goal_of_proposer[static_cast<std::size_t>(by_goal ? c : r)] = by_goal ? r : c;
    }
  }
  for (int p = 0; p < proposers; ++p) {
    const AclMessage& proposal = *proposals[static_cast<std::size_t>(p)];
    const int g = goal_of_proposer[static_cast<std::size_t>(p)];
    AclMessage reply = proposal.create_reply(g >= 0 ? Performative::kAcceptProposal
                                                    : Performative::kRejectProposal);
    reply.protocol = platform::kFipaContractNet;
    reply.language = platform::kSlLanguage;
    reply.ontology = kArenaOntology;
    if (g >= 0) {
      const int id = round.goals[static_cast<std::size_t>(g)];
      const double cost = cost_rows[static_cast<std::size_t>(p)][static_cast<std::size_t>(g)];
      reply.content = accept_content(goal(id));
      const std::string robot = proposal.sender->name;
      assigned_[robot] = id;
      carrying_[id] = robot;
      pending_.erase(id);
      record.awards.push_back({std::string(proposal.sender->local_name()), id, cost});
      record.total_cost += cost;
    } else {
      std::vector<FleetGoal> offered;
      for (int id : round.goals) offered.push_back(goal(id));
      reply.content = cfp_content(offered);
    }
    send(std::move(reply));
  }
  record.seconds = std::chrono::duration<double>(clock().now() - round.started).count();
  record.started_at = std::chrono::duration<double>(round.started.time_since_epoch()).count();
  if (config_.on_round) config_.on_round(record);
  if (pending_.empty()) return;
  // Goals are left: offer them again if a robot could still take one (after a pause when this
  // round awarded nothing: the free robots refused, e.g. unseen by the camera for now).
  const bool free_robot = std::any_of(robots_.begin(), robots_.end(), [&](const auto& r) {
    return !dead_.count(r.name) && !failed_.count(r.name) && !assigned_.count(r.name) &&
           !holding_.count(r.name);
  });
  empty_rounds_ = record.awards.empty() ? empty_rounds_ + 1 : 0;
  if (!free_robot || empty_rounds_ > config_.max_empty_rounds)
    return finish(false, std::to_string(pending_.size()) + " goal" +
                             (pending_.size() == 1 ? "" : "s") + " cannot be allocated: " +
                             (free_robot ? "the free robots refused " +
                                               std::to_string(empty_rounds_) + " rounds running"
                                         : std::string("no free robot is left alive")));
  if (record.awards.empty()) next_round_ = clock().now() + config_.proposal_deadline;
  start_round();
}

void FleetBrokerAgent::robot_died(const std::string& name) {
  if (!dead_.insert(name).second) return;
  if (round_) {
    auto it = round_->answers.find(name);
    if (it != round_->answers.end() && !it->second) {
      round_->answers.erase(it);
      round_->record.silent.push_back(std::string(acl::AgentId(name).local_name()));
      if (std::all_of(round_->answers.begin(), round_->answers.end(),
                      [](const auto& a) { return a.second.has_value(); }))
        close_round();
    }
  }
  auto it = assigned_.find(name);
  if (it != assigned_.end()) goal_returned(it->second, name + " died");
}

void FleetBrokerAgent::goal_returned(int g, const std::string& why) {
  spdlog::debug("{}: goal {} goes back to the pool: {}", local_name(), g, why);
  const auto carrier = carrying_.find(g);
  if (carrier != carrying_.end()) {
    assigned_.erase(carrier->second);
    carrying_.erase(carrier);
  }
  pending_.insert(g);
  start_round();  // at once unless a round is open (then after it closes)
}

void FleetBrokerAgent::finish(bool success, const std::string& detail) {
  if (finished_) return;
  finished_ = true;
  round_.reset();
  outcome_ = MissionOutcome{success, detail, {}};
  for (const auto& r : robots_) outcome_.robots.push_back(r.name);
  // With a remote DF the end is reported once the broker has left its directory.
  if (registration_) return registration_->deregister();
  if (on_finished_) on_finished_(outcome_);
}

}  // namespace coral::robots::agents
