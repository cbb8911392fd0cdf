#include "platform/df_agent.h"

#include <algorithm>

#include "acl/string_codec.h"
#include "platform/agent_management.h"
#include "platform/ams_agent.h"
#include "platform/platform.h"
#include "platform/remote_df.h"

namespace coral::platform {

using acl::Performative;
using acl::SlExpression;

namespace {

std::string not_understood_content(const acl::AclMessage& message, const std::string& why) {
  return SlExpression::list(
             {SlExpression::string(acl::serialize_message(message)),
              SlExpression::list({SlExpression::word("error"), SlExpression::string(why)})})
      .to_string();
}

std::string subscription_key(const acl::AclMessage& m) {
  return (m.sender ? m.sender->name : std::string()) + " " + m.conversation_id;
}

// The (search template constraints) term inside a subscribe content, wherever it sits.
const SlExpression* find_search(const SlExpression& e, int depth = 0) {
  if (depth > 8 || !e.is_list()) return nullptr;
  if (e.head() == "search") return &e;
  for (const auto& item : e.items) {
    if (const SlExpression* found = find_search(item, depth + 1)) return found;
  }
  return nullptr;
}

}  // namespace

void DfAgent::setup() {
  // Everything but the answers open federated searches wait on, and those of this DF's
  // registrations in other DFs (a federation both ways).
  const auto mine = !acl::MessageTemplate::match_custom(
                        [open = federated_](const acl::AclMessage& m) {
                          return open->count(m.conversation_id) > 0;
                        },
                        "an open federated search's") &&
                    !RemoteDfRegistration::answers_for(aid());
  add_behaviour(std::make_unique<LambdaCyclic>([this, mine](Behaviour& self) {
    auto message = receive(mine);
    if (!message) {
      self.block();
      return;
    }
    switch (message->performative) {
      case Performative::kRequest:
        handle_request(*message);
        break;
      case Performative::kSubscribe:
        handle_subscribe(*message);
        break;
      case Performative::kCancel:
        handle_cancel(*message);
        break;
      default:
        break;  // Replies to the DF's own notifications, failures: nothing to do.
    }
  }));
  // Leases end even when nobody searches.
  struct LeaseSweeper : TickerBehaviour {
    LeaseSweeper() : TickerBehaviour(std::chrono::seconds(1)) {}
    void on_tick() override { agent().platform().df().expire(); }
  };
  add_behaviour(std::make_unique<LeaseSweeper>());
}

void DfAgent::take_down() {
  for (const auto& [key, id] : subscriptions_) platform().df().unsubscribe(id);
  subscriptions_.clear();
}

void DfAgent::handle_request(const acl::AclMessage& request) {
  ManagementAction parsed;
  try {
    parsed = parse_management_action(request);
  } catch (const std::exception& e) {
    reply_management(*this, request, Performative::kNotUnderstood,
                     not_understood_content(request, e.what()));
    return;
  }
  const SlExpression& act = parsed.act();
  DfDirectory& df = platform().df();
  try {
    if (act.items.size() < 2) {
      reply_management(*this, request, Performative::kRefuse,
                       error_content(parsed.action, "missing-argument", "df-agent-description"));
      return;
    }
    DfAgentDescription description = df_description_from_sl(act.items[1]);
    if (parsed.verb == "register") {
      df.register_agent(description);
      reply_management(*this, request, Performative::kInform, done_content(parsed.action));
    } else if (parsed.verb == "deregister") {
      df.deregister(description.name);
      reply_management(*this, request, Performative::kInform, done_content(parsed.action));
    } else if (parsed.verb == "modify") {
      df.modify(description);
      reply_management(*this, request, Performative::kInform, done_content(parsed.action));
    } else if (parsed.verb == "search") {
      SearchConstraints constraints;
      if (act.items.size() > 2) constraints = search_constraints_from_sl(act.items[2]);
      search(request, parsed, description, constraints);
    } else {
      reply_management(*this, request, Performative::kRefuse,
                       error_content(parsed.action, "unsupported-act", parsed.verb));
    }
  } catch (const DfError& e) {
    reply_management(*this, request, Performative::kFailure,
                     error_content(parsed.action, e.proposition(), e.what()));
  } catch (const std::exception& e) {
    reply_management(*this, request, Performative::kRefuse,
                     error_content(parsed.action, "unrecognised-value", e.what()));
  }
}

void DfAgent::search(const acl::AclMessage& request, const ManagementAction& parsed,
                     const DfAgentDescription& tpl, const SearchConstraints& constraints) {
  if (!constraints.search_id.empty() && !search_ids_.insert(constraints.search_id)) {
    reply_management(*this, request, Performative::kFailure,
                     error_content(parsed.action, "internal-error", "search-id already served"));
    return;
  }
  DfDirectory& df = platform().df();
  auto local = df.search(tpl, constraints);
  const int cap = constraints.max_results.value_or(DfDirectory::kDefaultMaxResults);
  const int depth = constraints.max_depth.value_or(0);
  const bool room = cap < 0 || static_cast<int>(local.size()) < cap;
  auto dfs = depth > 0 && room ? federated_dfs(df, aid().name) : std::vector<acl::AgentId>{};
  if (dfs.empty()) {
    reply_management(*this, request, Performative::kInform,
                     result_content(parsed.action, to_sl(local)));
    return;
  }
  FederatedSearch::Search s{request, parsed.action, tpl, {}, cap, std::move(local)};
  s.forwarded.max_depth = depth - 1;
  s.forwarded.max_results = cap < 0 ? -1 : cap - static_cast<int>(s.results.size());
  s.forwarded.search_id = constraints.search_id;
  if (s.forwarded.search_id.empty()) {  // one id for the whole search, known here already
    s.forwarded.search_id = aid().name + "-" + std::to_string(++searches_) + "-" +
                            acl::DateTime::relative(std::chrono::milliseconds(0)).to_string();
    search_ids_.insert(s.forwarded.search_id);
  }
  // The other DFs have until the request's reply-by (less a margin to answer it), at most
  // kFederationTimeout.
  Clock::duration timeout = kFederationTimeout;
  if (request.reply_by) {
    const auto left = request.reply_by->to_time_point() - std::chrono::system_clock::now() -
                      std::chrono::milliseconds(200);
    timeout = std::clamp<Clock::duration>(std::chrono::duration_cast<Clock::duration>(left),
                                          Clock::duration::zero(), timeout);
  }
  add_behaviour(
      std::make_unique<FederatedSearch>(std::move(s), std::move(dfs), timeout, federated_));
}

void DfAgent::handle_subscribe(const acl::AclMessage& subscribe) {
  const SlExpression* search = nullptr;
  std::vector<SlExpression> content;
  try {
    content = acl::parse_sl_sequence(subscribe.content);
    for (const auto& e : content) {
      if ((search = find_search(e))) break;
    }
    if (!search || search->items.size() < 2)
      throw core::Error("no (search <df-agent-description> …) in the content");
  } catch (const std::exception& e) {
    reply_management(*this, subscribe, Performative::kNotUnderstood,
                     not_understood_content(subscribe, e.what()));
    return;
  }
  DfAgentDescription tpl;
  try {
    tpl = df_description_from_sl(search->items[1]);
  } catch (const std::exception& e) {
    reply_management(*this, subscribe, Performative::kRefuse,
                     error_content(*search, "unrecognised-value", e.what()));
    return;
  }
  SlExpression action =
      SlExpression::list({SlExpression::word("action"), acl::agent_id_to_sl(aid()), *search});
  reply_management(*this, subscribe, Performative::kAgree,
                   SlExpression::list({action}).to_string());
  // Notifications come from whichever thread registers; Platform::send is thread-safe.
  acl::AclMessage notification = subscribe.create_reply(Performative::kInform);
  notification.sender = aid();
  notification.language = kSlLanguage;
  notification.ontology = kAgentManagementOntology;
  Platform* p = &platform();
  auto already = platform().df().search(tpl);
  if (!already.empty()) {
    acl::AclMessage first = notification;
    first.content = result_content(action, to_sl(already));
    send(std::move(first));
  }
  std::string key = subscription_key(subscribe);
  if (auto old = subscriptions_.find(key); old != subscriptions_.end())
    platform().df().unsubscribe(old->second);
  subscriptions_[key] =
      platform().df().subscribe(tpl, [p, notification, action](const DfAgentDescription& d) {
        acl::AclMessage m = notification;
        m.content = result_content(action, to_sl(std::vector<DfAgentDescription>{d}));
        p->send(std::move(m));
      });
}

void DfAgent::handle_cancel(const acl::AclMessage& cancel) {
  auto it = subscriptions_.find(subscription_key(cancel));
  if (it == subscriptions_.end()) {
    reply_management(
        *this, cancel, Performative::kFailure,
        SlExpression::list({SlExpression::list({SlExpression::word("not-registered")})})
            .to_string());
    return;
  }
  platform().df().unsubscribe(it->second);
  subscriptions_.erase(it);
  acl::AclMessage reply = cancel.create_reply(Performative::kInform);
  reply.language = kSlLanguage;
  reply.ontology = kAgentManagementOntology;
  reply.content = "((done cancel))";
  send(std::move(reply));
}

}  // namespace coral::platform
