#pragma once
/// \file
/// One message to any FIPA platform over the HTTP MTP, and its first reply — what JADE's
/// DummyAgent does by hand, for `coral acl send`: a temporary platform with an ACC, one agent
/// that sends the message (its AID carrying the ACC's address, so that the peer can answer) and
/// waits, as a timed behaviour on the platform clock, for the first message that answers it
/// (same conversation-id, or in-reply-to its reply-with).

#include <chrono>
#include <optional>
#include <string>

#include "acl/acl_message.h"
#include "transport/http_mtp/http_mtp.h"

namespace coral::transport::http_mtp {

/// Where the temporary platform listens and how long it waits.
struct SendOnceOptions {
  /// The platform's name (the sender is `sender@<platform>`).
  std::string platform = "coral-cli";
  /// The agent that sends.
  std::string sender = "sender";
  /// The ACC; port 0 = any free port.
  Endpoint endpoint{"127.0.0.1", 0};
  /// How long to wait for the first reply.
  std::chrono::milliseconds timeout{10000};
  /// The MTP's knobs: TLS of the ACC (the reply comes back to it) and of the sender.
  HttpMtpOptions mtp;
};

/// What came back.
struct SendOnceResult {
  /// The first reply (a failure from this platform's MTS when the peer could not be reached).
  std::optional<acl::AclMessage> reply;
  /// The ACC address the sender gave.
  std::string address;
};

/// Sends `message` (sender, conversation-id and reply-with are filled in when empty) and waits
/// for its first reply; no reply within the timeout → `reply` empty. Throws core::Error when
/// the ACC cannot listen.
SendOnceResult send_once(acl::AclMessage message, const SendOnceOptions& options = {});

}  // namespace coral::transport::http_mtp
