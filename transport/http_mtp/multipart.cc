#include "transport/http_mtp/multipart.h"

#include <algorithm>
#include <cctype>
#include <vector>

#include "core/error.h"

namespace coral::transport::http_mtp {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// The position just after the line break that ends the line starting at `from`, or npos.
size_t after_line(std::string_view s, size_t from) {
  size_t nl = s.find('\n', from);
  return nl == std::string_view::npos ? nl : nl + 1;
}

}  // namespace

std::string boundary_of(std::string_view content_type) {
  std::string type = lower(content_type);
  if (type.find("multipart/mixed") == std::string::npos)
    throw core::Error("Content-Type \"" + std::string(content_type) + "\" is not multipart/mixed");
  size_t at = type.find("boundary=");
  if (at == std::string::npos)
    throw core::Error("Content-Type \"" + std::string(content_type) + "\" has no boundary");
  std::string_view rest = content_type.substr(at + 9);
  std::string boundary;
  if (!rest.empty() && rest.front() == '"') {
    size_t end = rest.find('"', 1);
    if (end == std::string_view::npos) throw core::Error("Content-Type: unterminated boundary");
    boundary = std::string(rest.substr(1, end - 1));
  } else {
    size_t end = rest.find_first_of(" ;\t");
    boundary = std::string(rest.substr(0, end));
  }
  if (boundary.empty() || boundary.size() > 70)
    throw core::Error("Content-Type: the boundary must have 1 to 70 characters");
  return boundary;
}

std::string content_type_for(std::string_view boundary) {
  return "multipart/mixed ; boundary=\"" + std::string(boundary) + "\"";
}

std::string build_multipart(std::string_view boundary, std::string_view envelope_xml,
                            std::string_view payload) {
  std::string b(boundary);
  std::string out = "This is not part of the MIME multipart encoded message.\r\n";
  out.reserve(out.size() + envelope_xml.size() + payload.size() + 4 * b.size() + 128);
  out += "--" + b + "\r\nContent-Type: application/xml\r\n\r\n";
  out += envelope_xml;
  out += "\r\n--" + b + "\r\nContent-Type: application/text\r\n\r\n";
  out += payload;
  out += "\r\n--" + b + "--\r\n";
  return out;
}

MultipartBody parse_multipart(std::string_view boundary, std::string_view body) {
  const std::string dash = "--" + std::string(boundary);
  // The first delimiter: at the start or at the start of a line.
  size_t pos = body.rfind(dash, 0) == 0 ? 0 : std::string_view::npos;
  if (pos == std::string_view::npos) {
    size_t at = body.find("\n" + dash);
    if (at == std::string_view::npos)
      throw core::Error("multipart body: no \"" + dash + "\" delimiter");
    pos = at + 1;
  }
  std::vector<std::string_view> parts;
  for (;;) {
    size_t line_end = after_line(body, pos);
    if (body.substr(pos + dash.size(), 2) == "--") break;  // Closing delimiter.
    if (line_end == std::string_view::npos)
      throw core::Error("multipart body: a delimiter is the last line (no closing \"" + dash +
                        "--\")");
    size_t next = body.find("\n" + dash, line_end - 1);
    if (next == std::string_view::npos)
      throw core::Error("multipart body: part " + std::to_string(parts.size() + 1) +
                        " is not closed by \"" + dash + "\"");
    size_t end =
        next > 0 && body[next - 1] == '\r' ? next - 1 : next;  // The CRLF belongs to the delimiter.
    parts.push_back(body.substr(line_end, end - std::min(end, line_end)));
    pos = next + 1;
    if (parts.size() > 16) throw core::Error("multipart body: more than 16 parts");
  }
  if (parts.size() < 2)
    throw core::Error("multipart body: " + std::to_string(parts.size()) +
                      " part(s); the envelope and the ACL payload are needed");
  MultipartBody result;
  for (size_t i = 0; i < 2; ++i) {
    std::string_view part = parts[i];
    size_t split = part.find("\r\n\r\n");
    size_t skip = 4;
    size_t lf = part.find("\n\n");
    if (lf != std::string_view::npos && (split == std::string_view::npos || lf < split)) {
      split = lf;
      skip = 2;
    }
    if (part.rfind("\r\n", 0) == 0) {
      split = 0;
      skip = 2;
    }  // No headers at all.
    else if (part.rfind('\n', 0) == 0) {
      split = 0;
      skip = 1;
    }
    if (split == std::string_view::npos)
      throw core::Error("multipart body: part " + std::to_string(i + 1) +
                        " has no blank line after its headers");
    std::string headers = lower(part.substr(0, split));
    std::string_view content = part.substr(split + skip);
    if (i == 0 && !headers.empty() && headers.find("xml") == std::string::npos)
      throw core::Error("multipart body: part 1 is not application/xml (the envelope)");
    (i == 0 ? result.envelope : result.payload) = std::string(content);
  }
  return result;
}

}  // namespace coral::transport::http_mtp
