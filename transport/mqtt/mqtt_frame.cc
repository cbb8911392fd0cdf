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
  std::string out(kFrameMagic);
  for (const auto& r : receivers) {
    out += ' ';
    out += r;
  }
  out += '\n';
  acl::serialize_message(message, out);
  return out;
}

Frame decode_frame(std::string_view payload) {
  size_t newline = payload.find('\n');
  if (newline == std::string_view::npos)
    throw core::Error("MQTT frame: no envelope line (expected \"CORAL/1 <receiver>…\\n\")");
  auto words = split_words(payload.substr(0, newline));
  if (words.empty() || words.front() != kFrameMagic)
    throw core::Error("MQTT frame: envelope does not start with CORAL/1");
  if (words.size() < 2) throw core::Error("MQTT frame: envelope names no receiver");
  Frame frame;
  for (size_t i = 1; i < words.size(); ++i) frame.receivers.emplace_back(words[i]);
  try {
    frame.message = acl::parse_message(payload.substr(newline + 1));
  } catch (const std::exception& e) {
    throw core::Error(std::string("MQTT frame: ACL message after the envelope: ") + e.what());
  }
  return frame;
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
  auto [ptr, ec] = std::from_chars(words[1].data(), words[1].data() + words[1].size(),
                                   status.incarnation);
  if (ec != std::errc() || ptr != words[1].data() + words[1].size())
    throw core::Error("MQTT status: incarnation \"" + std::string(words[1]) + "\" is not a number");
  for (size_t i = 2; i < words.size(); ++i) status.agents.emplace_back(words[i]);
  return status;
}

}  // namespace coral::transport::mqtt
