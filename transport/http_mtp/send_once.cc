#include "transport/http_mtp/send_once.h"

#include <unistd.h>

#include <future>

#include "platform/behaviour.h"
#include "platform/platform.h"

namespace coral::transport::http_mtp {

namespace {

// Sends the message at setup, then waits (a timed behaviour, no thread blocked) for the first
// message that answers it, or the deadline.
class SendOnceAgent : public platform::Agent {
 public:
  SendOnceAgent(acl::AclMessage message, std::chrono::milliseconds timeout,
                std::promise<std::optional<acl::AclMessage>>& result)
      : message_(std::move(message)), timeout_(timeout), result_(result) {}

 protected:
  void setup() override {
    const std::string conversation = message_.conversation_id;
    const std::string reply_with = message_.reply_with;
    send(message_);
    const auto deadline = clock().now() + timeout_;
    add_behaviour(std::make_unique<platform::LambdaCyclic>(
        [this, conversation, reply_with, deadline](platform::Behaviour& b) {
          if (answered_) return b.block();
          while (auto m = receive()) {
            if (m->conversation_id == conversation || m->in_reply_to == reply_with)
              return answer(std::move(*m));
          }
          if (b.now() >= deadline) return answer(std::nullopt);
          b.block_until(deadline);
        }));
  }

 private:
  void answer(std::optional<acl::AclMessage> reply) {
    answered_ = true;
    result_.set_value(std::move(reply));
  }
  acl::AclMessage message_;
  std::chrono::milliseconds timeout_;
  std::promise<std::optional<acl::AclMessage>>& result_;
  bool answered_ = false;
};

}  // namespace

SendOnceResult send_once(acl::AclMessage message, const SendOnceOptions& options) {
  std::promise<std::optional<acl::AclMessage>> reply;  // Outlives the agent that fulfils it.
  auto future = reply.get_future();
  platform::PlatformOptions po;
  po.name = options.platform;
  po.scheduler.threads = 1;
  platform::Platform platform(po);
  HttpMtp mtp(platform, options.endpoint, options.mtp);
  mtp.start();
  platform.add_transport(mtp.transport());

  SendOnceResult result;
  result.address = mtp.address();
  acl::AgentId sender = platform.make_aid(options.sender);
  sender.addresses = {result.address};  // Where the peer sends its answer.
  message.sender = sender;
  const std::string id = options.sender + "-" + std::to_string(::getpid());
  if (message.conversation_id.empty()) message.conversation_id = id;
  if (message.reply_with.empty()) message.reply_with = id + "-r1";
  platform.create_agent<SendOnceAgent>(options.sender, std::move(message), options.timeout, reply);
  result.reply = future.get();
  mtp.stop();
  return result;
}

}  // namespace coral::transport::http_mtp
