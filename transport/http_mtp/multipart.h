#pragma once
/// \file
/// The multipart/mixed body of a FIPA HTTP MTP request (SC00084): a preamble, part one
/// `application/xml` (the envelope), part two `application/text` (the ACL payload), framed by
/// `--boundary` lines that end in CRLF (bare LF accepted when reading).

#include <string>
#include <string_view>

namespace coral::transport::http_mtp {

/// The two parts of a message body.
struct MultipartBody {
  std::string envelope;
  std::string payload;
};

/// The boundary parameter of a `multipart/mixed ; boundary="…"` Content-Type; throws
/// core::Error when the type is not multipart/mixed or has no boundary.
std::string boundary_of(std::string_view content_type);
/// The Content-Type header coral sends for `boundary` (JADE's spelling).
std::string content_type_for(std::string_view boundary);
/// Builds the body, as JADE does (preamble, CRLF framing).
std::string build_multipart(std::string_view boundary, std::string_view envelope_xml,
                            std::string_view payload);
/// Splits a body into envelope and payload; throws core::Error naming what is missing.
MultipartBody parse_multipart(std::string_view boundary, std::string_view body);

}  // namespace coral::transport::http_mtp
