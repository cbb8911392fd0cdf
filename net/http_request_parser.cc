#include "net/http_request_parser.h"

#include <algorithm>
#include <charconv>

#include "core/error.h"

namespace coral::net {
namespace {

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

bool equals_ignore_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [](char x, char y) { return lower(x) == lower(y); });
}

bool starts_with_ignore_case(std::string_view text, std::string_view prefix) {
  return text.size() >= prefix.size() && equals_ignore_case(text.substr(0, prefix.size()), prefix);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// RFC 9110 §5.6.2: tchar.
bool is_token_char(char c) {
  if ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) return true;
  return std::string_view("!#$%&'*+-.^_`|~").find(c) != std::string_view::npos;
}

bool is_token(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), is_token_char);
}

bool has_token(std::string_view list, std::string_view token) {
  while (!list.empty()) {
    size_t comma = list.find(',');
    if (equals_ignore_case(trim(list.substr(0, comma)), token)) return true;
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return false;
}

// The offset just past the blank line that ends a head in `head`, searching from `from`.
std::size_t head_end(std::string_view head, std::size_t from) {
  for (std::size_t i = head.find('\n', from); i != std::string_view::npos;
       i = head.find('\n', i + 1)) {
    if (i + 1 < head.size() && head[i + 1] == '\n') return i + 2;
    if (i + 2 < head.size() && head[i + 1] == '\r' && head[i + 2] == '\n') return i + 3;
  }
  return std::string_view::npos;
}

std::string shown(std::string_view text, std::size_t most = 60) {
  std::string out;
  for (char c : text.substr(0, most)) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
      out += '?';
    else
      out += c;
  }
  return text.size() > most ? out + "…" : out;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  c = lower(c);
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::string percent_decode(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '+') {
      out += ' ';
    } else if (text[i] == '%') {
      int hi = i + 2 < text.size() ? hex_value(text[i + 1]) : -1;
      int lo = i + 2 < text.size() ? hex_value(text[i + 2]) : -1;
      if (hi < 0 || lo < 0)
        throw core::Error("malformed %-escape in the query \"" + shown(text) + "\"",
                          "write % as %25");
      out += static_cast<char>(hi * 16 + lo);
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

std::string_view HttpRequest::header(std::string_view name) const {
  for (const auto& [n, v] : headers)
    if (equals_ignore_case(n, name)) return v;
  return {};
}

bool HttpRequest::has_header(std::string_view name) const {
  return std::any_of(headers.begin(), headers.end(),
                     [&](const auto& h) { return equals_ignore_case(h.first, name); });
}

bool HttpRequest::wants_close() const {
  std::string_view connection = header("Connection");
  if (has_token(connection, "close")) return true;
  return minor_version == 0 && !has_token(connection, "keep-alive");
}

std::vector<std::pair<std::string, std::string>> parse_query(std::string_view query) {
  std::vector<std::pair<std::string, std::string>> out;
  while (!query.empty()) {
    std::size_t amp = query.find('&');
    std::string_view pair = query.substr(0, amp);
    if (!pair.empty()) {
      std::size_t eq = pair.find('=');
      out.emplace_back(percent_decode(pair.substr(0, eq)),
                       eq == std::string_view::npos ? "" : percent_decode(pair.substr(eq + 1)));
    }
    if (amp == std::string_view::npos) break;
    query.remove_prefix(amp + 1);
  }
  return out;
}

void HttpRequestParser::reset() {
  state_ = State::kIdle;
  head_.clear();
  request_ = {};
  body_left_ = 0;
  expects_continue_ = false;
  error_status_ = 0;
  error_.clear();
}

std::size_t HttpRequestParser::fail(int status, std::string what, std::size_t consumed) {
  state_ = State::kError;
  error_status_ = status;
  error_ = std::move(what);
  return consumed;
}

std::size_t HttpRequestParser::feed(std::string_view data) {
  std::size_t used = 0;
  if (state_ == State::kIdle) {
    while (used < data.size() && (data[used] == '\r' || data[used] == '\n')) ++used;
    if (used == data.size()) return used;
    state_ = State::kHead;
  }
  if (state_ == State::kHead) {
    const std::size_t search_from = head_.size() >= 3 ? head_.size() - 3 : 0;
    // Room for the longest head allowed plus its blank line, so the limit is exact.
    const std::size_t room =
        limits_.max_header_bytes + 4 - std::min(head_.size(), limits_.max_header_bytes + 4);
    const std::size_t take = std::min(data.size() - used, room);
    head_.append(data.substr(used, take));
    const std::size_t end = head_end(head_, search_from);
    if (end == std::string::npos) {
      used += take;
      if (head_.find('\n') == std::string::npos && head_.size() > limits_.max_request_line)
        return fail(
            414, "request line longer than " + std::to_string(limits_.max_request_line) + " bytes",
            used);
      if (head_.size() > limits_.max_header_bytes)
        return fail(
            431,
            "request headers longer than " + std::to_string(limits_.max_header_bytes) + " bytes",
            used);
      return used;
    }
    used += take - (head_.size() - end);
    head_.resize(end);
    if (!parse_head()) return used;
    head_.clear();
    head_.shrink_to_fit();
    if (body_left_ == 0) {
      state_ = State::kComplete;
      return used;
    }
    request_.body.reserve(std::min<std::size_t>(body_left_, 64 << 10));
    state_ = State::kBody;
  }
  if (state_ == State::kBody) {
    const std::size_t take = std::min(data.size() - used, body_left_);
    request_.body.append(data.substr(used, take));
    used += take;
    body_left_ -= take;
    if (body_left_ == 0) state_ = State::kComplete;
  }
  return used;
}

bool HttpRequestParser::parse_head() {
  std::string_view head = head_;
  std::vector<std::string_view> lines;
  while (!head.empty()) {
    std::size_t nl = head.find('\n');
    std::string_view line = head.substr(0, nl);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (nl == std::string_view::npos) break;
    head.remove_prefix(nl + 1);
  }
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  if (lines.empty()) return fail(400, "empty request", 0), false;
  if (lines[0].size() > limits_.max_request_line)
    return fail(414,
                "request line longer than " + std::to_string(limits_.max_request_line) + " bytes",
                0),
           false;
  if (!parse_request_line(lines[0])) return false;
  if (lines.size() - 1 > limits_.max_headers)
    return fail(431,
                "more than " + std::to_string(limits_.max_headers) + " header fields (" +
                    std::to_string(lines.size() - 1) + ")",
                0),
           false;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::string_view line = lines[i];
    if (line.front() == ' ' || line.front() == '\t')
      return fail(400, "folded header line \"" + shown(line) + "\" (RFC 9112 §5.2)", 0), false;
    std::size_t colon = line.find(':');
    std::string_view name = line.substr(0, colon);
    if (colon == std::string_view::npos || !is_token(name))
      return fail(400, "malformed header line \"" + shown(line) + "\"", 0), false;
    std::string_view value = trim(line.substr(colon + 1));
    if (std::any_of(value.begin(), value.end(),
                    [](char c) { return c == '\0' || c == '\r' || c == '\n'; }))
      return fail(400, "control character in header " + std::string(name), 0), false;
    request_.headers.emplace_back(std::string(name), std::string(value));
  }
  if (request_.has_header("Transfer-Encoding"))
    return fail(501,
                "Transfer-Encoding \"" + shown(request_.header("Transfer-Encoding")) +
                    "\" is not supported (send the body with a Content-Length)",
                0),
           false;
  bool have_length = false;
  std::size_t length = 0;
  for (const auto& [name, value] : request_.headers) {
    if (!equals_ignore_case(name, "Content-Length")) continue;
    std::size_t n = 0;
    auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    const bool digits = !value.empty() && std::all_of(value.begin(), value.end(),
                                                      [](char c) { return c >= '0' && c <= '9'; });
    if (digits && ec == std::errc::result_out_of_range)  // More than any limit can be.
      return fail(413,
                  "a body of " + shown(value) + " bytes is more than the " +
                      std::to_string(limits_.max_body_bytes) + "-byte limit",
                  0),
             false;
    if (value.empty() || ec != std::errc() || end != value.data() + value.size())
      return fail(400, "malformed Content-Length \"" + shown(value) + "\"", 0), false;
    if (have_length && n != length)
      return fail(400, "two different Content-Length headers", 0), false;
    have_length = true;
    length = n;
  }
  if (length > limits_.max_body_bytes)
    return fail(413,
                "a body of " + std::to_string(length) + " bytes is more than the " +
                    std::to_string(limits_.max_body_bytes) + "-byte limit",
                0),
           false;
  expects_continue_ = equals_ignore_case(request_.header("Expect"), "100-continue");
  body_left_ = length;
  return true;
}

bool HttpRequestParser::parse_request_line(std::string_view line) {
  std::size_t sp1 = line.find(' ');
  std::size_t sp2 = sp1 == std::string_view::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp2 == std::string_view::npos || line.find(' ', sp2 + 1) != std::string_view::npos)
    return fail(400, "malformed request line \"" + shown(line) + "\" (want METHOD TARGET HTTP/1.1)",
                0),
           false;
  std::string_view method = line.substr(0, sp1);
  std::string_view target = line.substr(sp1 + 1, sp2 - sp1 - 1);
  std::string_view version = line.substr(sp2 + 1);
  if (!is_token(method)) return fail(400, "malformed method \"" + shown(method) + "\"", 0), false;
  if (version.size() != 8 || version.substr(0, 5) != "HTTP/" || version[6] != '.' ||
      version[5] < '0' || version[5] > '9' || version[7] < '0' || version[7] > '9')
    return fail(400, "malformed HTTP version \"" + shown(version) + "\"", 0), false;
  if (version[5] != '1')
    return fail(505, "HTTP version " + std::string(version) + " is not supported (HTTP/1.x only)",
                0),
           false;
  request_.method = std::string(method);
  request_.target = std::string(target);
  request_.minor_version = version[7] - '0';
  return parse_target();
}

bool HttpRequestParser::parse_target() {
  std::string_view target = request_.target;
  if (target.empty() || std::any_of(target.begin(), target.end(), [](char c) {
        return static_cast<unsigned char>(c) <= 0x20 || static_cast<unsigned char>(c) >= 0x7f;
      }))
    return fail(400, "malformed request target \"" + shown(target) + "\"", 0), false;
  if (target == "*") {
    request_.path = "*";
    return true;
  }
  if (starts_with_ignore_case(target, "http://") || starts_with_ignore_case(target, "https://")) {
    target.remove_prefix(target.find("//") + 2);  // The absolute form: the authority goes.
    std::size_t end = target.find_first_of("/?");
    target = end == std::string_view::npos ? std::string_view("/") : target.substr(end);
    if (target.front() == '?') {
      request_.path = "/";
      request_.query = std::string(target.substr(1));
      return true;
    }
  }
  if (target.front() != '/')
    return fail(400, "request target \"" + shown(target) + "\" is neither a path nor an http URL",
                0),
           false;
  std::size_t question = target.find('?');
  request_.path = std::string(target.substr(0, question));
  if (question != std::string_view::npos) request_.query = std::string(target.substr(question + 1));
  return true;
}

}  // namespace coral::net
