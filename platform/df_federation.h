#pragma once
/// \file
/// DF federation (FIPA SC00023 §6.2.2, §6.3: search-constraints `:max-depth`, `:search-id`; as
/// JADE's DF does it): a DF whose directory holds other DFs — descriptions whose first service is
/// of type `fipa-df`, with an address that reaches them — passes a search with max-depth ≥ 1 on
/// to each of them, with max-depth one less, max-results less what it found itself and one
/// search-id for the whole search, and answers with its own results followed by theirs (each
/// agent once), within max-results. A DF answers a search-id it has served before with `failure`
/// `(internal-error "search-id already served")`, which is how two DFs federated both ways end a
/// loop. A federated DF that does not answer by the deadline (the request's reply-by, else
/// kFederationTimeout), or cannot be reached, adds nothing.
///
/// Two DFs federate both ways when each holds the other's description (df_description): the
/// remote one's registered in this directory, and this DF registered in the remote one by a
/// RemoteDfRegistration in the DF agent (`coral platform main --federate`).
///
/// FederatedSearch is the behaviour of one such search, in the DF agent; it waits only as timed
/// blocks on the platform clock.

#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "acl/acl_message.h"
#include "acl/message_template.h"
#include "platform/agent_management.h"
#include "platform/behaviour.h"
#include "platform/df_directory.h"
#include "platform/remote_df.h"

namespace coral::platform {

class Platform;

/// The service type of a DF in a directory.
inline constexpr const char* kDfServiceType = "fipa-df";
/// How long a federated search waits for the other DFs when the request has no reply-by.
inline constexpr std::chrono::seconds kFederationTimeout{5};

/// The DFs of `directory` to pass a search on to: every description whose first service is of
/// type fipa-df, but `self`.
std::vector<acl::AgentId> federated_dfs(DfDirectory& directory, const std::string& self);

/// A description of the DF `df` (with an address that reaches it) as a federated DF: a `fipa-df`
/// service named after it.
DfAgentDescription df_description(const acl::AgentId& df);

/// Federates `platform`'s DF with `remote` both ways: `remote` is registered in this directory
/// as a fipa-df (said through `on_event` when it is held already), and the returned behaviour,
/// for the DF agent to run, keeps this DF registered in the remote one (its lines to `on_event`;
/// `on_finished` once it has ended after deregister()). Call it on the DF agent's thread.
std::unique_ptr<RemoteDfRegistration> federate(Platform& platform, const acl::AgentId& remote,
                                               std::function<void(const std::string&)> on_event,
                                               std::function<void()> on_finished);

/// One search passed on to the federated DFs; answers `request` once every DF has answered or
/// the deadline passed.
class FederatedSearch : public Behaviour {
 public:
  struct Search {
    acl::AclMessage request;                  ///< the search as it came
    acl::SlExpression action;                 ///< its (action …) term, echoed in the answer
    DfAgentDescription tpl;                   ///< the template
    SearchConstraints forwarded;              ///< max-depth − 1, max-results left, the search-id
    int max_results = 0;                      ///< of the whole answer (< 0: no limit)
    std::vector<DfAgentDescription> results;  ///< this DF's own
  };
  /// `open` holds the conversation ids every open search of the DF waits on (the DF's own loop
  /// leaves their answers to them, and takes a late one).
  FederatedSearch(Search search, std::vector<acl::AgentId> dfs, Clock::duration timeout,
                  std::shared_ptr<std::set<std::string>> open);

  void action() override;
  bool done() override { return finished_; }

 private:
  void start();
  void take(const acl::AclMessage& answer);
  void reply();

  Search search_;
  std::vector<acl::AgentId> dfs_;
  Clock::duration timeout_;
  std::shared_ptr<std::set<std::string>> open_;
  Clock::time_point deadline_{};
  std::set<std::string> waiting_;  ///< conversation ids not answered yet
  std::set<std::string> names_;    ///< the agents in the results so far
  bool started_ = false, finished_ = false;
};

}  // namespace coral::platform
