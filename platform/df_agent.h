#pragma once
/// \file
/// The DF agent ("df"): the yellow pages over ACL, in FIPA-Agent-Management / fipa-sl. It
/// answers `request`s to register, deregister, modify (a df-agent-description) and search
/// (template + search-constraints) with `inform` (done or result, as JADE does), errors with
/// failure/refuse, and unreadable contents with not-understood. A `subscribe` whose content
/// holds a search action is agreed, answered at once with the current matches, then told by
/// `inform` of every new or modified matching registration until a `cancel` in the same
/// conversation ends it. A search with `:max-depth` ≥ 1 goes on to the DFs federated with this
/// one (df_federation.h).

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "core/recent_set.h"
#include "platform/agent.h"
#include "platform/agent_management.h"
#include "platform/df_federation.h"

namespace coral::platform {

/// The platform's DF. Created by the Platform in its main container.
class DfAgent : public Agent {
 protected:
  void setup() override;
  void take_down() override;

 private:
  void handle_request(const acl::AclMessage& request);
  void handle_subscribe(const acl::AclMessage& subscribe);
  void handle_cancel(const acl::AclMessage& cancel);
  void search(const acl::AclMessage& request, const ManagementAction& parsed,
              const DfAgentDescription& tpl, const SearchConstraints& constraints);
  // Subscriptions by "<subscriber name> <conversation-id>".
  std::map<std::string, std::uint64_t> subscriptions_;
  core::RecentSet search_ids_;  ///< the search-ids served
  std::uint64_t searches_ = 0;
  // The conversations open federated searches wait on.
  std::shared_ptr<std::set<std::string>> federated_ = std::make_shared<std::set<std::string>>();
};

}  // namespace coral::platform
