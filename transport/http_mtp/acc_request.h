#pragma once
/// \file
/// What the ACC reads from one POST (SC00084/SC00085): the multipart/mixed body's XML envelope and
/// its ACL payload in the string representation, checked against each other. Apart from the
/// server and the platform, so that the fuzz target (fuzz/http_mtp_request_fuzz.cc) reads
/// requests exactly as the ACC does.

#include <string>
#include <string_view>
#include <variant>

#include "acl/acl_message.h"
#include "transport/http_mtp/envelope.h"

namespace coral::transport::http_mtp {

/// The outcome of handling one POST body.
struct AccResponse {
  int status = 200;
  std::string message;
};

/// A POST the ACC can deliver.
struct AccPost {
  Envelope envelope;
  acl::AclMessage message;
};

/// Reads a POST body with its Content-Type: the post, or the answer refusing it — 415 for a
/// Content-Type that is not multipart with a boundary, 400 naming what is wrong otherwise (MIME
/// framing, envelope, acl-representation other than fipa.acl.rep.string.std, a payload-length
/// that does not match, an ACL message that does not parse). Never throws for any input.
std::variant<AccPost, AccResponse> read_acc_post(std::string_view content_type,
                                                 std::string_view body);

}  // namespace coral::transport::http_mtp
