// The Sphero v1 codec against the packets of the official Orbotix SDK (data/sphero_golden.json)
// and against malformed input.

#include <gtest/gtest.h>

#include <regex>

#include "core/error.h"
#include "core/json.h"
#include "robots/sphero/commands.h"
#include "robots/sphero/describe.h"
#include "robots/sphero/packet.h"

namespace coral::robots::sphero {
namespace {

core::Json golden() {
  return core::read_json_file(std::string(CORAL_DATA_DIR) + "/sphero_golden.json");
}

// The coral builder for one SDK call of the golden file, e.g. "roll(100, 90)".
Command command_for_call(const std::string& call) {
  static const std::regex pattern(R"(^(\w+)\((.*)\)$)");
  std::smatch m;
  if (!std::regex_match(call, m, pattern)) throw core::Error("unparsable call " + call);
  const std::string name = m[1];
  std::vector<int> args;
  std::string color;
  std::stringstream list(m[2].str());
  for (std::string a; std::getline(list, a, ',');) {
    a.erase(0, a.find_first_not_of(' '));
    if (!a.empty() && a[0] == '\'')
      color = a.substr(1, a.size() - 2);
    else if (!a.empty())
      args.push_back(std::stoi(a, nullptr, 0));
  }
  if (name == "ping") return ping();
  if (name == "version") return version();
  if (name == "roll")
    return args.size() > 2 ? roll(args[0], args[1], RollState(args[2])) : roll(args[0], args[1]);
  if (name == "stop") return stop();
  if (name == "setHeading") return set_heading(args[0]);
  if (name == "color" && color == "red") return set_rgb_led(255, 0, 0, 0);  // the SDK's flag 0 → 1
  if (name == "setBackLed") return set_back_led(args[0]);
  if (name == "getPowerState") return get_power_state();
  if (name == "sleep") return sleep(args[0], args[1], args[2]);
  throw core::Error("the test has no mapping for SDK call " + call);
}

TEST(SpheroGolden, EncoderReproducesEveryPacket) {
  const core::Json g = golden();
  ASSERT_GE(g["vectors"].size(), 9u);
  for (const auto& v : g["vectors"]) {
    SCOPED_TRACE(v["call"].get<std::string>());
    Command c = command_for_call(v["call"]);
    EXPECT_EQ(c.did, v["did"].get<int>());
    EXPECT_EQ(c.cid, v["cid"].get<int>());
    EXPECT_EQ(to_hex(c.data), v["data"].get<std::string>());
    EXPECT_EQ(c.sop2, v["sop2"].get<int>());  // the builders' default SOP2 is the SDK's
    c.seq = static_cast<std::uint8_t>(v["seq"].get<int>());
    const Bytes packet = encode(c);
    EXPECT_EQ(to_hex(packet), v["packet"].get<std::string>());
    EXPECT_EQ(decode_command(packet), c);  // and back
  }
}

TEST(SpheroGolden, ResponsesDecode) {
  const auto vectors = golden();  // a range-for over golden()["..."] would outlive the temporary
  for (const auto& r : vectors["responses"]) {
    const Message m = decode_message(from_hex(r["packet"]));
    if (r["kind"] == "sync") {
      const auto& resp = std::get<Response>(m);
      EXPECT_EQ(resp.mrsp, r["mrsp"].get<int>());
      EXPECT_EQ(resp.seq, r["seq"].get<int>());
      EXPECT_EQ(to_hex(resp.data), r["data"].get<std::string>());
    } else {
      const auto& async = std::get<AsyncMessage>(m);
      EXPECT_EQ(async.id, r["id"].get<int>());
      EXPECT_EQ(to_hex(async.data), r["data"].get<std::string>());
      EXPECT_EQ(describe_json(m)["payload"]["state"], "OK");
    }
    EXPECT_EQ(to_hex(encode(m)), r["packet"].get<std::string>());
  }
}

TEST(SpheroCodec, ChecksumIsNotOfSum) {
  const Bytes b = {0x02, 0x30, 0x03, 0x05, 0x64, 0x00, 0x5A, 0x01};
  EXPECT_EQ(checksum(b), 0x06);
  EXPECT_EQ(checksum(Bytes{}), 0xFF);
}

TEST(SpheroCodec, MalformedResponsesAreRejectedWithReason) {
  auto error_of = [](const std::string& hex) {
    try {
      decode_message(from_hex(hex));
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(error_of("FF FF 00 05 01 F8").find("bad checksum 0xF8"), std::string::npos);
  EXPECT_NE(error_of("FF FF 00 05 02 F9").find("DLEN 2 disagrees"), std::string::npos);
  EXPECT_NE(error_of("FF FF 00 05 01 F9 00").find("disagrees"), std::string::npos);
  EXPECT_NE(error_of("FF FF 00 05").find("too short"), std::string::npos);
  EXPECT_NE(error_of("FE FF 00 05 01 F9").find("SOP1"), std::string::npos);
  EXPECT_NE(error_of("FF 00 00 05 01 F9").find("SOP2 0x00"), std::string::npos);
  EXPECT_NE(error_of("FF FE 01 00 03 02 FA").find("disagrees"), std::string::npos);
  EXPECT_NE(error_of("FF FE 01 00 00 FA").find("DLEN 0"), std::string::npos);
  EXPECT_THROW(from_hex("FF G1"), core::Error);
  EXPECT_THROW(from_hex("FFF"), core::Error);
  EXPECT_EQ(from_hex("0xff,0x01:02"), (Bytes{0xFF, 0x01, 0x02}));
}

TEST(SpheroCodec, ParserReassemblesAndCountsMalformed) {
  const Bytes ok = encode(Response{0, 7, {0xAA}});
  const Bytes async =
      encode(AsyncMessage{0x07, collision_data({1, -2, 3, 1, 40, -50, 20, 123456})});
  Bytes bad = encode(Response{0, 8, {}});
  bad.back() ^= 0x55;
  Bytes stream = {0x00, 0x13};  // noise before the first packet
  for (const Bytes* p : std::vector<const Bytes*>{&ok, &bad, &async})
    stream.insert(stream.end(), p->begin(), p->end());
  MessageParser parser;
  std::vector<Message> got;
  for (std::size_t i = 0; i < stream.size(); i += 5) {  // pieces of 5 bytes, as BLE notifications
    parser.feed(std::span(stream).subspan(i, std::min<std::size_t>(5, stream.size() - i)));
    while (auto m = parser.next()) got.push_back(*m);
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(std::get<Response>(got[0]), (Response{0, 7, {0xAA}}));
  const CollisionReport c = parse_collision(std::get<AsyncMessage>(got[1]).data);
  EXPECT_EQ(c.y, -2);
  EXPECT_EQ(c.y_magnitude, -50);
  EXPECT_EQ(c.timestamp_ms, 123456u);
  EXPECT_EQ(parser.malformed(), 1u);
  EXPECT_NE(parser.last_error().find("checksum"), std::string::npos);
  EXPECT_GE(parser.skipped_bytes(), 2u);
  EXPECT_EQ(parser.pending(), 0u);
}

TEST(SpheroCommands, RangesAndDefaults) {
  EXPECT_THROW(roll(256, 0), core::Error);
  EXPECT_THROW(roll(20, 360), core::Error);
  EXPECT_THROW(set_rgb_led(0, 0, 300), core::Error);
  EXPECT_THROW(set_raw_motors(5, 0, 0, 0), core::Error);
  EXPECT_EQ(to_hex(set_rgb_led(1, 2, 3, 0).data), "01 02 03 01");
  EXPECT_EQ(to_hex(set_inactivity_timeout(600).data), "02 58");
  EXPECT_EQ(to_hex(sleep(300, 2, 10).data), "01 2C 02 00 0A");
  EXPECT_EQ(command_from_words("raw", {"02", "30", "14 00 5A 01"}), roll(20, 90));
  EXPECT_EQ(command_from_words("roll", {"20", "0x5A"}), roll(20, 90));
  EXPECT_THROW(command_from_words("roll", {"20"}), core::Error);
  EXPECT_THROW(command_from_words("roll", {"20", "abc"}), core::Error);
  EXPECT_THROW(command_from_words("fly", {}), core::Error);
  Command c = ping();
  c.sop2 = 0x10;
  EXPECT_THROW(encode(c), core::Error);
}

}  // namespace
}  // namespace coral::robots::sphero
