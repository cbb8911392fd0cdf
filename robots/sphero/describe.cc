#include "robots/sphero/describe.h"

#include <cstdio>

#include "core/error.h"

namespace coral::robots::sphero {
namespace {

int u16(const Bytes& d, std::size_t i) { return (d[i] << 8) | d[i + 1]; }
int s16(const Bytes& d, std::size_t i) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(u16(d, i)));
}

std::string power_state_name(int state) {
  switch (state) {
    case 1:
      return "charging";
    case 2:
      return "OK";
    case 3:
      return "low";
    case 4:
      return "critical";
    default:
      return "unknown";
  }
}

core::Json payload_json(const Response& r, ResponseKind kind) {
  const Bytes& d = r.data;
  if (kind == ResponseKind::kVersion) {
    core::require(d.size() >= 8,
                  "Sphero version response has " + std::to_string(d.size()) + " data bytes",
                  "expected at least 8");
    core::Json v = {{"record_version", d[0]},    {"model", d[1]},
                    {"hardware", d[2]},          {"main_app_version", d[3]},
                    {"main_app_revision", d[4]}, {"bootloader", d[5]},
                    {"orbbasic", d[6]},          {"macro", d[7]}};
    if (d.size() >= 10) {
      v["api_major"] = d[8];
      v["api_minor"] = d[9];
    }
    return v;
  }
  if (kind == ResponseKind::kPowerState) {
    core::require(d.size() == 8,
                  "Sphero power-state response has " + std::to_string(d.size()) + " data bytes",
                  "expected 8");
    return {{"record_version", d[0]},
            {"state", power_state_name(d[1])},
            {"battery_volts", u16(d, 2) / 100.0},
            {"charges", u16(d, 4)},
            {"seconds_since_charge", u16(d, 6)}};
  }
  return nullptr;
}

core::Json payload_json(const AsyncMessage& m) {
  if (m.id == 0x01) {
    core::require(m.data.size() == 1,
                  "Sphero power notification has " + std::to_string(m.data.size()) + " data bytes",
                  "expected 1");
    return {{"state", power_state_name(m.data[0])}};
  }
  if (m.id == 0x07) {
    const CollisionReport c = parse_collision(m.data);
    return {{"x", c.x},
            {"y", c.y},
            {"z", c.z},
            {"axis", c.axis},
            {"x_magnitude", c.x_magnitude},
            {"y_magnitude", c.y_magnitude},
            {"speed", c.speed},
            {"timestamp_ms", c.timestamp_ms}};
  }
  if (m.id == 0x02 || m.id == 0x08 || m.id == 0x09) {
    return {{"text", std::string(m.data.begin(), m.data.end())}};
  }
  return nullptr;
}

}  // namespace

ResponseKind response_kind_from_name(const std::string& name) {
  if (name.empty()) return ResponseKind::kUnknown;
  if (name == "version") return ResponseKind::kVersion;
  if (name == "power-state") return ResponseKind::kPowerState;
  throw core::Error("unknown response kind '" + name + "'", "use version or power-state");
}

CollisionReport parse_collision(const Bytes& d) {
  core::require(d.size() == 16,
                "Sphero collision message has " + std::to_string(d.size()) + " data bytes",
                "expected 16");
  CollisionReport c;
  c.x = s16(d, 0);
  c.y = s16(d, 2);
  c.z = s16(d, 4);
  c.axis = d[6];
  c.x_magnitude = s16(d, 7);
  c.y_magnitude = s16(d, 9);
  c.speed = d[11];
  c.timestamp_ms = (std::uint32_t{d[12]} << 24) | (std::uint32_t{d[13]} << 16) |
                   (std::uint32_t{d[14]} << 8) | d[15];
  return c;
}

Bytes collision_data(const CollisionReport& c) {
  Bytes d;
  auto put16 = [&d](int v) {
    const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(v));
    d.push_back(static_cast<std::uint8_t>(u >> 8));
    d.push_back(static_cast<std::uint8_t>(u & 0xFF));
  };
  put16(c.x);
  put16(c.y);
  put16(c.z);
  d.push_back(static_cast<std::uint8_t>(c.axis));
  put16(c.x_magnitude);
  put16(c.y_magnitude);
  d.push_back(static_cast<std::uint8_t>(c.speed));
  for (int shift = 24; shift >= 0; shift -= 8)
    d.push_back(static_cast<std::uint8_t>(c.timestamp_ms >> shift));
  return d;
}

core::Json describe_json(const Message& message, ResponseKind kind) {
  if (const auto* r = std::get_if<Response>(&message)) {
    core::Json out = {{"kind", "response"},
                      {"seq", r->seq},
                      {"mrsp", r->mrsp},
                      {"code", response_code_name(r->mrsp)},
                      {"data", to_hex(r->data)}};
    if (core::Json p = payload_json(*r, kind); !p.is_null()) out["payload"] = p;
    return out;
  }
  const auto& m = std::get<AsyncMessage>(message);
  core::Json out = {
      {"kind", "async"}, {"id", m.id}, {"name", async_id_name(m.id)}, {"data", to_hex(m.data)}};
  if (core::Json p = payload_json(m); !p.is_null()) out["payload"] = p;
  return out;
}

std::string describe_text(const Message& message, ResponseKind kind) {
  const core::Json j = describe_json(message, kind);
  char head[96];
  std::string text;
  if (j["kind"] == "response") {
    std::snprintf(head, sizeof head, "response seq %d: %s (0x%02X)", j["seq"].get<int>(),
                  j["code"].get<std::string>().c_str(), j["mrsp"].get<int>());
  } else {
    std::snprintf(head, sizeof head, "async 0x%02X %s", j["id"].get<int>(),
                  j["name"].get<std::string>().c_str());
  }
  text = head;
  const std::string data = j["data"];
  text += data.empty() ? ", no data" : ", data " + data;
  if (j.contains("payload")) {
    for (const auto& [key, value] : j["payload"].items())
      text += ", " + key + " " + (value.is_string() ? value.get<std::string>() : value.dump());
  }
  return text;
}

}  // namespace coral::robots::sphero
