// FIPA Request and Contract Net between real agents on one platform.

#include <gtest/gtest.h>

#include "acl/sl_expression.h"
#include "platform/platform.h"
#include "platform/protocols/contract_net.h"
#include "platform/protocols/request_initiator.h"
#include "platform/protocols/request_responder.h"
#include "platform/test_util.h"

namespace coral::platform {
namespace {

using namespace std::chrono_literals;
using acl::AclMessage;
using acl::Performative;
using testing::Counter;
using testing::LambdaAgent;

// What an initiator saw, in order ("agree", "inform:<content>", "all-responses:2", …).
struct Log {
  std::mutex mutex;
  std::vector<std::string> events;
  Counter finished;
  void add(std::string e) {
    std::lock_guard lock(mutex);
    events.push_back(std::move(e));
  }
  std::vector<std::string> get() {
    std::lock_guard lock(mutex);
    return events;
  }
};

RequestInitiator::Handlers logging(Log& log) {
  RequestInitiator::Handlers h;
  h.agree = [&](const AclMessage&) { log.add("agree"); };
  h.refuse = [&](const AclMessage& m) { log.add("refuse:" + m.content); };
  h.not_understood = [&](const AclMessage& m) { log.add("not-understood:" + m.content); };
  h.inform = [&](const AclMessage& m) { log.add("inform:" + m.content); };
  h.failure = [&](const AclMessage& m) {
    log.add("failure:" + std::string(m.sender->local_name()));
  };
  h.timeout = [&] { log.add("timeout"); };
  h.all_responses = [&](const std::vector<AclMessage>& r) {
    log.add("responses:" + std::to_string(r.size()));
  };
  h.all_result_notifications = [&](const std::vector<AclMessage>& r) {
    log.add("results:" + std::to_string(r.size()));
    log.finished.add();
  };
  h.cancel_result = [&](const AclMessage& m) {
    log.add(std::string("cancel-result:") + std::string(acl::to_string(m.performative)));
  };
  return h;
}

// A responder that agrees to "(move …)", refuses "(fly)", reads the content as SL (so a
// malformed one is not understood) and never answers "(wait)" until cancelled.
std::shared_ptr<Agent> start_robot(Platform& platform, const std::string& name) {
  return platform.create_agent<LambdaAgent>(name, [](Agent& a) {
    RequestResponder::Handlers h;
    h.request = [&a](const AclMessage& request) -> RequestResponder::Response {
      acl::SlExpression e = acl::parse_sl(request.content);
      if (e.head() == "fly") {
        AclMessage refuse = request.create_reply(Performative::kRefuse);
        refuse.content = "cannot-fly";
        return refuse;
      }
      if (e.head() == "move" || e.head() == "wait")
        return request.create_reply(Performative::kAgree);
      return std::nullopt;
    };
    h.result = [](const AclMessage& request, const AclMessage*) -> std::optional<AclMessage> {
      if (acl::parse_sl(request.content).head() == "wait") return std::nullopt;
      AclMessage inform = request.create_reply(Performative::kInform);
      inform.content = "done:" + request.content;
      return inform;
    };
    a.add_behaviour(std::make_unique<RequestResponder>(h));
  });
}

AclMessage request_to(Platform& platform, std::vector<std::string> names, std::string content) {
  AclMessage m(Performative::kRequest);
  for (const auto& n : names) m.receivers.push_back(platform.make_aid(n));
  m.content = std::move(content);
  return m;
}

void start_initiator(Platform& platform, AclMessage request, Log& log,
                     RequestInitiator** out = nullptr) {
  platform.create_agent<LambdaAgent>("boss", [request, &log, out](Agent& a) {
    auto* initiator = static_cast<RequestInitiator*>(
        a.add_behaviour(std::make_unique<RequestInitiator>(request, logging(log))));
    if (out) *out = initiator;
  });
}

TEST(Request, AgreeThenInform) {
  Log log;
  Platform platform(testing::options("p", 2));
  start_robot(platform, "robot");
  start_initiator(platform, request_to(platform, {"robot"}, "(move north)"), log);
  ASSERT_TRUE(log.finished.wait_for(1));
  EXPECT_EQ(log.get(), (std::vector<std::string>{"agree", "responses:1", "inform:done:(move north)",
                                                 "results:1"}));
}

TEST(Request, InformWithoutAgreeCountsAsResponseAndResult) {
  Log log;
  Platform platform(testing::options("p", 2));
  start_robot(platform, "robot");
  start_initiator(platform, request_to(platform, {"robot"}, "(report)"), log);
  ASSERT_TRUE(log.finished.wait_for(1));
  EXPECT_EQ(log.get(),
            (std::vector<std::string>{"inform:done:(report)", "responses:1", "results:1"}));
}

TEST(Request, RefuseEndsTheConversation) {
  Log log;
  Platform platform(testing::options("p", 2));
  start_robot(platform, "robot");
  start_initiator(platform, request_to(platform, {"robot"}, "(fly)"), log);
  ASSERT_TRUE(log.finished.wait_for(1));
  EXPECT_EQ(log.get(), (std::vector<std::string>{"refuse:cannot-fly", "responses:1", "results:0"}));
}

TEST(Request, MalformedContentIsNotUnderstood) {
  Log log;
  Platform platform(testing::options("p", 2));
  start_robot(platform, "robot");
  start_initiator(platform, request_to(platform, {"robot"}, "(move (north"), log);
  ASSERT_TRUE(log.finished.wait_for(1));
  auto events = log.get();
  ASSERT_EQ(events.size(), 3u);
  EXPECT_NE(
      events[0].find("not-understood:(error \"content: byte offset 6: unbalanced parentheses"),
      std::string::npos)
      << events[0];
}

TEST(Request, SeveralReceiversAndAnUnknownOne) {
  Log log;
  Platform platform(testing::options("p", 2));
  start_robot(platform, "r1");
  start_robot(platform, "r2");
  start_initiator(platform, request_to(platform, {"r1", "ghost", "r2"}, "(move west)"), log);
  ASSERT_TRUE(log.finished.wait_for(1));
  auto events = log.get();
  EXPECT_EQ(std::count(events.begin(), events.end(), "agree"), 2);
  EXPECT_EQ(std::count(events.begin(), events.end(), "failure:ams"), 1);
  EXPECT_EQ(std::count(events.begin(), events.end(), "inform:done:(move west)"), 2);
  EXPECT_EQ(events.back(), "results:3");
}

TEST(Request, ReplyByDeadlineTimesOut) {
  Log log;
  Platform platform(testing::options("p", 2));
  // A receiver that never answers.
  platform.create_agent<LambdaAgent>("silent", [](Agent& a) {
    a.add_behaviour(std::make_unique<LambdaCyclic>([](Behaviour& self) { self.block(); }));
  });
  AclMessage request = request_to(platform, {"silent"}, "(move)");
  request.reply_by = acl::DateTime::from_time_point(std::chrono::system_clock::now() + 30ms);
  auto start = platform.clock().now();
  start_initiator(platform, request, log);
  ASSERT_TRUE(log.finished.wait_for(1));
  EXPECT_GE(platform.clock().now() - start, 25ms);
  EXPECT_EQ(log.get(), (std::vector<std::string>{"timeout", "responses:0", "results:0"}));
}

TEST(Request, CancelAPendingRequest) {
  Log log;
  Counter agreed;
  Platform platform(testing::options("p", 2));
  start_robot(platform, "robot");
  RequestInitiator* initiator = nullptr;
  auto handlers = logging(log);
  handlers.agree = [&](const AclMessage&) {
    log.add("agree");
    agreed.add();
    initiator->cancel();  // from the agent's own thread, inside the callback
  };
  platform.create_agent<LambdaAgent>("boss", [&](Agent& a) {
    initiator = static_cast<RequestInitiator*>(a.add_behaviour(
        std::make_unique<RequestInitiator>(request_to(platform, {"robot"}, "(wait)"), handlers)));
  });
  ASSERT_TRUE(log.finished.wait_for(1));
  EXPECT_EQ(log.get(), (std::vector<std::string>{"agree", "responses:1", "cancel-result:inform",
                                                 "results:0"}));
}

TEST(ContractNet, BestProposalWinsAndLateOnesAreIgnored) {
  Counter rejected;
  Log log;
  Platform platform(testing::options("p", 2));
  for (int cost : {7, 3, 5}) {
    platform.create_agent<LambdaAgent>(
        "bidder" + std::to_string(cost), [cost, &rejected](Agent& a) {
          ContractNetResponder::Handlers h;
          h.cfp = [cost](const AclMessage& cfp) {
            AclMessage propose = cfp.create_reply(Performative::kPropose);
            propose.content = std::to_string(cost);
            return propose;
          };
          h.accept = [cost](const AclMessage&, const AclMessage&, const AclMessage& accept) {
            AclMessage inform = accept.create_reply(Performative::kInform);
            inform.content = "delivered-by-" + std::to_string(cost);
            return inform;
          };
          h.reject = [&rejected](const AclMessage&, const AclMessage&, const AclMessage&) {
            rejected.add();
          };
          a.add_behaviour(std::make_unique<ContractNetResponder>(h));
        });
  }
  platform.create_agent<LambdaAgent>("lazy", [](Agent& a) {
    a.add_behaviour(std::make_unique<LambdaCyclic>([](Behaviour& self) { self.block(); }));
  });
  platform.create_agent<LambdaAgent>("manager", [&](Agent& a) {
    AclMessage cfp(Performative::kCfp);
    for (const char* n : {"bidder7", "bidder3", "bidder5", "lazy", "ghost"}) {
      cfp.receivers.push_back(a.platform().make_aid(n));
    }
    cfp.content = "(deliver parcel)";
    cfp.reply_by = acl::DateTime::from_time_point(std::chrono::system_clock::now() + 50ms);
    ContractNetInitiator::Handlers h;
    h.propose = [&](const AclMessage& m) { log.add("propose:" + m.content); };
    h.timeout = [&] { log.add("timeout"); };
    h.failure = [&](const AclMessage& m) {
      log.add("failure:" + std::string(m.sender->local_name()));
    };
    h.all_responses = [&](const std::vector<AclMessage>& responses,
                          std::vector<AclMessage>& acceptances) {
      const AclMessage* best = nullptr;
      for (const auto& r : responses) {
        if (r.performative == Performative::kPropose &&
            (!best || std::stoi(r.content) < std::stoi(best->content)))
          best = &r;
      }
      ASSERT_NE(best, nullptr);
      acceptances.push_back(best->create_reply(Performative::kAcceptProposal));
    };
    h.inform = [&](const AclMessage& m) { log.add("inform:" + m.content); };
    h.all_result_notifications = [&](const std::vector<AclMessage>& results) {
      log.add("results:" + std::to_string(results.size()));
      log.finished.add();
    };
    a.add_behaviour(std::make_unique<ContractNetInitiator>(cfp, h));
  });
  ASSERT_TRUE(log.finished.wait_for(1));
  ASSERT_TRUE(rejected.wait_for(2));
  auto events = log.get();
  ASSERT_EQ(events.size(), 7u);
  EXPECT_EQ(std::count(events.begin(), events.end(), "failure:ams"), 1);  // "ghost" is unknown
  EXPECT_EQ(std::count(events.begin(), events.begin() + 4, "propose:3"), 1);
  EXPECT_EQ(events[4], "timeout");  // "lazy" never answered
  EXPECT_EQ(events[5], "inform:delivered-by-3");
  EXPECT_EQ(events[6], "results:1");
}

}  // namespace
}  // namespace coral::platform
