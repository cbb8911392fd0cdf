#pragma once
/// \file
/// Keeps an agent registered with another platform's DF — a JADE platform's df@PLATFORM over
/// the HTTP MTP, or another coral platform's — so that agents there which search their own
/// directory find it (issue 29; FIPA SC00023 §6.3). The agent's description carries its AID with
/// this platform's transport addresses, which is how the remote agents reach it.
///
/// The behaviour registers (a `register` request; `already-registered`, as after this agent's
/// restart under the same name, is answered with `modify`), then looks its registration up every
/// check_every (a `search` for its name). A DF that does not answer within answer_timeout is
/// unreachable: the behaviour goes on looking; once the DF answers a search without this agent
/// (its platform restarted and forgot it) it registers again. deregister() withdraws the
/// registration (at exit) and ends the behaviour when the DF answers or answer_timeout passes.
/// An answer it cannot read (not the SL of a search result) is answered `not-understood` naming
/// what is wrong, and the lookup is tried again later.
/// It waits only as timed blocks on the platform clock, never on its worker.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "acl/acl_message.h"
#include "acl/message_template.h"
#include "platform/behaviour.h"
#include "platform/df_directory.h"

namespace coral::platform {

struct RemoteDfOptions {
  /// The remote DF, with an address that reaches it (e.g. df@jadeplat, http://host:7778/acc).
  acl::AgentId df;
  /// What to register; an empty name is the agent's own AID.
  DfAgentDescription description;
  /// How often the registration is looked up (and a failed one tried again).
  Clock::duration check_every = std::chrono::seconds(3);
  /// A request the DF has not answered by then counts as unanswered.
  Clock::duration answer_timeout = std::chrono::seconds(5);
};

class RemoteDfRegistration : public Behaviour {
 public:
  /// `on_event` gets one line per change ("registered with df@P", "df@P does not answer", …),
  /// `on_finished` is called once the behaviour ends; both on the agent's thread.
  explicit RemoteDfRegistration(RemoteDfOptions options,
                                std::function<void(const std::string&)> on_event = {},
                                std::function<void()> on_finished = {});

  void action() override;
  bool done() override { return finished_.load(); }
  int on_end() override;

  /// Withdraws the registration; the behaviour ends once the DF answers (or answer_timeout
  /// passes), and its agent then destroys it: on_finished says when, and nothing may use the
  /// behaviour after that. Call it on the agent's thread (e.g. through Agent::post).
  void deregister();
  /// The remote DF holds the registration, as far as its last answer said (thread-safe).
  bool registered() const { return registered_.load(); }
  /// How many times the DF accepted a registration (thread-safe): 2 after a remote restart.
  std::uint64_t registrations() const { return registrations_.load(); }
  /// Requests sent to the DF so far (thread-safe).
  std::uint64_t requests() const { return requests_.load(); }
  /// The DF's answers to the requests of the registrations of `agent`: an agent whose other
  /// behaviours also read the DF's answers leaves these out.
  static acl::MessageTemplate answers_for(const acl::AgentId& agent);

 private:
  enum class Pending { kNone, kRegister, kModify, kSearch, kDeregister };
  void send(Pending what);
  void handle(const acl::AclMessage& reply);
  void handle_search(const acl::AclMessage& reply);
  void accepted();
  void retry_later(const std::string& why);
  void event(const std::string& line);
  const acl::AgentId& name() const { return options_.description.name; }

  RemoteDfOptions options_;
  std::function<void(const std::string&)> on_event_;
  std::function<void()> on_finished_;
  Pending pending_ = Pending::kNone;
  std::string conversation_, last_event_;
  Clock::time_point deadline_{}, next_{};
  bool reachable_ = true, withdrawing_ = false;
  std::uint64_t sequence_ = 0;
  std::atomic<bool> registered_{false}, finished_{false};
  std::atomic<std::uint64_t> registrations_{0}, requests_{0};
};

}  // namespace coral::platform
