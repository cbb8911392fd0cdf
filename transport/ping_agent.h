#pragma once
/// \file
/// The `ping` agent that every main container hosts, as JADE's PingAgent: a `request` whose
/// content is `ping` gets `inform` `pong`, any other request `refuse`, any other act
/// `not-understood`; so any peer, JADE included, can check that it reaches the platform.

#include "platform/agent.h"

namespace coral::transport {

/// Answers ping requests.
class PingAgent : public platform::Agent {
 protected:
  void setup() override;
};

}  // namespace coral::transport
