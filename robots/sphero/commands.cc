#include "robots/sphero/commands.h"

#include <charconv>
#include <functional>
#include <map>

#include "core/error.h"

namespace coral::robots::sphero {
namespace {

std::uint8_t u8(int value, const char* what, int lo = 0, int hi = 255) {
  core::require(value >= lo && value <= hi,
                std::string("Sphero ") + what + " " + std::to_string(value) + " is out of range",
                "expected " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<std::uint8_t>(value);
}

void push_u16(Bytes& data, int value, const char* what, int hi = 65535) {
  core::require(value >= 0 && value <= hi,
                std::string("Sphero ") + what + " " + std::to_string(value) + " is out of range",
                "expected 0.." + std::to_string(hi));
  data.push_back(static_cast<std::uint8_t>(value >> 8));
  data.push_back(static_cast<std::uint8_t>(value & 0xFF));
}

Command make(std::uint8_t did, std::uint8_t cid, Bytes data = {}) {
  Command c;
  c.did = did;
  c.cid = cid;
  c.data = std::move(data);
  return c;
}

int parse_int(const std::string& name, const std::string& text) {
  int value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    first += 2;
    base = 16;
  }
  const auto [end, ec] = std::from_chars(first, last, value, base);
  core::require(ec == std::errc() && end == last && first != last,
                "sphero " + name + ": '" + text + "' is not an integer",
                "write decimal numbers, or hex with a 0x prefix");
  return value;
}

struct Spec {
  std::string usage;
  std::size_t min_args, max_args;
  std::function<Command(const std::vector<int>&)> build;
};

const std::map<std::string, Spec>& specs() {
  static const std::map<std::string, Spec> table = {
      {"ping", {"ping", 0, 0, [](auto&) { return ping(); }}},
      {"version", {"version", 0, 0, [](auto&) { return version(); }}},
      {"roll",
       {"roll SPEED HEADING [STATE]", 2, 3,
        [](const std::vector<int>& a) {
          return roll(a[0], a[1],
                      static_cast<RollState>(a.size() > 2 ? u8(a[2], "roll state", 0, 2) : 1));
        }}},
      {"stop", {"stop", 0, 0, [](auto&) { return stop(); }}},
      {"heading",
       {"heading DEG", 1, 1, [](const std::vector<int>& a) { return set_heading(a[0]); }}},
      {"rgb",
       {"rgb R G B [FLAG]", 3, 4,
        [](const std::vector<int>& a) {
          return set_rgb_led(a[0], a[1], a[2], a.size() > 3 ? a[3] : 1);
        }}},
      {"backled",
       {"backled B", 1, 1, [](const std::vector<int>& a) { return set_back_led(a[0]); }}},
      {"stabilization",
       {"stabilization 0|1", 1, 1,
        [](const std::vector<int>& a) {
          return set_stabilization(u8(a[0], "stabilization", 0, 1) == 1);
        }}},
      {"rotation-rate",
       {"rotation-rate R", 1, 1,
        [](const std::vector<int>& a) { return set_rotation_rate(a[0]); }}},
      {"raw-motors",
       {"raw-motors LMODE LPOWER RMODE RPOWER", 4, 4,
        [](const std::vector<int>& a) { return set_raw_motors(a[0], a[1], a[2], a[3]); }}},
      {"inactivity-timeout",
       {"inactivity-timeout S", 1, 1,
        [](const std::vector<int>& a) { return set_inactivity_timeout(a[0]); }}},
      {"power-state", {"power-state", 0, 0, [](auto&) { return get_power_state(); }}},
      {"sleep",
       {"sleep WAKE MACRO LINE", 3, 3,
        [](const std::vector<int>& a) { return sleep(a[0], a[1], a[2]); }}},
  };
  return table;
}

}  // namespace

Command ping() { return make(kDeviceCore, core_cid::kPing); }
Command version() { return make(kDeviceCore, core_cid::kVersion); }

Command roll(int speed, int heading, RollState state) {
  Bytes data = {u8(speed, "roll speed")};
  push_u16(data, heading, "roll heading", 359);
  data.push_back(static_cast<std::uint8_t>(state));
  return make(kDeviceSphero, sphero_cid::kRoll, std::move(data));
}

Command stop() { return roll(0, 0, RollState::kStop); }

Command set_heading(int degrees) {
  Bytes data;
  push_u16(data, degrees, "heading", 359);
  return make(kDeviceSphero, sphero_cid::kSetHeading, std::move(data));
}

Command set_rgb_led(int red, int green, int blue, int flag) {
  const std::uint8_t f = u8(flag, "LED flag", 0, 1);
  return make(kDeviceSphero, sphero_cid::kSetRgbLed,
              {u8(red, "red"), u8(green, "green"), u8(blue, "blue"),
               static_cast<std::uint8_t>(f == 0 ? 1 : f)});
}

Command set_back_led(int brightness) {
  return make(kDeviceSphero, sphero_cid::kSetBackLed, {u8(brightness, "back LED brightness")});
}

Command set_stabilization(bool on) {
  return make(kDeviceSphero, sphero_cid::kSetStabilization,
              {static_cast<std::uint8_t>(on ? 1 : 0)});
}

Command set_rotation_rate(int rate) {
  return make(kDeviceSphero, sphero_cid::kSetRotationRate, {u8(rate, "rotation rate")});
}

Command set_raw_motors(int left_mode, int left_power, int right_mode, int right_power) {
  return make(kDeviceSphero, sphero_cid::kSetRawMotors,
              {u8(left_mode, "left motor mode", 0, 4), u8(left_power, "left motor power"),
               u8(right_mode, "right motor mode", 0, 4), u8(right_power, "right motor power")});
}

Command set_inactivity_timeout(int seconds) {
  Bytes data;
  push_u16(data, seconds, "inactivity timeout");
  return make(kDeviceCore, core_cid::kSetInactivityTimeout, std::move(data));
}

Command get_power_state() { return make(kDeviceCore, core_cid::kGetPowerState); }

Command sleep(int wake, int macro, int line) {
  Bytes data;
  push_u16(data, wake, "sleep wake time");
  data.push_back(u8(macro, "sleep macro"));
  push_u16(data, line, "sleep orbBasic line");
  return make(kDeviceCore, core_cid::kSleep, std::move(data));
}

Command raw(std::uint8_t did, std::uint8_t cid, Bytes data) {
  core::require(data.size() <= kMaxCommandData,
                "Sphero raw command data of " + std::to_string(data.size()) + " bytes is too long",
                "at most 254 bytes");
  return make(did, cid, std::move(data));
}

Command command_from_words(const std::string& name, const std::vector<std::string>& args) {
  if (name == "raw") {
    core::require(args.size() >= 2, "sphero raw needs DID and CID",
                  "raw DID CID [DATA…], all hex bytes");
    Bytes bytes;
    for (const auto& a : args) {
      const Bytes b = from_hex(a);
      bytes.insert(bytes.end(), b.begin(), b.end());
    }
    core::require(bytes.size() >= 2, "sphero raw needs DID and CID",
                  "raw DID CID [DATA…], all hex bytes");
    return raw(bytes[0], bytes[1], Bytes(bytes.begin() + 2, bytes.end()));
  }
  const auto it = specs().find(name);
  if (it == specs().end()) {
    throw core::Error("unknown Sphero command '" + name + "'", "one of:\n" + command_usage());
  }
  const Spec& spec = it->second;
  core::require(args.size() >= spec.min_args && args.size() <= spec.max_args,
                "sphero " + name + " takes " +
                    (spec.min_args == spec.max_args
                         ? std::to_string(spec.min_args)
                         : std::to_string(spec.min_args) + " to " + std::to_string(spec.max_args)) +
                    " argument(s), got " + std::to_string(args.size()),
                "usage: " + spec.usage);
  std::vector<int> values;
  for (const auto& a : args) values.push_back(parse_int(name, a));
  return spec.build(values);
}

std::string command_usage() {
  std::string text;
  for (const auto& [name, spec] : specs()) text += "  " + spec.usage + "\n";
  text += "  raw DID CID [DATA...]   (hex bytes)\n";
  return text;
}

}  // namespace coral::robots::sphero
