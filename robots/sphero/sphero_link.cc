#include "robots/sphero/sphero_link.h"

#include <algorithm>

#include "core/error.h"

namespace coral::robots::sphero {

SpheroLink::SpheroLink(sim::Clock& clock, LinkConfig config) : clock_(clock), config_(config) {
  core::require(config_.max_write >= 1, "Sphero link write size must be at least 1 byte");
}

std::uint8_t SpheroLink::send(Command command) {
  std::lock_guard lock(send_mutex_);
  if (last_send_) clock_.sleep_until(*last_send_ + config_.command_interval);
  command.seq = next_seq_++;
  const Bytes packet = encode(command);
  last_send_ = clock_.now();
  for (std::size_t i = 0; i < packet.size(); i += config_.max_write) {
    write(std::span(packet).subspan(i, std::min(config_.max_write, packet.size() - i)));
  }
  return command.seq;
}

sim::SimTime SpheroLink::next_send() const {
  std::lock_guard lock(send_mutex_);
  return last_send_ ? *last_send_ + config_.command_interval : sim::SimTime(0);
}

std::optional<Message> SpheroLink::receive(sim::SimTime timeout) {
  {
    std::lock_guard lock(stash_mutex_);
    if (!stash_.empty()) {
      Message m = std::move(stash_.front());
      stash_.pop_front();
      return m;
    }
  }
  return receive_message(timeout);
}

Response SpheroLink::request(Command command, sim::SimTime timeout) {
  core::require(
      command.wants_answer(),
      "Sphero request with SOP2 " + std::to_string(command.sop2) + " asks for no response",
      "set SOP2 bit 0 (e.g. 0xFF)");
  const std::uint8_t did = command.did, cid = command.cid;
  const std::uint8_t seq = send(std::move(command));
  const sim::SimTime deadline = clock_.now() + timeout;
  for (;;) {
    const sim::SimTime now = clock_.now();
    if (now >= deadline) break;
    std::optional<Message> m = receive_message(deadline - now);
    if (!m) break;
    if (const auto* r = std::get_if<Response>(&*m); r && r->seq == seq) return *r;
    std::lock_guard lock(stash_mutex_);
    stash_.push_back(std::move(*m));
  }
  throw core::Error("Sphero command " + std::to_string(did) + "/" + std::to_string(cid) + " (seq " +
                        std::to_string(seq) + ") got no response within " +
                        std::to_string(sim::seconds(timeout)) + " s",
                    "is the robot awake, connected and in range?");
}

}  // namespace coral::robots::sphero
