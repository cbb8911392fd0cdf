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

void AmsAgent::setup() {
  add_behaviour(std::make_unique<LambdaCyclic>([this](Behaviour& self) {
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

void AmsAgent::handle(const acl::AclMessage& request) {
  ManagementAction parsed;
  try {
    parsed = parse_management_action(request);
  } catch (const std::exception& e) {
    reply_management(*this, request, Performative::kNotUnderstood,
                     SlExpression::list({SlExpression::string(acl::serialize_message(request)),
                                         SlExpression::list({SlExpression::word("error"),
                                                             SlExpression::string(e.what())})})
                         .to_string());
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
