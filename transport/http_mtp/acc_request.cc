#include "transport/http_mtp/acc_request.h"

#include "acl/string_codec.h"
#include "core/error.h"
#include "transport/http_mtp/multipart.h"

namespace coral::transport::http_mtp {

std::variant<AccPost, AccResponse> read_acc_post(std::string_view content_type,
                                                 std::string_view body) {
  AccPost post;
  try {
    std::string boundary;
    try {
      boundary = boundary_of(content_type);
    } catch (const core::Error& e) {
      return AccResponse{415, e.what()};
    }
    MultipartBody parts = parse_multipart(boundary, body);
    post.envelope = parse_envelope(parts.envelope);
    const Envelope& envelope = post.envelope;
    if (envelope.acl_representation != kStringRepresentation)
      return AccResponse{400, "acl-representation \"" + envelope.acl_representation +
                                  "\" is not supported (only fipa.acl.rep.string.std)"};
    if (envelope.payload_length && *envelope.payload_length != parts.payload.size())
      return AccResponse{400, "payload-length " + std::to_string(*envelope.payload_length) +
                                  " does not match the " + std::to_string(parts.payload.size()) +
                                  "-byte ACL part"};
    post.message = acl::parse_message(parts.payload);
  } catch (const std::exception& e) {
    return AccResponse{400, e.what()};
  }
  return post;
}

}  // namespace coral::transport::http_mtp
