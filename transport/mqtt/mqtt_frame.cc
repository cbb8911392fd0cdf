#include "transport/mqtt/mqtt_frame.h"

#include <charconv>

#include "acl/string_codec.h"
#include "core/error.h"

namespace coral::transport::mqtt {
namespace {

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    size_t start = i;
    while (i < line.size() && line[i] != ' ') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

}  // namespace

std::string encode_frame(const acl::AclMessage& message,
                         const std::vector<std::string>& receivers) {
  std::string out;
  append_frame(message, receivers, out);
  return out;
}

void append_frame(const acl::AclMessage& message, const std::vector<std::string>& receivers,
                  std::string& out) {
  thread_local std::string body;  // Reused: a batch appends many frames.
  body.clear();
  acl::serialize_message(message, body);
  out += kFrameMagic;
  out += ' ';
  out += std::to_string(body.size());
  for (const auto& r : receivers) {
    out += ' ';
    out += r;
  }
  out += '\n';
  out += body;
}

DecodedPayload decode_payload(std::string_view payload) {
  DecodedPayload result;
  if (payload.empty()) {
    result.errors.push_back("MQTT payload: empty (expected \"CORAL/2 <length> <receiver>…\\n\")");
    return result;
  }
  size_t at = 0;
  for (int index = 1; at < payload.size(); ++index) {
    std::string where =
        "MQTT frame " + std::to_string(index) + " (byte " + std::to_string(at) + ")";
    size_t newline = payload.find('\n', at);
    if (newline == std::string_view::npos) {
      result.errors.push_back(where +
                              ": no envelope line (expected \"CORAL/2 <length> <receiver>…\\n\")");
      break;
    }
    auto words = split_words(payload.substr(at, newline - at));
    if (words.empty() || words.front() != kFrameMagic) {
      result.errors.push_back(where + ": envelope does not start with " + std::string(kFrameMagic));
      break;
    }
    size_t length = 0;
    if (words.size() < 2 ||
        std::from_chars(words[1].data(), words[1].data() + words[1].size(), length).ptr !=
            words[1].data() + words[1].size()) {
      result.errors.push_back(where + ": envelope has no message length");
      break;
    }
    if (length > payload.size() - newline - 1) {
      result.errors.push_back(where + ": message length " + std::to_string(length) +
                              " runs past the payload's end (" +
                              std::to_string(payload.size() - newline - 1) + " bytes left)");
      break;
    }
    std::string_view body = payload.substr(newline + 1, length);
    at = newline + 1 + length;
    if (words.size() < 3) {
      result.errors.push_back(where + ": envelope names no receiver");
      continue;
    }
    Frame frame;
    for (size_t i = 2; i < words.size(); ++i) frame.receivers.emplace_back(words[i]);
    try {
      frame.message = acl::parse_message(body);
    } catch (const std::exception& e) {
      result.errors.push_back(where + ": ACL message after the envelope: " + e.what());
      continue;
    }
    result.frames.push_back(std::move(frame));
  }
  return result;
}

Frame decode_frame(std::string_view payload) {
  DecodedPayload decoded = decode_payload(payload);
  if (!decoded.errors.empty()) throw core::Error(decoded.errors.front());
  if (decoded.frames.size() != 1)
    throw core::Error("MQTT payload: " + std::to_string(decoded.frames.size()) +
                      " frames where one was expected");
  return std::move(decoded.frames.front());
}

bool is_topic_safe(std::string_view name) {
  if (name.empty()) return false;
  for (unsigned char c : name) {
    if (c <= 0x20 || c == 0x7f || c == '/' || c == '+' || c == '#' || c == '(' || c == ')' ||
        c == '"' || c == '@')
      return false;
  }
  return true;
}

void require_topic_safe(std::string_view name, const std::string& what) {
  core::require(is_topic_safe(name), what + " \"" + std::string(name) + "\" is not valid",
                "use letters, digits, '-', '_' or '.'");
}

std::string inbox_topic(std::string_view platform, std::string_view container,
                        std::string_view source) {
  return "coral/" + std::string(platform) + "/inbox/" + std::string(container) + "/" +
         std::string(source);
}

std::string inbox_filter(std::string_view platform, std::string_view container) {
  return inbox_topic(platform, container, "+");
}

std::string status_topic(std::string_view platform, std::string_view container) {
  return "coral/" + std::string(platform) + "/status/" + std::string(container);
}

std::string status_filter(std::string_view platform) { return status_topic(platform, "+"); }

std::string_view last_level(std::string_view topic) {
  size_t slash = topic.rfind('/');
  return slash == std::string_view::npos ? std::string_view() : topic.substr(slash + 1);
}

std::string encode_status(const ContainerStatus& status) {
  std::string out = status.online ? "online " : "offline ";
  out += std::to_string(status.incarnation);
  if (status.online)
    for (const auto& a : status.agents) out += " " + a;
  return out;
}

ContainerStatus decode_status(std::string_view payload) {
  auto words = split_words(payload);
  if (words.size() < 2 || (words[0] != "online" && words[0] != "offline"))
    throw core::Error("MQTT status: expected \"online|offline <incarnation> …\", got \"" +
                      std::string(payload.substr(0, 80)) + "\"");
  ContainerStatus status;
  status.online = words[0] == "online";
  auto [ptr, ec] =
      std::from_chars(words[1].data(), words[1].data() + words[1].size(), status.incarnation);
  if (ec != std::errc() || ptr != words[1].data() + words[1].size())
    throw core::Error("MQTT status: incarnation \"" + std::string(words[1]) + "\" is not a number");
  for (size_t i = 2; i < words.size(); ++i) status.agents.emplace_back(words[i]);
  return status;
}

}  // namespace coral::transport::mqtt
