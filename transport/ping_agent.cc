#include "transport/ping_agent.h"

#include "platform/behaviour.h"

namespace coral::transport {
namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\n' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\n' || s.back() == '\t'))
    s.remove_suffix(1);
  return s;
}

class PingBehaviour : public platform::CyclicBehaviour {
 public:
  explicit PingBehaviour(platform::Agent& agent) : agent_(agent) {}
  void action() override {
    auto message = agent_.receive();
    if (!message) {
      block();
      return;
    }
    // Never answer an answer: that could loop between two ping agents.
    if (message->performative == acl::Performative::kNotUnderstood ||
        message->performative == acl::Performative::kFailure || !message->sender)
      return;
    acl::AclMessage reply;
    if (message->performative != acl::Performative::kRequest) {
      reply = message->create_reply(acl::Performative::kNotUnderstood);
      reply.content = "(unexpected-act " + std::string(acl::to_string(message->performative)) + ")";
    } else if (trimmed(message->content) == "ping") {
      reply = message->create_reply(acl::Performative::kInform);
      reply.content = "pong";
    } else {
      reply = message->create_reply(acl::Performative::kRefuse);
      reply.content = "(unsupported-value content)";
    }
    reply.sender = agent_.aid();
    agent_.send(std::move(reply));
  }

 private:
  platform::Agent& agent_;
};

}  // namespace

void PingAgent::setup() { add_behaviour(std::make_unique<PingBehaviour>(*this)); }

}  // namespace coral::transport
