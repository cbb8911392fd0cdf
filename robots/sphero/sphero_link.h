#pragma once
/// \file
/// `SpheroLink`: one connection to one Sphero, whatever carries it (the simulator, BLE). The base
/// class numbers commands (sequence 0, 1, …, 255, 0, … as the official SDK), keeps about 60 ms
/// between commands, splits packets into writes of at most 20 bytes, and matches responses to
/// requests; a link supplies the raw write and the raw receive.

#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <span>

#include "robots/sim/clock.h"
#include "robots/sphero/packet.h"

namespace coral::robots::sphero {

/// Timing and framing of a link (defaults: SPEC §6.2).
struct LinkConfig {
  sim::SimTime command_interval = sim::milliseconds(60);  ///< least time between two commands
  std::size_t max_write = 20;                             ///< bytes per write (one BLE ATT write)
};

/// A connection to one robot. Thread-safe: `send`/`request` from one thread, `receive` from it or
/// another.
class SpheroLink {
 public:
  /// Link timing on `clock` (which must outlive the link).
  SpheroLink(sim::Clock& clock, LinkConfig config);
  virtual ~SpheroLink() = default;
  SpheroLink(const SpheroLink&) = delete;
  SpheroLink& operator=(const SpheroLink&) = delete;

  /// Gives `command` the next sequence number, waits until the command interval since the last
  /// command has passed, and writes it. Returns the sequence number used.
  std::uint8_t send(Command command);
  /// The next response or asynchronous message, or nothing if none came within `timeout`.
  std::optional<Message> receive(sim::SimTime timeout);
  /// Sends `command` and waits up to `timeout` for its response (matched by sequence number;
  /// asynchronous messages that arrive meanwhile are kept for `receive`). Throws `core::Error` on
  /// a timeout, or when `command` does not ask for a response (SOP2 bit 0).
  Response request(Command command, sim::SimTime timeout = sim::milliseconds(1000));

  /// The earliest time at which send() does not wait for the command interval (a caller that
  /// must not block waits until then by other means, e.g. a timed behaviour).
  sim::SimTime next_send() const;
  /// The clock the link paces itself by.
  sim::Clock& clock() const { return clock_; }
  const LinkConfig& config() const { return config_; }
  /// Messages received that could not be parsed (see `MessageParser`).
  virtual std::size_t malformed() const = 0;

 protected:
  /// Writes one piece of at most `config().max_write` bytes.
  virtual void write(std::span<const std::uint8_t> piece) = 0;
  /// Waits up to `timeout` for the next parsed message from the robot.
  virtual std::optional<Message> receive_message(sim::SimTime timeout) = 0;

 private:
  sim::Clock& clock_;
  LinkConfig config_;
  mutable std::mutex send_mutex_;
  std::uint8_t next_seq_ = 0;
  std::optional<sim::SimTime> last_send_;
  std::mutex stash_mutex_;
  std::deque<Message> stash_;
};

}  // namespace coral::robots::sphero
