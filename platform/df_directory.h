#pragma once
/// \file
/// The yellow pages behind the DF (FIPA SC00023 §4.1): df-agent-descriptions with services,
/// template search with search constraints, lease times and subscriptions that are told of
/// every new or changed matching registration. Thread-safe; the DF agent serves the same data
/// over ACL.

#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "acl/agent_id.h"
#include "acl/date_time.h"
#include "core/error.h"

namespace coral::platform {

/// A name/value property of a service.
struct Property {
  std::string name;
  std::string value;
  bool operator==(const Property&) const = default;
};

/// SC00023 service-description. In a template, empty fields match anything.
struct ServiceDescription {
  std::string name;
  std::string type;
  std::vector<std::string> protocols;
  std::vector<std::string> ontologies;
  std::vector<std::string> languages;
  std::string ownership;
  std::vector<Property> properties;
  bool operator==(const ServiceDescription&) const = default;
};

/// SC00023 df-agent-description. In a template, empty fields match anything.
struct DfAgentDescription {
  acl::AgentId name;
  std::vector<ServiceDescription> services;
  std::vector<std::string> protocols;
  std::vector<std::string> ontologies;
  std::vector<std::string> languages;
  /// Requested lease: absolute, or relative to the registration time. None = forever.
  std::optional<acl::DateTime> lease_time;
  bool operator==(const DfAgentDescription&) const = default;
};

/// SC00023 search-constraints.
struct SearchConstraints {
  /// Federation depth: ≥ 1 passes the search on to the federated DFs (df_federation.h).
  std::optional<int> max_depth;
  /// At most this many results; none = the DF's default cap (100, as JADE).
  std::optional<int> max_results;
  std::string search_id;
};

/// A DF error whose name is the SC00023 error proposition, e.g. "already-registered".
class DfError : public core::Error {
 public:
  DfError(std::string proposition, const std::string& what)
      : core::Error(what), proposition_(std::move(proposition)) {}
  /// "already-registered", "not-registered", "missing-parameter", …
  const std::string& proposition() const { return proposition_; }

 private:
  std::string proposition_;
};

/// True when `description` matches `tpl`: every slot the template gives matches (sets: each
/// template element is present; services: each template service matches some service).
bool matches(const DfAgentDescription& tpl, const DfAgentDescription& description);

/// The directory.
class DfDirectory {
 public:
  /// Called with each new or modified registration that matches the subscription's template.
  using Notify = std::function<void(const DfAgentDescription&)>;
  /// Results returned when the constraints give no max-results.
  static constexpr int kDefaultMaxResults = 100;

  /// Adds a registration; throws DfError("already-registered") or ("missing-parameter") when
  /// the description has no name.
  void register_agent(const DfAgentDescription& description);
  /// Removes the registration of `name`; throws DfError("not-registered").
  void deregister(const acl::AgentId& name);
  /// Replaces the registration of `description.name`; throws DfError("not-registered").
  void modify(const DfAgentDescription& description);
  /// The registrations matching `tpl`, in registration order, capped by the constraints.
  std::vector<DfAgentDescription> search(const DfAgentDescription& tpl,
                                         const SearchConstraints& constraints = {});
  /// Subscribes to new or modified registrations matching `tpl`; returns its id.
  std::uint64_t subscribe(const DfAgentDescription& tpl, Notify notify);
  /// Ends a subscription; false when there was none.
  bool unsubscribe(std::uint64_t id);
  /// Number of live registrations.
  size_t size();
  /// Drops registrations whose lease has ended by `now`; returns how many.
  size_t expire(std::chrono::system_clock::time_point now = std::chrono::system_clock::now());

 private:
  struct Entry {
    DfAgentDescription description;
    std::optional<std::chrono::system_clock::time_point> expires;
    std::uint64_t order;
  };
  struct Subscription {
    DfAgentDescription tpl;
    Notify notify;
  };
  void store(const DfAgentDescription& description, std::uint64_t order);
  void notify(const DfAgentDescription& description);

  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
  std::map<std::uint64_t, Subscription> subscriptions_;
  std::uint64_t next_order_ = 0;
  std::uint64_t next_subscription_ = 0;
};

}  // namespace coral::platform
