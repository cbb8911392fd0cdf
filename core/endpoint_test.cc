#include "core/endpoint.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace coral::core {
namespace {

std::string error_of(void (*f)(std::string_view), std::string_view text) {
  try {
    f(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void host_port(std::string_view text) { parse_host_port(text); }
void broker(std::string_view text) { parse_broker_url(text); }

TEST(HostPort, SplitsAtTheLastColon) {
  const auto a = parse_host_port("127.0.0.1:8080");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 8080);
  EXPECT_EQ(a.to_string(), "127.0.0.1:8080");
  EXPECT_EQ(parse_host_port("localhost:0").port, 0);  // any free port
  EXPECT_EQ(parse_host_port("h:65535").port, 65535);
  EXPECT_EQ(parse_host_port("::1:80").host, "::1");
}

TEST(HostPort, RejectsWhatIsNotHostPort) {
  for (const char* text :
       {"localhost", "h:99999", "h:", ":80", "h:8o", "h:-1", "h:+80", "", "h:000000", "h: 80"}) {
    const auto error = error_of(host_port, text);
    EXPECT_NE(error.find("expected HOST:PORT"), std::string::npos) << text;
    EXPECT_NE(error.find("\"" + std::string(text) + "\""), std::string::npos) << text;
  }
  EXPECT_NO_THROW(parse_host_port("h:1", 1));
  EXPECT_THROW(parse_host_port("h:0", 1), Error);  // a port others must reach
  try {
    parse_host_port("h:0", 1);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("PORT 1 to 65535"), std::string::npos) << e.what();
  }
}

TEST(BrokerUrl, ReadsTheFourSchemes) {
  const auto a = parse_broker_url("tcp://127.0.0.1:1883");
  EXPECT_FALSE(a.tls);
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 1883);
  EXPECT_EQ(a.url(), "tcp://127.0.0.1:1883");
  EXPECT_EQ(parse_broker_url("mqtt://broker:1884").url(), "tcp://broker:1884");
  EXPECT_EQ(parse_broker_url("mqtts://broker").url(), "ssl://broker:8883");
  EXPECT_EQ(parse_broker_url("ssl://broker:8884/").url(), "ssl://broker:8884");
  EXPECT_EQ(parse_broker_url("tcp://broker").port, 1883);
  EXPECT_TRUE(parse_broker_url("ssl://b:1").tls);
}

TEST(BrokerUrl, RejectsOtherUrls) {
  for (const auto& [text, says] :
       std::vector<std::pair<std::string, std::string>>{{"http://x", "starts with no tcp://"},
                                                        {"127.0.0.1:1883", "starts with no tcp://"},
                                                        {"tcp://", "names no host"},
                                                        {"tcp://:1883", "names no host"},
                                                        {"tcp://h:0", "the port"},
                                                        {"tcp://h:70000", "the port"},
                                                        {"tcp://h:x", "the port"},
                                                        {"tcp://h:1883/topic", "no path"}}) {
    const auto error = error_of(broker, text);
    EXPECT_NE(error.find("\"" + text + "\" is not an MQTT broker URL"), std::string::npos) << text;
    EXPECT_NE(error.find(says), std::string::npos) << text << ": " << error;
    EXPECT_NE(error.find("tcp://HOST:PORT or ssl://HOST:PORT"), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace coral::core
