#pragma once
/// \file
/// Topic layout and message framing of the MQTT v5 container transport.
///
/// Topics, for platform P and container C (names never hold '/', '+', '#' or white space):
///   coral/P/inbox/C/SRC   frames for agents hosted by C, published by container SRC (QoS 1);
///                         C subscribes to coral/P/inbox/C/+ in a persistent session.
///   coral/P/status/C      retained status of C: "online <incarnation> <agent>…", replaced by
///                         its last will "offline <incarnation>" when C dies.
/// A payload holds one or more frames, back to back (a container batches the frames that queue
/// up while its previous publish to the same container awaits its PUBACK). A frame is one line
/// "CORAL/2 <length> <receiver-name>…\n" (the envelope: the byte length of the message that
/// follows and the receivers on C this copy is for), then the message in the FIPA string
/// representation (SC00070), exactly <length> bytes.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "acl/acl_message.h"

namespace coral::transport::mqtt {

/// Every publish and subscription (frames and statuses) is QoS 1: at least once, in order.
inline constexpr int kQos = 1;

/// The frame magic that starts every message payload.
inline constexpr std::string_view kFrameMagic = "CORAL/2";

/// A decoded frame: the receivers it is meant for, and the message.
struct Frame {
  std::vector<std::string> receivers;
  acl::AclMessage message;
};

/// Encodes `message` for `receivers` (full agent names) as one frame.
std::string encode_frame(const acl::AclMessage& message, const std::vector<std::string>& receivers);
/// Appends the frame to `out` (a batch being built).
void append_frame(const acl::AclMessage& message, const std::vector<std::string>& receivers,
                  std::string& out);

/// What a payload decodes to: its good frames in order, and one line per fault.
struct DecodedPayload {
  std::vector<Frame> frames;
  /// A frame whose message does not parse is skipped and named here; a broken envelope ends
  /// the payload (what follows cannot be delimited), also named here.
  std::vector<std::string> errors;
};
/// Decodes every frame of a payload.
DecodedPayload decode_payload(std::string_view payload);
/// Decodes a payload that must hold exactly one good frame; throws core::Error naming the
/// first fault (magic, length, envelope, ACL offset).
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
