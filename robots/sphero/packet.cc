#include "robots/sphero/packet.h"

#include <cctype>
#include <cstdio>

#include "core/error.h"

namespace coral::robots::sphero {
namespace {

std::string hex_byte(std::uint8_t b) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02X", b);
  return text;
}

std::string describe(std::span<const std::uint8_t> packet) {
  return "packet '" + to_hex(packet) + "'";
}

void check_checksum(std::span<const std::uint8_t> packet) {
  const auto body = packet.subspan(2, packet.size() - 3);
  const std::uint8_t expected = checksum(body);
  const std::uint8_t got = packet.back();
  core::require(expected == got, "Sphero " + describe(packet) + ": bad checksum " + hex_byte(got),
                "expected " + hex_byte(expected));
}

// head + data, with room for the checksum.
Bytes assemble(const Bytes& head, const Bytes& data) {
  Bytes packet;
  packet.reserve(head.size() + data.size() + 1);
  for (std::uint8_t b : head) packet.push_back(b);
  for (std::uint8_t b : data) packet.push_back(b);
  return packet;
}

}  // namespace

std::uint8_t checksum(std::span<const std::uint8_t> bytes) {
  unsigned sum = 0;
  for (std::uint8_t b : bytes) sum += b;
  return static_cast<std::uint8_t>(~sum & 0xFF);
}

Bytes encode(const Command& command) {
  core::require(command.sop2 >= 0xFC,
                "Sphero command SOP2 " + hex_byte(command.sop2) + " is not a command SOP2",
                "use 0xFC..0xFF: bit 0 asks for an answer, bit 1 resets the inactivity timer");
  core::require(
      command.data.size() <= kMaxCommandData,
      "Sphero command data of " + std::to_string(command.data.size()) + " bytes is too long",
      "at most 254 bytes");
  const Bytes packet_head = {kSop1,       command.sop2,
                             command.did, command.cid,
                             command.seq, static_cast<std::uint8_t>(command.data.size() + 1)};
  Bytes packet = assemble(packet_head, command.data);
  packet.push_back(checksum(std::span(packet).subspan(2)));
  return packet;
}

Bytes encode(const Response& response) {
  core::require(
      response.data.size() <= kMaxCommandData,
      "Sphero response data of " + std::to_string(response.data.size()) + " bytes is too long");
  const Bytes packet_head = {kSop1, kSop2Response, response.mrsp, response.seq,
                             static_cast<std::uint8_t>(response.data.size() + 1)};
  Bytes packet = assemble(packet_head, response.data);
  packet.push_back(checksum(std::span(packet).subspan(2)));
  return packet;
}

Bytes encode(const AsyncMessage& message) {
  core::require(
      message.data.size() <= 0xFFFE,
      "Sphero asynchronous data of " + std::to_string(message.data.size()) + " bytes is too long");
  const std::size_t dlen = message.data.size() + 1;
  const Bytes packet_head = {kSop1, kSop2Async, message.id, static_cast<std::uint8_t>(dlen >> 8),
                             static_cast<std::uint8_t>(dlen & 0xFF)};
  Bytes packet = assemble(packet_head, message.data);
  packet.push_back(checksum(std::span(packet).subspan(2)));
  return packet;
}

Bytes encode(const Message& message) {
  return std::visit([](const auto& m) { return encode(m); }, message);
}

Command decode_command(std::span<const std::uint8_t> packet) {
  core::require(packet.size() >= 7, "Sphero command " + describe(packet) + " is too short",
                "a command has at least 7 bytes: FF SOP2 DID CID SEQ DLEN CHK");
  core::require(packet[0] == kSop1, "Sphero command " + describe(packet) + ": SOP1 is " +
                                        hex_byte(packet[0]) + ", not 0xFF");
  core::require(packet[1] >= 0xFC, "Sphero command " + describe(packet) + ": SOP2 " +
                                       hex_byte(packet[1]) + " is not a command SOP2 (0xFC..0xFF)");
  const std::size_t dlen = packet[5];
  core::require(dlen >= 1 && packet.size() == 6 + dlen,
                "Sphero command " + describe(packet) + ": DLEN " + std::to_string(dlen) +
                    " disagrees with the packet length " + std::to_string(packet.size()),
                "DLEN = data bytes + 1");
  check_checksum(packet);
  Command c;
  c.sop2 = packet[1];
  c.did = packet[2];
  c.cid = packet[3];
  c.seq = packet[4];
  c.data.assign(packet.begin() + 6, packet.end() - 1);
  return c;
}

Message decode_message(std::span<const std::uint8_t> packet) {
  core::require(packet.size() >= 6, "Sphero " + describe(packet) + " is too short",
                "a response has at least 6 bytes (FF FF MRSP SEQ DLEN CHK), an async message 6");
  core::require(packet[0] == kSop1,
                "Sphero " + describe(packet) + ": SOP1 is " + hex_byte(packet[0]) + ", not 0xFF");
  if (packet[1] == kSop2Response) {
    const std::size_t dlen = packet[4];
    core::require(dlen >= 1 && packet.size() == 5 + dlen,
                  "Sphero response " + describe(packet) + ": DLEN " + std::to_string(dlen) +
                      " disagrees with the packet length " + std::to_string(packet.size()),
                  "DLEN = data bytes + 1");
    check_checksum(packet);
    return Response{packet[2], packet[3], Bytes(packet.begin() + 5, packet.end() - 1)};
  }
  if (packet[1] == kSop2Async) {
    core::require(packet.size() >= 6, "Sphero async " + describe(packet) + " is too short");
    const std::size_t dlen = (std::size_t{packet[3]} << 8) | packet[4];
    core::require(dlen >= 1 && packet.size() == 5 + dlen,
                  "Sphero async message " + describe(packet) + ": DLEN " + std::to_string(dlen) +
                      " disagrees with the packet length " + std::to_string(packet.size()),
                  "DLEN = data bytes + 1");
    check_checksum(packet);
    return AsyncMessage{packet[2], Bytes(packet.begin() + 5, packet.end() - 1)};
  }
  throw core::Error("Sphero " + describe(packet) + ": SOP2 " + hex_byte(packet[1]) +
                    " is neither a response (0xFF) nor an asynchronous message (0xFE)");
}

std::string to_hex(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  std::string text;
  text.reserve(bytes.size() * 3);
  for (std::uint8_t b : bytes) {
    if (!text.empty()) text += ' ';
    text += kDigits[b >> 4];
    text += kDigits[b & 0x0F];
  }
  return text;
}

Bytes from_hex(const std::string& text) {
  Bytes bytes;
  std::size_t i = 0;
  auto digit = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == ' ' || c == ',' || c == ':' || c == '\t' || c == '\n') {
      ++i;
      continue;
    }
    if (c == '0' && i + 1 < text.size() && (text[i + 1] == 'x' || text[i + 1] == 'X')) i += 2;
    const int hi = i < text.size() ? digit(text[i]) : -1;
    const int lo = i + 1 < text.size() ? digit(text[i + 1]) : -1;
    if (hi < 0 || lo < 0) {
      throw core::Error("bad hex byte at character " + std::to_string(i + 1) + " of '" + text + "'",
                        "write bytes as pairs of hex digits, e.g. 'FF FF 00 05 01 F9'");
    }
    bytes.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
    i += 2;
  }
  return bytes;
}

std::string response_code_name(std::uint8_t mrsp) {
  switch (mrsp) {
    case 0x00:
      return "OK";
    case 0x01:
      return "EGEN";
    case 0x02:
      return "ECHKSUM";
    case 0x03:
      return "EFRAG";
    case 0x04:
      return "EBAD_CMD";
    case 0x05:
      return "EUNSUPP";
    case 0x06:
      return "EBAD_MSG";
    case 0x07:
      return "EPARAM";
    case 0x08:
      return "EEXEC";
    case 0x09:
      return "EBAD_DID";
    case 0x0A:
      return "MEM_BUSY";
    case 0x0B:
      return "BAD_PASSWORD";
    case 0x31:
      return "POWER_NOGOOD";
    case 0x32:
      return "PAGE_ILLEGAL";
    case 0x33:
      return "FLASH_FAIL";
    case 0x34:
      return "MA_CORRUPT";
    case 0x35:
      return "MSG_TIMEOUT";
    default:
      return "unknown";
  }
}

std::string async_id_name(std::uint8_t id) {
  switch (id) {
    case 0x01:
      return "power notification";
    case 0x02:
      return "level 1 diagnostic";
    case 0x03:
      return "sensor data streaming";
    case 0x04:
      return "config block contents";
    case 0x05:
      return "pre-sleep warning";
    case 0x06:
      return "macro markers";
    case 0x07:
      return "collision detected";
    case 0x08:
      return "orbBasic print";
    case 0x09:
      return "orbBasic error (ASCII)";
    case 0x0A:
      return "orbBasic error (binary)";
    case 0x0B:
      return "self level result";
    case 0x0C:
      return "gyro axis limit exceeded";
    default:
      return "unknown";
  }
}

void MessageParser::feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void MessageParser::drop_front(std::size_t count) {
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(count));
}

std::optional<Message> MessageParser::next() {
  for (;;) {
    // Find a start of packet: FF followed by FF or FE.
    std::size_t start = 0;
    while (start < buffer_.size() &&
           !(buffer_[start] == kSop1 &&
             (start + 1 >= buffer_.size() || buffer_[start + 1] == kSop2Response ||
              buffer_[start + 1] == kSop2Async))) {
      ++start;
    }
    if (start > 0) {
      skipped_ += start;
      drop_front(start);
    }
    if (buffer_.size() < 5) return std::nullopt;
    const bool async = buffer_[1] == kSop2Async;
    const std::size_t dlen = async ? ((std::size_t{buffer_[3]} << 8) | buffer_[4]) : buffer_[4];
    if (dlen == 0) {
      ++malformed_;
      last_error_ = "Sphero packet with DLEN 0";
      drop_front(1);
      continue;
    }
    const std::size_t total = 5 + dlen;
    if (buffer_.size() < total) return std::nullopt;
    try {
      Message m = decode_message(std::span(buffer_).first(total));
      drop_front(total);
      return m;
    } catch (const core::Error& e) {
      ++malformed_;
      last_error_ = e.what();
      drop_front(1);  // resynchronize on the next start byte
    }
  }
}

}  // namespace coral::robots::sphero
