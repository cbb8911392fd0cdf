#include "robots/sphero/robot_responder.h"

#include "core/error.h"
#include "robots/sphero/commands.h"

namespace coral::robots::sphero {

std::vector<Command> RobotResponder::feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  std::vector<Command> done;
  for (;;) {
    std::size_t start = 0;
    while (start < buffer_.size() && !(buffer_[start] == kSop1 && (start + 1 >= buffer_.size() ||
                                                                   buffer_[start + 1] >= 0xFC))) {
      ++start;
    }
    if (start > 0) {
      ++malformed_;
      buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start));
    }
    if (buffer_.size() < 6) break;
    const std::size_t total = 6 + std::size_t{buffer_[5]};
    if (buffer_[5] == 0) {
      ++malformed_;
      buffer_.erase(buffer_.begin());
      continue;
    }
    if (buffer_.size() < total) break;
    try {
      Command c = decode_command(std::span(buffer_).first(total));
      received_.push_back(c);
      done.push_back(std::move(c));
    } catch (const core::Error&) {
      ++malformed_;
      if (buffer_[1] & kSop2AnswerBit)
        errors_.push_back(Response{0x02, buffer_[4], {}});  // ECHKSUM
    }
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(total));
  }
  return done;
}

std::optional<Response> RobotResponder::answer(const Command& c) const {
  if (!c.wants_answer()) return std::nullopt;
  Response r{0x00, c.seq, {}};
  if (c.did == kDeviceCore) {
    switch (c.cid) {
      case core_cid::kPing:
      case core_cid::kSleep:
      case core_cid::kSetInactivityTimeout:
      case core_cid::kSetPowerNotification:
        return r;
      case core_cid::kVersion:  // record 2, model SPRK+, hardware 7, main app 3.59, bootloader 4.1,
                                // API 1.0
        r.data = {0x02, 0x07, 0x07, 0x03, 0x3B, 0x41, 0x33, 0x04, 0x01, 0x00};
        return r;
      case core_cid::kGetPowerState:  // record 1, OK, 4.10 V, 12 charges, 600 s since the last
        r.data = {0x01, 0x02, 0x01, 0x9A, 0x00, 0x0C, 0x02, 0x58};
        return r;
      default:
        break;
    }
  } else if (c.did == kDeviceSphero) {
    switch (c.cid) {
      case sphero_cid::kSetHeading:
      case sphero_cid::kSetStabilization:
      case sphero_cid::kSetRotationRate:
      case sphero_cid::kConfigureCollisions:
      case sphero_cid::kSetRgbLed:
      case sphero_cid::kSetBackLed:
      case sphero_cid::kRoll:
      case sphero_cid::kSetRawMotors:
        return r;
      default:
        break;
    }
  }
  r.mrsp = 0x04;  // EBAD_CMD
  return r;
}

std::vector<Response> RobotResponder::take_error_responses() {
  std::vector<Response> out;
  out.swap(errors_);
  return out;
}

}  // namespace coral::robots::sphero
