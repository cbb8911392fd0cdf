#include "platform/agent_management.h"

#include "acl/lexer.h"
#include "core/error.h"
#include "platform/platform.h"
#include "platform/protocols/request_initiator.h"

namespace coral::platform {

using acl::SlExpression;

namespace {

std::vector<std::string> read_set(const SlExpression* term, const char* slot) {
  std::vector<std::string> items;
  if (!term) return items;
  if (!term->is_list()) throw core::Error(std::string("slot :") + slot + " is not a (set …)");
  for (size_t i = 1; i < term->items.size(); ++i) {
    if (!term->items[i].is_atom())
      throw core::Error(std::string("slot :") + slot + " holds a non-atomic element");
    items.push_back(term->items[i].text);
  }
  return items;
}

std::string read_text(const SlExpression* term, const char* slot) {
  if (!term) return {};
  if (!term->is_atom())
    throw core::Error(std::string("slot :") + slot + " is not a word or string");
  return term->text;
}

std::optional<int> read_int(const SlExpression* term, const char* slot) {
  if (!term) return std::nullopt;
  try {
    size_t used = 0;
    int value = std::stoi(term->text, &used);
    if (used == term->text.size()) return value;
  } catch (const std::exception&) {
  }
  throw core::Error(std::string("slot :") + slot + " is not an integer: " + term->to_string());
}

ServiceDescription service_from_sl(const SlExpression& term) {
  if (term.head() != "service-description")
    throw core::Error("expected (service-description …), found " + term.to_string().substr(0, 80));
  ServiceDescription s;
  s.name = read_text(term.slot("name"), "name");
  s.type = read_text(term.slot("type"), "type");
  s.ownership = read_text(term.slot("ownership"), "ownership");
  s.protocols = read_set(term.slot("protocols"), "protocols");
  s.ontologies = read_set(term.slot("ontologies"), "ontologies");
  s.languages = read_set(term.slot("languages"), "languages");
  if (const SlExpression* properties = term.slot("properties")) {
    for (size_t i = 1; i < properties->items.size(); ++i) {
      const SlExpression& p = properties->items[i];
      if (p.head() != "property") throw core::Error("expected (property :name … :value …)");
      s.properties.push_back(
          {read_text(p.slot("name"), "name"),
           p.slot("value")
               ? (p.slot("value")->is_atom() ? p.slot("value")->text : p.slot("value")->to_string())
               : ""});
    }
  }
  return s;
}

void add_set(SlExpression& term, const char* slot, const std::vector<std::string>& items) {
  if (!items.empty()) term.add_slot(slot, sl_set(items));
}

void add_text(SlExpression& term, const char* slot, const std::string& text) {
  if (!text.empty()) term.add_slot(slot, sl_text(text));
}

}  // namespace

SlExpression sl_text(const std::string& text) {
  return acl::is_word(text) ? SlExpression::word(text) : SlExpression::string(text);
}

SlExpression sl_set(const std::vector<std::string>& items) {
  SlExpression set = SlExpression::list({SlExpression::word("set")});
  for (const auto& item : items) set.items.push_back(sl_text(item));
  return set;
}

SlExpression to_sl(const DfAgentDescription& d) {
  SlExpression term = SlExpression::list({SlExpression::word("df-agent-description")});
  if (!d.name.name.empty()) term.add_slot("name", acl::agent_id_to_sl(d.name));
  if (!d.services.empty()) {
    SlExpression services = SlExpression::list({SlExpression::word("set")});
    for (const auto& s : d.services) {
      SlExpression service = SlExpression::list({SlExpression::word("service-description")});
      add_text(service, "name", s.name);
      add_text(service, "type", s.type);
      add_set(service, "protocols", s.protocols);
      add_set(service, "ontologies", s.ontologies);
      add_set(service, "languages", s.languages);
      add_text(service, "ownership", s.ownership);
      if (!s.properties.empty()) {
        SlExpression properties = SlExpression::list({SlExpression::word("set")});
        for (const auto& p : s.properties) {
          SlExpression property = SlExpression::list({SlExpression::word("property")});
          property.add_slot("name", sl_text(p.name));
          property.add_slot("value", sl_text(p.value));
          properties.items.push_back(std::move(property));
        }
        service.add_slot("properties", std::move(properties));
      }
      services.items.push_back(std::move(service));
    }
    term.add_slot("services", std::move(services));
  }
  add_set(term, "protocols", d.protocols);
  add_set(term, "ontologies", d.ontologies);
  add_set(term, "languages", d.languages);
  if (d.lease_time) term.add_slot("lease-time", SlExpression::word(d.lease_time->to_string()));
  return term;
}

SlExpression to_sl(const std::vector<DfAgentDescription>& descriptions) {
  SlExpression sequence = SlExpression::list({SlExpression::word("sequence")});
  for (const auto& d : descriptions) sequence.items.push_back(to_sl(d));
  return sequence;
}

DfAgentDescription df_description_from_sl(const SlExpression& term) {
  if (term.head() != "df-agent-description") {
    throw core::Error("expected (df-agent-description …), found " + term.to_string().substr(0, 80));
  }
  DfAgentDescription d;
  if (const SlExpression* name = term.slot("name")) d.name = acl::agent_id_from_sl(*name);
  if (const SlExpression* services = term.slot("services")) {
    if (!services->is_list()) throw core::Error("slot :services is not a (set …)");
    for (size_t i = 1; i < services->items.size(); ++i)
      d.services.push_back(service_from_sl(services->items[i]));
  }
  d.protocols = read_set(term.slot("protocols"), "protocols");
  d.ontologies = read_set(term.slot("ontologies"), "ontologies");
  d.languages = read_set(term.slot("languages"), "languages");
  if (const SlExpression* lease = term.slot("lease-time")) {
    auto date = acl::DateTime::parse(lease->text);
    if (!date) throw core::Error("slot :lease-time is not a FIPA date: " + lease->to_string());
    d.lease_time = *date;
  }
  return d;
}

SlExpression to_sl(const SearchConstraints& c) {
  SlExpression term = SlExpression::list({SlExpression::word("search-constraints")});
  if (c.max_depth) term.add_slot("max-depth", SlExpression::word(std::to_string(*c.max_depth)));
  if (c.max_results)
    term.add_slot("max-results", SlExpression::word(std::to_string(*c.max_results)));
  if (!c.search_id.empty()) term.add_slot("search-id", sl_text(c.search_id));
  return term;
}

SearchConstraints search_constraints_from_sl(const SlExpression& term) {
  if (term.head() != "search-constraints") {
    throw core::Error("expected (search-constraints …), found " + term.to_string().substr(0, 80));
  }
  SearchConstraints c;
  c.max_depth = read_int(term.slot("max-depth"), "max-depth");
  c.max_results = read_int(term.slot("max-results"), "max-results");
  c.search_id = read_text(term.slot("search-id"), "search-id");
  return c;
}

SlExpression to_sl(const AmsAgentDescription& d) {
  SlExpression term = SlExpression::list({SlExpression::word("ams-agent-description")});
  term.add_slot("name", acl::agent_id_to_sl(d.name));
  term.add_slot("state", SlExpression::word(to_string(d.state)));
  return term;
}

SlExpression to_sl(const PlatformDescription& d) {
  SlExpression term = SlExpression::list({SlExpression::word("platform-description")});
  term.add_slot("name", sl_text(d.name));
  SlExpression services = SlExpression::list({SlExpression::word("set")});
  for (const auto& s : d.services) {
    SlExpression service = SlExpression::list({SlExpression::word("ap-service")});
    service.add_slot("name", sl_text(s));
    service.add_slot("type", sl_text(s));
    SlExpression addresses = SlExpression::list({SlExpression::word("sequence")});
    for (const auto& a : d.addresses) addresses.items.push_back(sl_text(a));
    service.add_slot("addresses", std::move(addresses));
    services.items.push_back(std::move(service));
  }
  term.add_slot("ap-services", std::move(services));
  return term;
}

ManagementAction parse_management_action(const acl::AclMessage& message) {
  std::vector<SlExpression> content = acl::parse_sl_sequence(message.content);
  // Accept both ((action …)) and (action …).
  const SlExpression* action = nullptr;
  if (content.size() == 1 && content[0].head() == "action") {
    action = &content[0];
  } else if (content.size() == 1 && content[0].is_list() && content[0].items.size() == 1 &&
             content[0].items[0].head() == "action") {
    action = &content[0].items[0];
  }
  if (!action || action->items.size() != 3 || !action->items[2].is_list()) {
    throw core::Error("content is not ((action <agent-identifier> (<verb> …))): " +
                      message.content.substr(0, 80));
  }
  acl::agent_id_from_sl(action->items[1]);
  ManagementAction result{*action, action->items[2].head()};
  if (result.verb.empty())
    throw core::Error("the action has no verb: " + action->to_string().substr(0, 80));
  return result;
}

acl::AclMessage management_request(const acl::AgentId& actor, const SlExpression& act) {
  acl::AclMessage m(acl::Performative::kRequest);
  m.receivers = {actor};
  m.protocol = kFipaRequest;
  m.language = kSlLanguage;
  m.ontology = kAgentManagementOntology;
  m.content = action_content(actor, act);
  return m;
}

std::string action_content(const acl::AgentId& actor, const SlExpression& act) {
  SlExpression action =
      SlExpression::list({SlExpression::word("action"), acl::agent_id_to_sl(actor), act});
  return SlExpression::list({action}).to_string();
}

std::string done_content(const SlExpression& action) {
  return SlExpression::list({SlExpression::list({SlExpression::word("done"), action})}).to_string();
}

std::string result_content(const SlExpression& action, const SlExpression& value) {
  return SlExpression::list({SlExpression::list({SlExpression::word("result"), action, value})})
      .to_string();
}

std::string error_content(const SlExpression& action, const std::string& proposition,
                          const std::string& detail) {
  SlExpression reason = SlExpression::list({SlExpression::word(proposition)});
  if (!detail.empty()) reason.items.push_back(SlExpression::string(detail));
  return SlExpression::list({action, reason}).to_string();
}

}  // namespace coral::platform
