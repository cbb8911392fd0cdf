#pragma once
/// \file
/// Topic layout and message framing of the MQTT v5 container transport (see README.md here).
///
/// Topics, for platform P and container C (names never hold '/', '+', '#' or white space):
///   coral/P/inbox/C/SRC   frames for agents hosted by C, published by container SRC (QoS 1);
///                         C subscribes to coral/P/inbox/C/+ in a persistent session.
///   coral/P/status/C      retained status of C: "online <incarnation> <agent>…", replaced by
///                         its last will "offline <incarnation>" when C dies.
/// A frame is one line "CORAL/1 <receiver-name>…\n" (the envelope: the receivers on C this copy
/// is for) followed by the message in the FIPA string representation (SC00070).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "acl/acl_message.h"

namespace coral::transport::mqtt {

/// The frame magic that starts every message payload.
inline constexpr std::string_view kFrameMagic = "CORAL/1";

/// A decoded frame: the receivers it is meant for, and the message.
struct Frame {
  std::vector<std::string> receivers;
  acl::AclMessage message;
};

/// Encodes `message` for `receivers` (full agent names).
std::string encode_frame(const acl::AclMessage& message, const std::vector<std::string>& receivers);
/// Decodes a frame; throws core::Error naming what is wrong (magic, envelope, ACL offset).
Frame decode_frame(std::string_view payload);

/// True when `name` can be one level of a topic (non-empty, no '/', '+', '#', space, control).
bool is_topic_safe(std::string_view name);
/// Throws core::Error naming `what` unless `name` is topic-safe.
void require_topic_safe(std::string_view name, const std::string& what);

/// coral/P/inbox/C/SRC.
std::string inbox_topic(std::string_view platform, std::string_view container,
                        std::string_view source);
/// coral/P/inbox/C/+ (what C subscribes to).
std::string inbox_filter(std::string_view platform, std::string_view container);
/// coral/P/status/C.
std::string status_topic(std::string_view platform, std::string_view container);
/// coral/P/status/+.
std::string status_filter(std::string_view platform);
/// The last level of a topic ("" if it has none).
std::string_view last_level(std::string_view topic);

/// A container's status as published on its status topic.
struct ContainerStatus {
  bool online = false;
  std::uint64_t incarnation = 0;
  /// Full names of the agents it hosts (online only).
  std::vector<std::string> agents;
};

/// "online <incarnation> <agent>…" or "offline <incarnation>".
std::string encode_status(const ContainerStatus& status);
/// Parses a status; throws core::Error naming the fault.
ContainerStatus decode_status(std::string_view payload);

}  // namespace coral::transport::mqtt
