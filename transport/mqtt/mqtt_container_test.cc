// MqttContainer against a real Mosquitto broker started by the test: a request across two
// containers, AMS listing and deregistration, spoofed senders, refused credentials.
#include "transport/mqtt/mqtt_container.h"

#include <gtest/gtest.h>
#include <mqtt/async_client.h>

#include "core/error.h"
#include "platform/protocols/request_initiator.h"
#include "platform/test_util.h"
#include "transport/ping_agent.h"
#include "transport/testing/mosquitto_broker.h"

namespace coral::transport::mqtt {
namespace {

using platform::testing::collect_into;
using platform::testing::eventually;
using platform::testing::Inbox;
using platform::testing::LambdaAgent;
using namespace std::chrono_literals;

struct Site {
  std::unique_ptr<platform::Platform> platform;
  std::shared_ptr<MqttContainer> link;
};

/// Changes to a site's MQTT options.
using Tweak = std::function<void(MqttOptions&)>;

Tweak credentials(std::string user, std::string password) {
  return [=](MqttOptions& o) {
    o.user = user;
    o.password = password;
  };
}

Tweak tls(std::string ca_file, std::string cert_file = "", std::string key_file = "") {
  return [=](MqttOptions& o) {
    o.ca_file = ca_file;
    o.cert_file = cert_file;
    o.key_file = key_file;
  };
}

Site make_site(const std::string& url, const std::string& container, bool main,
               const Tweak& tweak = {}) {
  platform::PlatformOptions po;
  po.name = "P";
  po.management_agents = main;
  po.scheduler.threads = 1;
  Site site{std::make_unique<platform::Platform>(po), nullptr};
  MqttOptions mo;
  mo.url = url;
  mo.container = container;
  mo.main = main;
  mo.connect_timeout = 5s;
  if (tweak) tweak(mo);
  site.link = std::make_shared<MqttContainer>(*site.platform, mo);
  if (main) site.platform->create_agent<PingAgent>("ping");
  if (!main) site.platform->add_transport(site.link);
  return site;
}

/// A started peripheral container with one agent that collects what it receives in `inbox`.
Site joined(const std::string& url, const std::string& container, const std::string& agent,
            Inbox& inbox, const Tweak& tweak = {}) {
  Site site = make_site(url, container, false, tweak);
  site.platform->main_container().create_agent<LambdaAgent>(agent, collect_into(inbox));
  site.link->start();
  return site;
}

/// A fipa-request "ping" from `sender` to the main container's ping agent.
acl::AclMessage ping_request(const std::string& sender, const std::string& conversation = "") {
  acl::AclMessage request(acl::Performative::kRequest);
  request.sender = acl::AgentId(sender);
  request.receivers = {acl::AgentId("ping@P")};
  request.content = "ping";
  request.conversation_id = conversation;
  return request;
}

/// True when `site` counts `container` among the containers online.
bool knows(const Site& site, const std::string& container) {
  auto names = site.link->online_containers();
  return std::find(names.begin(), names.end(), container) != names.end();
}

TEST(MqttContainer, RequestAcrossContainersAndDeregistrationOnLeave) {
  testing::MosquittoBroker broker;
  Site main = make_site(broker.url(), "Main-Container", true);
  main.link->start();
  Inbox inbox;
  Site peripheral = joined(broker.url(), "c1", "alice", inbox);

  // The AMS of the main container lists alice in container c1.
  ASSERT_TRUE(eventually([&] { return main.platform->find_agent("alice") != nullptr; }));
  auto found = main.platform->search_agents(std::string("alice@P"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].container, "c1");

  // alice → ping (main) → alice.
  acl::AclMessage request = ping_request("alice@P", "conv-1");
  peripheral.platform->send(request);
  ASSERT_TRUE(inbox.wait_for(1, 10s));
  EXPECT_EQ(inbox.messages()[0].performative, acl::Performative::kInform);
  EXPECT_EQ(inbox.messages()[0].content, "pong");
  EXPECT_EQ(inbox.messages()[0].conversation_id, "conv-1");

  // An unknown agent of the platform: the main container's AMS answers failure.
  request.receivers = {acl::AgentId("nobody@P")};
  peripheral.platform->send(request);
  ASSERT_TRUE(inbox.wait_for(2, 10s));
  EXPECT_EQ(inbox.messages()[1].performative, acl::Performative::kFailure);
  EXPECT_EQ(inbox.messages()[1].sender->name, "ams@P");

  // A sender the container does not host is refused before it leaves the process.
  acl::AclMessage spoof = request;
  spoof.sender = acl::AgentId("ping@P");
  spoof.receivers = {acl::AgentId("ping@P")};
  EXPECT_FALSE(peripheral.link->send(spoof, acl::AgentId("ping@P")).delivered);

  peripheral.link->stop();
  EXPECT_TRUE(eventually([&] { return main.platform->find_agent("alice") == nullptr; }));
}

// A burst of informs from c2 to c1: every one arrives, in order; frames that queued up behind an
// unacknowledged publish left together (fewer publishes than frames), or, with batching off, one
// publish each.
void burst_arrives_in_order(std::size_t batch_bytes, int count) {
  testing::MosquittoBroker broker;
  Site main = make_site(broker.url(), "Main-Container", true);
  main.link->start();
  auto batching = [&](MqttOptions& o) { o.batch_bytes = batch_bytes; };
  Inbox inbox, unused;
  Site c1 = joined(broker.url(), "c1", "sink", inbox, batching);
  Site c2 = joined(broker.url(), "c2", "source", unused, batching);
  ASSERT_TRUE(eventually([&] { return knows(c2, "c1"); }));
  acl::AclMessage inform(acl::Performative::kInform);
  inform.sender = acl::AgentId("source@P");
  inform.receivers = {acl::AgentId("sink@P")};
  for (int i = 0; i < count; ++i) {
    inform.content = std::to_string(i);
    c2.platform->send(inform);
  }
  ASSERT_TRUE(inbox.wait_for(count, 30s)) << inbox.messages().size() << " of " << count;
  auto messages = inbox.messages();
  ASSERT_EQ(messages.size(), static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) ASSERT_EQ(messages[i].content, std::to_string(i)) << i;
  EXPECT_EQ(c2.link->sent_frames(), static_cast<std::uint64_t>(count));
  if (batch_bytes == 0)
    EXPECT_EQ(c2.link->sent_payloads(), static_cast<std::uint64_t>(count));
  else
    EXPECT_LT(c2.link->sent_payloads(), static_cast<std::uint64_t>(count) / 4);
  EXPECT_EQ(c1.link->malformed_count(), 0u);
}

TEST(MqttContainer, BurstArrivesInOrderInBatches) { burst_arrives_in_order(64 * 1024, 20000); }

TEST(MqttContainer, BurstArrivesInOrderUnbatched) { burst_arrives_in_order(0, 500); }

// While the broker is away, frames wait in the sender's outbox up to max_queued_bytes; beyond
// that a message is refused and its sender gets the MTS failure. Once the broker is back, every
// accepted message arrives, in order. (The stopping broker publishes c1's will, so c2 sends by
// way of the main container meanwhile.)
TEST(MqttContainer, FullOutboxRefusesAndNothingAcceptedIsLost) {
  testing::MosquittoBroker broker;
  Site main = make_site(broker.url(), "Main-Container", true);
  main.link->start();
  Inbox received, bounced;
  Site c1 = joined(broker.url(), "c1", "sink", received);
  Site c2 = joined(broker.url(), "c2", "source", bounced,
                   [](MqttOptions& o) { o.max_queued_bytes = 3000; });
  ASSERT_TRUE(eventually([&] { return knows(c2, "c1"); }));
  broker.stop();
  acl::AclMessage inform(acl::Performative::kInform);
  inform.sender = acl::AgentId("source@P");
  inform.receivers = {acl::AgentId("sink@P")};
  const int count = 100;  // about 100 bytes a frame: far more than 3000 bytes in all
  for (int i = 0; i < count; ++i) {
    inform.content = std::to_string(i);
    c2.platform->send(inform);
  }
  const auto refused = c2.link->refused_count();  // refused at once, broker or not
  const auto accepted = count - refused;
  ASSERT_TRUE(bounced.wait_for(refused, 10s));
  broker.start();
  EXPECT_GT(accepted, 5u);
  EXPECT_LT(accepted, static_cast<std::uint64_t>(count));
  ASSERT_TRUE(received.wait_for(accepted, 30s)) << received.messages().size() << " of " << accepted;
  auto messages = received.messages();
  ASSERT_EQ(messages.size(), accepted);
  for (std::size_t i = 0; i < messages.size(); ++i)
    EXPECT_EQ(messages[i].content, std::to_string(i));
  auto failures = bounced.messages();
  EXPECT_EQ(failures.size(), count - accepted);
  EXPECT_EQ(failures[0].performative, acl::Performative::kFailure);
  EXPECT_NE(failures[0].content.find("bytes already wait for container"), std::string::npos)
      << failures[0].content;
}

// A container that lost its broker (its client reconnecting automatically) leaves and is
// destroyed: the reconnection ends with it (no use of the destroyed client, which the sanitizer
// builds would report), and once the broker is back the main container sees it gone, twice over.
TEST(MqttContainer, AContainerThatLostItsBrokerLeavesCleanly) {
  testing::MosquittoBroker broker;
  Site main = make_site(broker.url(), "Main-Container", true);
  main.link->start();
  for (int round = 0; round < 2; ++round) {
    Inbox received;
    {
      Site c1 = joined(broker.url(), "c1", "sink", received);
      ASSERT_TRUE(eventually([&] { return knows(main, "c1"); }));
      broker.stop();
      const auto started = std::chrono::steady_clock::now();
      c1.link->stop();  // its "gone" status cannot be published: it says so, and disconnects
      c1.link.reset();
      c1.platform.reset();
      EXPECT_LT(std::chrono::steady_clock::now() - started, 8s);
    }
    broker.start();
    EXPECT_TRUE(eventually([&] { return !knows(main, "c1"); }, 20s)) << "round " << round;
  }
}

// The main container reaches agents of other containers through proxies; a message a proxy
// cannot pass on (its container's outbox full while the broker is away) reaches its sender as
// the MTS failure naming why, never just a log line.
TEST(MqttContainer, AProxysFailedForwardReachesItsSender) {
  testing::MosquittoBroker broker;
  Inbox bounced, received;  // Outlive the sites whose agents fill them.
  Site main = make_site(broker.url(), "Main-Container", true,
                        [](MqttOptions& o) { o.max_queued_bytes = 3000; });
  main.platform->create_agent<LambdaAgent>("source", collect_into(bounced));
  main.link->start();
  Site c1 = joined(broker.url(), "c1", "sink", received);
  ASSERT_TRUE(eventually([&] { return main.platform->find_agent("sink@P") != nullptr; }));
  broker.stop();
  acl::AclMessage inform(acl::Performative::kInform);
  inform.sender = main.platform->make_aid("source");
  inform.receivers = {acl::AgentId("sink@P")};
  for (int i = 0; i < 100; ++i) {
    inform.content = std::to_string(i);
    inform.reply_with = "w" + std::to_string(i);
    main.platform->send(inform);
  }
  // The proxy forwards on its own thread, one message after the other; the outbox stays full
  // while the broker is away, so once the last message bounced, all 100 were handled.
  ASSERT_TRUE(eventually(
      [&] {
        const auto failures = bounced.messages();
        return !failures.empty() && failures.back().in_reply_to == "w99";
      },
      30s))
      << bounced.messages().size() << " bounced";
  const auto accepted = 100 - main.link->refused_count();
  const auto failures = bounced.messages();
  ASSERT_EQ(failures.size(), 100 - accepted);
  const acl::AclMessage& failure = failures[0];  // the first one the full outbox refused
  EXPECT_EQ(failure.performative, acl::Performative::kFailure);
  EXPECT_EQ(failure.in_reply_to, "w" + std::to_string(accepted));
  EXPECT_NE(failure.content.find("cannot forward to container c1"), std::string::npos)
      << failure.content;
  EXPECT_NE(failure.content.find("bytes already wait for container c1"), std::string::npos)
      << failure.content;
  // What was accepted arrives once the broker is back, in order; every message is accounted for.
  broker.start();
  ASSERT_TRUE(received.wait_for(accepted, 30s)) << received.messages().size() << " of " << accepted;
  const auto messages = received.messages();
  ASSERT_EQ(messages.size(), accepted);
  for (std::size_t i = 0; i < messages.size(); ++i)
    EXPECT_EQ(messages[i].content, std::to_string(i));
  EXPECT_EQ(bounced.messages().size(), 100 - accepted);
}

TEST(MqttContainer, SpoofedAndMalformedFramesAreRejected) {
  testing::MosquittoBroker broker;
  Site main = make_site(broker.url(), "Main-Container", true);
  main.link->start();
  Inbox inbox;
  Site peripheral = joined(broker.url(), "c1", "bob", inbox);

  // A rogue client publishes as container c2 a message whose sender is c1's agent bob.
  ::mqtt::async_client rogue(broker.url(), "rogue", ::mqtt::create_options(MQTTVERSION_5));
  ::mqtt::connect_options co;
  co.set_mqtt_version(MQTTVERSION_5);
  rogue.connect(co)->wait();
  acl::AclMessage forged = ping_request("bob@P");
  rogue
      .publish(inbox_topic("P", "Main-Container", "c2"), encode_frame(forged, {"ping@P"}), 1, false)
      ->wait();
  rogue.publish(inbox_topic("P", "Main-Container", "c2"), std::string("garbage"), 1, false)->wait();
  EXPECT_TRUE(eventually(
      [&] { return main.link->rejected_count() >= 1 && main.link->malformed_count() >= 1; }));
  rogue.disconnect()->wait();
  // The ping agent never answered the forged request.
  peripheral.platform->send(ping_request("bob@P", "real"));
  ASSERT_TRUE(inbox.wait_for(1, 10s));
  auto messages = inbox.messages();
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(messages[0].conversation_id, "real");
}

TEST(MqttContainer, BrokerRefusesWrongCredentials) {
  testing::BrokerOptions auth;
  auth.users = {{"main", "s3cret"}, {"c1", "pw1"}};
  testing::MosquittoBroker broker(auth);
  Site main = make_site(broker.url(), "Main-Container", true, credentials("main", "s3cret"));
  main.link->start();
  Site intruder = make_site(broker.url(), "c1", false, credentials("c1", "wrong"));
  try {
    intruder.link->start();
    FAIL() << "a wrong password was accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("refused container c1"), std::string::npos) << e.what();
  }
  Site anonymous = make_site(broker.url(), "c2", false);
  EXPECT_THROW(anonymous.link->start(), core::Error);
  Site member = make_site(broker.url(), "c1", false, credentials("c1", "pw1"));
  EXPECT_NO_THROW(member.link->start());
}

// Issue 19: the shipped ACL (transport/mqtt/mosquitto/coral.acl), with each container's name as
// its user name, keeps a robot container's credentials to its own topics: it cannot publish as
// the main container (whose frames carry the AMS's authority) or as another robot, into any
// inbox, nor read another's inbox; what it may publish — its own lane — is checked by the
// receiver, so a forged envelope there (a sender of another container) is dropped.
TEST(MqttContainer, TheShippedAclKeepsARobotsCredentialsToItsOwnTopics) {
  testing::BrokerOptions auth;
  auth.users = {{"Main-Container", "m-pw"}, {"robot1", "r1-pw"}, {"robot2", "r2-pw"}};
  auth.acl_file = std::string(CORAL_SOURCE_DIR) + "/transport/mqtt/mosquitto/coral.acl";
  testing::MosquittoBroker broker(auth);
  Site main =
      make_site(broker.url(), "Main-Container", true, credentials("Main-Container", "m-pw"));
  main.link->start();
  Inbox robot2_inbox;
  Site robot2 = joined(broker.url(), "robot2", "bob", robot2_inbox, credentials("robot2", "r2-pw"));
  Inbox robot1_inbox;
  Site robot1 =
      joined(broker.url(), "robot1", "alice", robot1_inbox, credentials("robot1", "r1-pw"));
  ASSERT_TRUE(eventually([&] { return knows(robot1, "robot2") && knows(main, "robot1"); }));

  // robot1's credentials in rogue clients of their own. A publish the ACL refuses is answered
  // "not authorized" (MQTT v5 PUBACK 0x87; Mosquitto 2.0.11 then drops the connection, so each
  // attempt has a connection of its own).
  int attempt = 0;
  auto rogue_client = [&] {
    auto client = std::make_unique<::mqtt::async_client>(
        broker.url(), "robot1-rogue-" + std::to_string(++attempt),
        ::mqtt::create_options(MQTTVERSION_5));
    ::mqtt::connect_options co;
    co.set_mqtt_version(MQTTVERSION_5);
    co.set_user_name("robot1");
    co.set_password("r1-pw");
    client->connect(co)->wait();
    return client;
  };
  auto publish_reason = [&](const std::string& topic, const std::string& payload) {
    auto rogue = rogue_client();
    try {
      auto token = rogue->publish(topic, payload, 1, false);
      token->wait();
      rogue->disconnect()->wait();
      return static_cast<int>(token->get_reason_code());
    } catch (const ::mqtt::exception& e) {
      return static_cast<int>(e.get_reason_code());
    }
  };
  const int kNotAuthorized = ::mqtt::ReasonCode::NOT_AUTHORIZED;
  const std::string as_main = encode_frame(ping_request("ams@P"), {"bob@P"});
  EXPECT_EQ(publish_reason(inbox_topic("P", "Main-Container", "Main-Container"), as_main),
            kNotAuthorized);
  EXPECT_EQ(publish_reason(inbox_topic("P", "robot2", "Main-Container"), as_main), kNotAuthorized);
  EXPECT_EQ(publish_reason(inbox_topic("P", "Main-Container", "robot2"),
                           encode_frame(ping_request("bob@P"), {"ping@P"})),
            kNotAuthorized);
  EXPECT_EQ(publish_reason(status_topic("P", "robot2"), "gone"), kNotAuthorized);
  EXPECT_EQ(publish_reason("coral/P/anything", "x"), kNotAuthorized);
  // Nor may it read another's inbox: Mosquitto grants the subscription but delivers nothing the
  // ACL does not let it read. Robot2's ping reaches the main container's inbox (its answer comes
  // back) before the rogue's marker in its own inbox is published, so a leak would come first.
  auto rogue = rogue_client();
  std::mutex heard_mutex;
  std::vector<std::string> heard;
  std::condition_variable marker_seen;
  rogue->set_message_callback([&](::mqtt::const_message_ptr m) {
    std::lock_guard lock(heard_mutex);
    heard.push_back(m->get_topic());
    marker_seen.notify_all();
  });
  rogue->subscribe(inbox_filter("P", "Main-Container"), 1)->wait();
  rogue->subscribe(inbox_filter("P", "robot1"), 1)->wait();
  robot2.platform->send(ping_request("bob@P", "overheard?"));
  ASSERT_TRUE(robot2_inbox.wait_for(1, 10s));
  rogue->publish(inbox_topic("P", "robot1", "robot1"), std::string("marker"), 1, false)->wait();
  {
    std::unique_lock lock(heard_mutex);
    ASSERT_TRUE(marker_seen.wait_for(lock, 10s, [&] { return !heard.empty(); }));
    EXPECT_EQ(heard, std::vector<std::string>{inbox_topic("P", "robot1", "robot1")});
  }

  // In its own lane, a forged envelope: a request "from" robot2's bob, to the main container and
  // to robot2 itself. The broker lets it through; the receivers drop it.
  rogue->disconnect()->wait();
  const auto rejected_before = main.link->rejected_count() + robot2.link->rejected_count();
  EXPECT_EQ(publish_reason(inbox_topic("P", "Main-Container", "robot1"),
                           encode_frame(ping_request("bob@P", "forged"), {"ping@P"})),
            0);
  EXPECT_EQ(publish_reason(inbox_topic("P", "robot2", "robot1"),
                           encode_frame(ping_request("ams@P", "forged"), {"bob@P"})),
            0);
  EXPECT_TRUE(eventually([&] {
    return main.link->rejected_count() + robot2.link->rejected_count() >= rejected_before + 2;
  }));

  // The containers themselves still work with these credentials: robot1's alice pings and
  // robot2's bob pings, each through its own lane; nobody heard the forged requests.
  robot1.platform->send(ping_request("alice@P", "real-1"));
  robot2.platform->send(ping_request("bob@P", "real-2"));
  ASSERT_TRUE(robot1_inbox.wait_for(1, 10s));
  ASSERT_TRUE(robot2_inbox.wait_for(2, 10s));
  EXPECT_EQ(robot1_inbox.messages()[0].conversation_id, "real-1");
  ASSERT_EQ(robot2_inbox.messages().size(), 2u);
  EXPECT_EQ(robot2_inbox.messages()[1].conversation_id, "real-2");
  EXPECT_EQ(main.link->malformed_count(), 0u);
}

// The AMS's orders reach agents in other containers: a kill-agent request from an agent of c2
// deletes c1's agent (and the AMS then no longer lists it); suspend and resume act on it too.
TEST(MqttContainer, AmsOrdersReachAgentsInOtherContainers) {
  testing::MosquittoBroker broker;
  Site main = make_site(broker.url(), "Main-Container", true);
  main.link->start();
  Site c1 = make_site(broker.url(), "c1", false);
  Inbox alice_inbox;
  auto alice =
      c1.platform->main_container().create_agent<LambdaAgent>("alice", collect_into(alice_inbox));
  c1.link->start();
  Inbox inbox;
  Site c2 = joined(broker.url(), "c2", "bob", inbox);
  ASSERT_TRUE(eventually([&] { return main.platform->find_agent("alice") != nullptr; }));

  // Suspended through the main container's platform: alice stops running, then resumes.
  ASSERT_TRUE(main.platform->suspend_agent("alice"));
  ASSERT_TRUE(eventually([&] { return alice->state() == platform::AgentState::kSuspended; }));
  ASSERT_TRUE(main.platform->resume_agent("alice"));
  ASSERT_TRUE(eventually([&] { return alice->state() != platform::AgentState::kSuspended; }));

  // bob asks the AMS, in FIPA-Agent-Management, to kill alice.
  acl::AclMessage request(acl::Performative::kRequest);
  request.sender = acl::AgentId("bob@P");
  request.receivers = {acl::AgentId("ams@P")};
  request.language = "fipa-sl";
  request.ontology = "FIPA-Agent-Management";
  request.content =
      "((action (agent-identifier :name ams@P) (kill-agent :agent (agent-identifier :name "
      "alice@P))))";
  c2.platform->send(request);
  ASSERT_TRUE(inbox.wait_for(1, 10s));
  EXPECT_EQ(inbox.messages()[0].performative, acl::Performative::kInform)
      << inbox.messages()[0].content;
  EXPECT_TRUE(alice->wait_for_state(platform::AgentState::kDeleted, 10s));
  EXPECT_EQ(c1.platform->find_agent("alice"), nullptr);
  EXPECT_TRUE(eventually([&] { return main.platform->find_agent("alice") == nullptr; }));
  // An order for an agent c1 does not host, or one that is not an order, changes nothing.
  EXPECT_TRUE(main.link->publish_order("c1", platform::AmsOrder::kKill, "nobody@P"));
  EXPECT_EQ(c1.link->malformed_count(), 0u);
}

std::string refusal(Site& site) {
  try {
    site.link->start();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "accepted";
}

// TLS: the CA given with ca_file authenticates the broker (the certificate names 127.0.0.1), a
// request crosses containers over it; a container that trusts another CA is refused, naming the
// certificate check.
TEST(MqttContainer, RequestOverTlsAndUntrustedBrokerRefused) {
  testing::BrokerOptions options;
  options.tls = true;
  testing::MosquittoBroker broker(options);
  ASSERT_EQ(broker.url().rfind("ssl://", 0), 0u);
  Site main = make_site(broker.url(), "Main-Container", true, tls(broker.ca_file()));
  main.link->start();
  Inbox inbox;
  Site peripheral = joined(broker.url(), "c1", "alice", inbox, tls(broker.ca_file()));
  peripheral.platform->send(ping_request("alice@P"));
  ASSERT_TRUE(inbox.wait_for(1, 10s));
  EXPECT_EQ(inbox.messages()[0].content, "pong");

  Site stranger = make_site(broker.url(), "c2", false, tls(broker.other_ca_file()));
  std::string why = refusal(stranger);
  EXPECT_NE(why.find("refused container c2"), std::string::npos) << why;
  EXPECT_NE(why.find("certificate verify failed"), std::string::npos) << why;
  EXPECT_NE(why.find("self-signed certificate in certificate chain"), std::string::npos) << why;
  // A plain-TCP client on the TLS port gets no MQTT session either.
  Site plain = make_site("tcp://127.0.0.1:" + std::to_string(broker.port()), "c3", false);
  EXPECT_NE(refusal(plain), "accepted");
}

// Mutual TLS: with require_certificate, a container without a client certificate is refused,
// one with the CA-signed certificate joins.
TEST(MqttContainer, ClientCertificateRequired) {
  testing::BrokerOptions options;
  options.tls = true;
  options.require_client_certificate = true;
  testing::MosquittoBroker broker(options);
  Tweak full = tls(broker.ca_file(), broker.client_cert_file(), broker.client_key_file());
  Site main = make_site(broker.url(), "Main-Container", true, full);
  main.link->start();
  Site anonymous = make_site(broker.url(), "c1", false, tls(broker.ca_file()));
  std::string why = refusal(anonymous);
  EXPECT_NE(why.find("refused container c1"), std::string::npos) << why;
  EXPECT_NE(why.find("certificate required"), std::string::npos) << why;
  Site member = make_site(broker.url(), "c1", false, full);
  EXPECT_EQ(refusal(member), "accepted");
  EXPECT_TRUE(eventually([&] { return main.platform->find_agent("ping@P") != nullptr; }));
}

}  // namespace
}  // namespace coral::transport::mqtt
