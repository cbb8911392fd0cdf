#include "platform/df_directory.h"

#include <algorithm>

namespace coral::platform {
namespace {

bool contains_all(const std::vector<std::string>& have, const std::vector<std::string>& want) {
  return std::all_of(want.begin(), want.end(), [&](const std::string& w) {
    return std::find(have.begin(), have.end(), w) != have.end();
  });
}

bool service_matches(const ServiceDescription& tpl, const ServiceDescription& s) {
  if (!tpl.name.empty() && tpl.name != s.name) return false;
  if (!tpl.type.empty() && tpl.type != s.type) return false;
  if (!tpl.ownership.empty() && tpl.ownership != s.ownership) return false;
  if (!contains_all(s.protocols, tpl.protocols) || !contains_all(s.ontologies, tpl.ontologies) ||
      !contains_all(s.languages, tpl.languages)) {
    return false;
  }
  return std::all_of(tpl.properties.begin(), tpl.properties.end(), [&](const Property& p) {
    return std::find(s.properties.begin(), s.properties.end(), p) != s.properties.end();
  });
}

}  // namespace

bool matches(const DfAgentDescription& tpl, const DfAgentDescription& d) {
  if (!tpl.name.name.empty() && tpl.name.name != d.name.name) return false;
  if (!contains_all(d.protocols, tpl.protocols) || !contains_all(d.ontologies, tpl.ontologies) ||
      !contains_all(d.languages, tpl.languages)) {
    return false;
  }
  return std::all_of(tpl.services.begin(), tpl.services.end(), [&](const ServiceDescription& t) {
    return std::any_of(d.services.begin(), d.services.end(),
                       [&](const ServiceDescription& s) { return service_matches(t, s); });
  });
}

void DfDirectory::store(const DfAgentDescription& description, std::uint64_t order) {
  Entry entry{description, std::nullopt, order};
  if (description.lease_time) {
    entry.expires = description.lease_time->to_time_point(std::chrono::system_clock::now());
  }
  entries_[description.name.name] = std::move(entry);
}

void DfDirectory::register_agent(const DfAgentDescription& description) {
  if (description.name.name.empty()) {
    throw DfError("missing-parameter", "DF register: the description has no :name");
  }
  {
    std::lock_guard lock(mutex_);
    auto it = entries_.find(description.name.name);
    bool expired = it != entries_.end() && it->second.expires &&
                   *it->second.expires <= std::chrono::system_clock::now();
    if (it != entries_.end() && !expired) {
      throw DfError("already-registered",
                    "DF register: " + description.name.name + " is already registered");
    }
    store(description, next_order_++);
  }
  notify(description);
}

void DfDirectory::deregister(const acl::AgentId& name) {
  std::lock_guard lock(mutex_);
  if (entries_.erase(name.name) == 0) {
    throw DfError("not-registered", "DF deregister: " + name.name + " is not registered");
  }
}

void DfDirectory::modify(const DfAgentDescription& description) {
  {
    std::lock_guard lock(mutex_);
    auto it = entries_.find(description.name.name);
    if (it == entries_.end()) {
      throw DfError("not-registered", "DF modify: " + description.name.name + " is not registered");
    }
    store(description, it->second.order);
  }
  notify(description);
}

std::vector<DfAgentDescription> DfDirectory::search(const DfAgentDescription& tpl,
                                                    const SearchConstraints& constraints) {
  expire();
  int cap = constraints.max_results.value_or(kDefaultMaxResults);
  std::vector<const Entry*> found;
  std::lock_guard lock(mutex_);
  for (const auto& [name, entry] : entries_) {
    if (matches(tpl, entry.description)) found.push_back(&entry);
  }
  std::sort(found.begin(), found.end(),
            [](const Entry* a, const Entry* b) { return a->order < b->order; });
  std::vector<DfAgentDescription> result;
  for (const Entry* entry : found) {
    if (cap >= 0 && static_cast<int>(result.size()) >= cap) break;
    result.push_back(entry->description);
  }
  return result;
}

std::uint64_t DfDirectory::subscribe(const DfAgentDescription& tpl, Notify notify) {
  std::lock_guard lock(mutex_);
  std::uint64_t id = ++next_subscription_;
  subscriptions_[id] = Subscription{tpl, std::move(notify)};
  return id;
}

bool DfDirectory::unsubscribe(std::uint64_t id) {
  std::lock_guard lock(mutex_);
  return subscriptions_.erase(id) > 0;
}

size_t DfDirectory::size() {
  expire();
  std::lock_guard lock(mutex_);
  return entries_.size();
}

size_t DfDirectory::expire(std::chrono::system_clock::time_point now) {
  std::lock_guard lock(mutex_);
  return std::erase_if(entries_, [&](const auto& item) {
    return item.second.expires && *item.second.expires <= now;
  });
}

void DfDirectory::notify(const DfAgentDescription& description) {
  std::vector<Notify> targets;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, subscription] : subscriptions_) {
      if (matches(subscription.tpl, description)) targets.push_back(subscription.notify);
    }
  }
  for (auto& target : targets) target(description);
}

}  // namespace coral::platform
