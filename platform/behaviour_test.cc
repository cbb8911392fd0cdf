// Behaviours: one-shot, cyclic, ticker, waker, sequential, parallel, FSM; timers and blocking.

#include <gtest/gtest.h>

#include "platform/composite_behaviour.h"
#include "platform/platform.h"
#include "platform/receiver_behaviour.h"
#include "platform/test_util.h"

namespace coral::platform {
namespace {

using namespace std::chrono_literals;
using testing::Counter;
using testing::LambdaAgent;

// Records a trace of strings from the agent thread.
struct Trace {
  std::mutex mutex;
  std::vector<std::string> items;
  Counter count;
  void add(std::string s) {
    {
      std::lock_guard lock(mutex);
      items.push_back(std::move(s));
    }
    count.add();
  }
  std::vector<std::string> get() {
    std::lock_guard lock(mutex);
    return items;
  }
};

class Step : public OneShotBehaviour {
 public:
  Step(Trace& trace, std::string name, int exit = 0)
      : trace_(trace), name_(std::move(name)), exit_(exit) {}
  void action() override { trace_.add(name_); }
  int on_end() override { return exit_; }

 private:
  Trace& trace_;
  std::string name_;
  int exit_;
};

// Waits `delay` (blocked on a timer), then records its name.
class Delayed : public WakerBehaviour {
 public:
  Delayed(Trace& trace, std::string name, Clock::duration delay)
      : WakerBehaviour(delay), trace_(trace), name_(std::move(name)) {}
  void on_wake() override { trace_.add(name_); }

 private:
  Trace& trace_;
  std::string name_;
};

TEST(Behaviour, TickerTicksOnScheduleUntilStopped) {
  Counter ticks;
  Counter checked;
  Platform platform(testing::options("t", 2));
  Clock::time_point start = platform.clock().now(), third;
  struct Ticker : TickerBehaviour {
    Ticker(Counter& c, Clock::time_point& t) : TickerBehaviour(10ms), count(c), third(t) {}
    void on_tick() override {
      if (tick_count() == 3) {
        third = now();
        stop();
      }
      count.add();
    }
    Counter& count;
    Clock::time_point& third;
  };
  auto agent = platform.create_agent<LambdaAgent>(
      "ticker", [&](Agent& a) { a.add_behaviour(std::make_unique<Ticker>(ticks, third)); });
  ASSERT_TRUE(ticks.wait_for(3));
  ASSERT_TRUE(agent->wait_for_state(AgentState::kWaiting, 5s));
  EXPECT_EQ(ticks.value(), 3);
  EXPECT_GE(third - start, 30ms);
  agent->post([&] {
    EXPECT_EQ(agent->behaviour_count(), 0u);
    checked.add();
  });
  EXPECT_TRUE(checked.wait_for(1));
}

TEST(Behaviour, WakersFireInDeadlineOrder) {
  Trace trace;
  Platform platform(testing::options("t", 2));
  auto start = platform.clock().now();
  platform.create_agent<LambdaAgent>("waker", [&](Agent& a) {
    a.add_behaviour(std::make_unique<Delayed>(trace, "late", 40ms));
    a.add_behaviour(std::make_unique<Delayed>(trace, "early", 10ms));
  });
  ASSERT_TRUE(trace.count.wait_for(2));
  EXPECT_GE(platform.clock().now() - start, 40ms);
  EXPECT_EQ(trace.get(), (std::vector<std::string>{"early", "late"}));
}

TEST(Behaviour, SequentialRunsChildrenInOrderAcrossTimers) {
  Trace trace;
  Platform platform(testing::options("t", 2));
  platform.create_agent<LambdaAgent>("seq", [&](Agent& a) {
    auto seq = std::make_unique<SequentialBehaviour>();
    seq->add_sub_behaviour(std::make_unique<Step>(trace, "one"));
    seq->add_sub_behaviour(std::make_unique<Delayed>(trace, "two", 5ms));
    seq->add_sub_behaviour(std::make_unique<Step>(trace, "three"));
    a.add_behaviour(std::move(seq));
    a.add_behaviour(std::make_unique<Step>(trace, "other"));
  });
  ASSERT_TRUE(trace.count.wait_for(4));
  auto items = trace.get();
  // "other" runs while the sequence waits on its timer.
  EXPECT_EQ(items, (std::vector<std::string>{"one", "other", "two", "three"}));
}

TEST(Behaviour, ParallelEndsWhenAnyOrAll) {
  Trace trace;
  Platform platform(testing::options("t", 2));
  platform.create_agent<LambdaAgent>("par", [&](Agent& a) {
    auto any = std::make_unique<ParallelBehaviour>(ParallelBehaviour::Termination::kWhenAny);
    any->add_sub_behaviour(std::make_unique<Delayed>(trace, "any-fast", 5ms));
    any->add_sub_behaviour(std::make_unique<Delayed>(trace, "any-slow", 10s));
    auto seq = std::make_unique<SequentialBehaviour>();
    seq->add_sub_behaviour(std::move(any));
    auto all = std::make_unique<ParallelBehaviour>();
    all->add_sub_behaviour(std::make_unique<Delayed>(trace, "all-b", 20ms));
    all->add_sub_behaviour(std::make_unique<Delayed>(trace, "all-a", 10ms));
    seq->add_sub_behaviour(std::move(all));
    seq->add_sub_behaviour(std::make_unique<Step>(trace, "end"));
    a.add_behaviour(std::move(seq));
  });
  ASSERT_TRUE(trace.count.wait_for(4));
  EXPECT_EQ(trace.get(), (std::vector<std::string>{"any-fast", "all-a", "all-b", "end"}));
}

TEST(Behaviour, FsmFollowsExitCodes) {
  Trace trace;
  Platform platform(testing::options("t", 2));
  // start -> (1) loop -> (0 twice via counter) ... -> done
  struct Loop : OneShotBehaviour {
    explicit Loop(Trace& t) : trace(t) {}
    void action() override { trace.add("loop"); }
    int on_end() override { return ++runs < 3 ? 0 : 1; }
    Trace& trace;
    int runs = 0;
  };
  platform.create_agent<LambdaAgent>("fsm", [&](Agent& a) {
    auto fsm = std::make_unique<FsmBehaviour>();
    fsm->register_first_state("start", std::make_unique<Step>(trace, "start", 7));
    fsm->register_state("loop", std::make_unique<Loop>(trace));
    fsm->register_last_state("done", std::make_unique<Step>(trace, "done", 42));
    fsm->register_transition("start", "loop", 7);
    fsm->register_transition("loop", "loop", 0);
    fsm->register_default_transition("loop", "done");
    struct Reporter : SequentialBehaviour {};
    auto seq = std::make_unique<SequentialBehaviour>();
    seq->add_sub_behaviour(std::move(fsm));
    a.add_behaviour(std::move(seq));
  });
  ASSERT_TRUE(trace.count.wait_for(5));
  EXPECT_EQ(trace.get(), (std::vector<std::string>{"start", "loop", "loop", "loop", "done"}));
  FsmBehaviour bad;
  EXPECT_THROW(bad.register_transition("x", "y", 0), core::Error);
}

TEST(Behaviour, BlockedBehaviourWakesOnMessageOrTimeoutAndCostsNothingMeanwhile) {
  Counter runs, timeouts, messages;
  Platform platform(testing::options("t", 2));
  auto agent = platform.create_agent<LambdaAgent>("waiter", [&](Agent& a) {
    a.add_behaviour(std::make_unique<LambdaCyclic>([&, &a = a](Behaviour& self) {
      runs.add();
      if (auto m = a.receive()) {
        messages.add();
        self.block(30ms);
        return;
      }
      if (runs.value() > 1 && messages.value() > 0 && timeouts.value() == 0) timeouts.add();
      self.block(messages.value() == 0 ? std::chrono::duration_cast<Clock::duration>(1h)
                                       : std::chrono::duration_cast<Clock::duration>(30ms));
    }));
  });
  ASSERT_TRUE(agent->wait_for_state(AgentState::kWaiting, 5s));
  int before = runs.value();
  EXPECT_EQ(before, 1);  // ran once, then blocked: no polling
  acl::AclMessage m(acl::Performative::kInform);
  m.receivers = {agent->aid()};
  platform.send(m);
  ASSERT_TRUE(messages.wait_for(1));
  ASSERT_TRUE(timeouts.wait_for(1));  // then the 30 ms timer woke it with an empty queue
}

TEST(Behaviour, ReceiverGetsTheMatchingMessageOrTimesOut) {
  Trace trace;
  Platform platform(testing::options("t", 2));
  auto agent = platform.create_agent<LambdaAgent>("rx", [&](Agent& a) {
    auto seq = std::make_unique<SequentialBehaviour>();
    seq->add_sub_behaviour(std::make_unique<ReceiverBehaviour>(
        acl::MessageTemplate::match_performative(acl::Performative::kConfirm), 10s,
        [&](std::optional<acl::AclMessage> m) { trace.add(m ? "got:" + m->content : "timeout"); }));
    seq->add_sub_behaviour(std::make_unique<ReceiverBehaviour>(
        acl::MessageTemplate::match_performative(acl::Performative::kConfirm), 20ms,
        [&](std::optional<acl::AclMessage> m) { trace.add(m ? "got:" + m->content : "timeout"); }));
    a.add_behaviour(std::move(seq));
  });
  ASSERT_TRUE(agent->wait_for_state(AgentState::kWaiting, 5s));
  acl::AclMessage other(acl::Performative::kInform);
  other.receivers = {agent->aid()};
  platform.send(other);  // does not match: the receiver keeps waiting
  acl::AclMessage confirm(acl::Performative::kConfirm);
  confirm.receivers = {agent->aid()};
  confirm.content = "yes";
  platform.send(confirm);
  ASSERT_TRUE(trace.count.wait_for(2));
  EXPECT_EQ(trace.get(), (std::vector<std::string>{"got:yes", "timeout"}));
}

}  // namespace
}  // namespace coral::platform
