#include "platform/ams_agent.h"

#include "acl/string_codec.h"
#include "platform/agent_management.h"
#include "platform/platform.h"

namespace coral::platform {

using acl::Performative;
using acl::SlExpression;

void reply_management(Agent& agent, const acl::AclMessage& request, Performative performative,
                      std::string content) {
  acl::AclMessage reply = request.create_reply(performative);
  reply.language = kSlLanguage;
  reply.ontology = kAgentManagementOntology;
  reply.content = std::move(content);
  agent.send(std::move(reply));
}

namespace {

// (iota ?x (dead-agent ?x))
SlExpression dead_agent_reference() {
  return SlExpression::list(
      {SlExpression::word("iota"), SlExpression::word("?x"),
       SlExpression::list({SlExpression::word("dead-agent"), SlExpression::word("?x")})});
}

}  // namespace

std::string dead_agent_subscription_content() {
  return SlExpression::list({dead_agent_reference()}).to_string();
}

acl::AgentId dead_agent_from_inform(const acl::AclMessage& inform) {
  const auto content = acl::parse_sl_sequence(inform.content);
  const SlExpression* equal = content.size() == 1 ? &content[0] : nullptr;
  if (equal && equal->is_list() && equal->items.size() == 1) equal = &equal->items[0];
  if (!equal || equal->head() != "=" || equal->items.size() != 3 ||
      !(equal->items[1] == dead_agent_reference()))
    throw core::Error("not a dead-agent inform ((= (iota ?x (dead-agent ?x)) <aid>)): " +
                      inform.content.substr(0, 80));
  return acl::agent_id_from_sl(equal->items[2]);
}

void AmsAgent::reply_not_understood(const acl::AclMessage& request, const std::string& error) {
  reply_management(*this, request, Performative::kNotUnderstood,
                   SlExpression::list({SlExpression::string(acl::serialize_message(request)),
                                       SlExpression::list({SlExpression::word("error"),
                                                           SlExpression::string(error)})})
                       .to_string());
}

void AmsAgent::setup() {
  exit_observer_ = platform().add_exit_observer(
      [this](const acl::AgentId& aid) { post([this, aid] { agent_left(aid); }); });
  add_behaviour(std::make_unique<LambdaCyclic>([this](Behaviour& self) {
    auto subscription =
        receive(acl::MessageTemplate::match_performative(Performative::kSubscribe) ||
                acl::MessageTemplate::match_performative(Performative::kCancel));
    if (subscription) return this->subscribe(*subscription);
    auto message = receive(acl::MessageTemplate::match_performative(Performative::kRequest));
    if (!message) {
      // Anything else addressed to the AMS (e.g. failures bounced to it) is dropped.
      while (receive()) {
      }
      self.block();
      return;
    }
    handle(*message);
  }));
}

void AmsAgent::take_down() { platform().remove_exit_observer(exit_observer_); }

void AmsAgent::subscribe(const acl::AclMessage& m) {
  auto same = [&](const acl::AclMessage& s) {
    return s.sender && m.sender && s.sender->name == m.sender->name &&
           s.conversation_id == m.conversation_id;
  };
  if (m.performative == Performative::kCancel) {
    std::erase_if(dead_agent_subscriptions_, same);
    return;
  }
  if (!m.sender) return;
  std::vector<SlExpression> content;
  try {
    content = acl::parse_sl_sequence(m.content);
  } catch (const acl::ParseError& e) {
    reply_not_understood(m, e.what());
    return;
  }
  // The content `((iota ?x (dead-agent ?x)))`: one expression, the referential one.
  if (content.size() != 1 || !content[0].is_list() || content[0].items.size() != 1 ||
      !(content[0].items[0] == dead_agent_reference())) {
    reply_management(
        *this, m, Performative::kRefuse,
        SlExpression::list({SlExpression::list({SlExpression::word("unsupported-value"),
                                                SlExpression::string(m.content)})})
            .to_string());
    return;
  }
  std::erase_if(dead_agent_subscriptions_, same);
  dead_agent_subscriptions_.push_back(m);
  acl::AclMessage agree = m.create_reply(Performative::kAgree);
  agree.protocol = "fipa-subscribe";
  agree.content = m.content;
  send(std::move(agree));
}

void AmsAgent::agent_left(const acl::AgentId& aid) {
  // A subscriber that left has no more subscriptions.
  std::erase_if(dead_agent_subscriptions_,
                [&](const acl::AclMessage& s) { return s.sender->name == aid.name; });
  // So has a local subscriber that is gone (e.g. while the platform shuts down).
  const std::string local = "@" + platform().name();
  std::erase_if(dead_agent_subscriptions_, [&](const acl::AclMessage& s) {
    const std::string& name = s.sender->name;
    const bool here = name.size() > local.size() &&
                      name.compare(name.size() - local.size(), local.size(), local) == 0;
    return here && !platform().find_agent(name);
  });
  for (const auto& s : dead_agent_subscriptions_) {
    acl::AclMessage inform = s.create_reply(Performative::kInform);
    inform.protocol = "fipa-subscribe";
    inform.language = kSlLanguage;
    inform.content =
        SlExpression::list({SlExpression::list({SlExpression::word("="), dead_agent_reference(),
                                                acl::agent_id_to_sl(aid)})})
            .to_string();
    send(std::move(inform));
  }
}

void AmsAgent::handle(const acl::AclMessage& request) {
  ManagementAction parsed;
  try {
    parsed = parse_management_action(request);
  } catch (const std::exception& e) {
    reply_not_understood(request, e.what());
    return;
  }
  const SlExpression& act = parsed.act();
  const SlExpression& action = parsed.action;
  Platform& p = platform();
  auto agent_named = [&](const SlExpression* term) -> std::string {
    if (!term) throw core::Error("missing agent identifier");
    return term->is_atom() ? p.full_name(term->text) : acl::agent_id_from_sl(*term).name;
  };
  try {
    if (parsed.verb == "search") {
      std::optional<std::string> name;
      size_t cap = 100;
      if (act.items.size() > 1 && act.items[1].head() == "ams-agent-description") {
        if (const SlExpression* n = act.items[1].slot("name")) name = agent_named(n);
      }
      if (act.items.size() > 2 && act.items[2].head() == "search-constraints") {
        auto c = search_constraints_from_sl(act.items[2]);
        if (c.max_results && *c.max_results >= 0) cap = static_cast<size_t>(*c.max_results);
      }
      SlExpression sequence = SlExpression::list({SlExpression::word("sequence")});
      for (const auto& d : p.search_agents(name, cap)) sequence.items.push_back(to_sl(d));
      reply_management(*this, request, Performative::kInform, result_content(action, sequence));
    } else if (parsed.verb == "get-description") {
      reply_management(*this, request, Performative::kInform,
                       result_content(action, to_sl(p.description())));
    } else if (parsed.verb == "modify") {
      const SlExpression& d = act.items.at(1);
      std::string name = agent_named(d.slot("name"));
      const SlExpression* state = d.slot("state");
      bool ok;
      if (state && state->text == "suspended") {
        ok = p.suspend_agent(name);
      } else if (state && state->text == "active") {
        ok = p.resume_agent(name);
      } else {
        reply_management(
            *this, request, Performative::kRefuse,
            error_content(action, "unsupported-value", "state: use suspended or active"));
        return;
      }
      reply_management(*this, request, ok ? Performative::kInform : Performative::kFailure,
                       ok ? done_content(action) : error_content(action, "not-registered", name));
    } else if (parsed.verb == "kill-agent" || parsed.verb == "deregister") {
      const SlExpression* target = parsed.verb == "kill-agent" ? act.slot("agent")
                                   : act.items.size() > 1      ? act.items[1].slot("name")
                                                               : nullptr;
      std::string name = agent_named(target);
      bool ok = p.kill_agent(name);
      reply_management(*this, request, ok ? Performative::kInform : Performative::kFailure,
                       ok ? done_content(action) : error_content(action, "not-registered", name));
    } else if (parsed.verb == "create-agent") {
      const SlExpression* name = act.slot("agent-name");
      const SlExpression* type = act.slot("class-name");
      if (!name || !type) {
        reply_management(*this, request, Performative::kRefuse,
                         error_content(action, "missing-parameter", ":agent-name and :class-name"));
        return;
      }
      if (p.find_agent(name->text)) {
        reply_management(*this, request, Performative::kFailure,
                         error_content(action, "already-registered", p.full_name(name->text)));
        return;
      }
      p.create_agent_of_type(name->text, type->text);
      reply_management(*this, request, Performative::kInform, done_content(action));
    } else if (parsed.verb == "register") {
      reply_management(
          *this, request, Performative::kRefuse,
          error_content(action, "unsupported-function", "agents are registered when created"));
    } else {
      reply_management(*this, request, Performative::kRefuse,
                       error_content(action, "unsupported-act", parsed.verb));
    }
  } catch (const std::exception& e) {
    reply_management(*this, request, Performative::kFailure,
                     error_content(action, "internal-error", e.what()));
  }
}

}  // namespace coral::platform
