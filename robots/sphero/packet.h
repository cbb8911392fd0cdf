#pragma once
/// \file
/// The Sphero API v1 wire format (SPEC §6.2): commands `FF SOP2 DID CID SEQ DLEN data… CHK`,
/// simple responses `FF FF MRSP SEQ DLEN data… CHK` and asynchronous messages
/// `FF FE ID DLEN_hi DLEN_lo data… CHK`. DLEN counts the data bytes plus the checksum; CHK is the
/// bitwise NOT of the byte sum from the byte after SOP2 to the last data byte, mod 256. Every
/// decoder checks the start bytes, the length and the checksum and throws `core::Error` naming
/// what was wrong.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace coral::robots::sphero {

using Bytes = std::vector<std::uint8_t>;

/// First start byte of every packet.
inline constexpr std::uint8_t kSop1 = 0xFF;
/// SOP2 of the official SDK: reply wanted (bit 0) and reset the inactivity timer (bit 1).
inline constexpr std::uint8_t kSop2Default = 0xFF;
/// SOP2 of a simple response (and of a command's upper nibble).
inline constexpr std::uint8_t kSop2Response = 0xFF;
/// SOP2 of an asynchronous message.
inline constexpr std::uint8_t kSop2Async = 0xFE;
/// SOP2 bit 0: the robot answers the command with a simple response.
inline constexpr std::uint8_t kSop2AnswerBit = 0x01;
/// SOP2 bit 1: the command resets the robot's inactivity timer.
inline constexpr std::uint8_t kSop2ResetTimeoutBit = 0x02;
/// Most data bytes a command or response can carry (DLEN is one byte and counts the checksum).
inline constexpr std::size_t kMaxCommandData = 254;

/// A command to the robot. `sop2` must be 0xFC..0xFF (bits 0 and 1 are the flags).
struct Command {
  std::uint8_t sop2 = kSop2Default;
  std::uint8_t did = 0;  ///< virtual device id: 0x00 core, 0x02 Sphero
  std::uint8_t cid = 0;  ///< command id within the device
  std::uint8_t seq = 0;  ///< sequence number echoed by the response
  Bytes data;

  /// True when SOP2 asks for a simple response.
  bool wants_answer() const { return (sop2 & kSop2AnswerBit) != 0; }
  bool operator==(const Command&) const = default;
};

/// A simple response: the message response code and the sequence number of the command answered.
struct Response {
  std::uint8_t mrsp = 0;  ///< 0x00 = OK; see `response_code_name`
  std::uint8_t seq = 0;
  Bytes data;
  bool operator==(const Response&) const = default;
};

/// An asynchronous message (power notification, collision, sensor stream, …).
struct AsyncMessage {
  std::uint8_t id = 0;  ///< see `async_id_name`
  Bytes data;
  bool operator==(const AsyncMessage&) const = default;
};

/// Anything the robot sends.
using Message = std::variant<Response, AsyncMessage>;

/// The checksum of `bytes`: bitwise NOT of their sum, mod 256.
std::uint8_t checksum(std::span<const std::uint8_t> bytes);

/// The packet of `command`; throws `core::Error` for a SOP2 outside 0xFC..0xFF or too much data.
Bytes encode(const Command& command);
/// The packet of a simple response (what a robot, or a stand-in for one, sends).
Bytes encode(const Response& response);
/// The packet of an asynchronous message (data up to 65534 bytes).
Bytes encode(const AsyncMessage& message);
/// The packet of either kind of message.
Bytes encode(const Message& message);

/// Parses exactly one command packet (what a robot receives); throws `core::Error` if malformed.
Command decode_command(std::span<const std::uint8_t> packet);
/// Parses exactly one response or asynchronous message; throws `core::Error` if malformed
/// (bad start bytes, a length that disagrees with the packet, a bad checksum, trailing bytes).
Message decode_message(std::span<const std::uint8_t> packet);

/// Upper-case hex bytes separated by single spaces ("FF FF 00 01 00 01 FD").
std::string to_hex(std::span<const std::uint8_t> bytes);
/// Parses hex bytes: pairs of hex digits, optionally separated by spaces, commas or colons, each
/// optionally prefixed by 0x. Throws `core::Error` naming the offending text.
Bytes from_hex(const std::string& text);

/// The name of a message response code ("OK", "EBAD_CMD", …) or "unknown".
std::string response_code_name(std::uint8_t mrsp);
/// The name of an asynchronous message id ("power notification", "collision", …) or "unknown".
std::string async_id_name(std::uint8_t id);

/// Reassembles messages from a byte stream that arrives in pieces (BLE notifications carry at
/// most 20 bytes). Bytes that cannot start a packet and packets with a bad checksum or length are
/// skipped and counted; parsing resynchronizes on the next start byte.
class MessageParser {
 public:
  /// Appends received bytes.
  void feed(std::span<const std::uint8_t> bytes);
  /// The next complete message, or nothing until more bytes arrive.
  std::optional<Message> next();
  /// Packets rejected so far (bad checksum, impossible length, bad SOP2).
  std::size_t malformed() const { return malformed_; }
  /// Bytes discarded while searching for a start of packet.
  std::size_t skipped_bytes() const { return skipped_; }
  /// The error message of the last rejected packet (empty if none).
  const std::string& last_error() const { return last_error_; }
  /// Bytes buffered but not yet part of a complete message.
  std::size_t pending() const { return buffer_.size(); }

 private:
  void drop_front(std::size_t count);
  Bytes buffer_;
  std::size_t malformed_ = 0;
  std::size_t skipped_ = 0;
  std::string last_error_;
};

}  // namespace coral::robots::sphero
