#include "web/showcase_scene.h"

#include <cmath>
#include <set>

#include "platform/protocols/request_initiator.h"
#include "platform/protocols/request_responder.h"

namespace coral::web {
namespace {

constexpr const char* kRobotService = "showcase-robot";
constexpr const char* kColors[] = {"#2e7d32", "#1565c0", "#c62828",
                                   "#ef6c00", "#6a1b9a", "#00838f"};

/// A ticker from a function.
class FunctionTicker : public platform::TickerBehaviour {
 public:
  FunctionTicker(platform::Clock::duration period, std::function<void()> tick)
      : TickerBehaviour(period), tick_(std::move(tick)) {}
  void on_tick() override { tick_(); }

 private:
  std::function<void()> tick_;
};

void register_service(platform::Agent& agent, const std::string& type) {
  platform::DfAgentDescription description;
  description.name = agent.aid();
  platform::ServiceDescription service;
  service.name = agent.local_name();
  service.type = type;
  description.services.push_back(service);
  agent.platform().df().register_agent(description);
}

/// Finds robots in the DF and sends each, in turn, a fipa-request to drive to a goal.
class ShowcaseDispatcherAgent : public platform::Agent {
 public:
  ShowcaseDispatcherAgent(std::vector<ArenaGoal> goals, ShowcaseOptions options)
      : goals_(std::move(goals)), options_(options) {}

 protected:
  void setup() override {
    register_service(*this, "showcase-dispatcher");
    add_behaviour(
        std::make_unique<FunctionTicker>(options_.request_period, [this] { dispatch(); }));
  }
  void take_down() override {
    try {
      platform().df().deregister(aid());
    } catch (const platform::DfError&) {
    }
  }

 private:
  void dispatch() {
    platform::DfAgentDescription tpl;
    platform::ServiceDescription wanted;
    wanted.type = kRobotService;
    tpl.services.push_back(wanted);
    auto robots = platform().df().search(tpl);
    for (size_t tried = 0; tried < robots.size(); ++tried) {
      const acl::AgentId robot = robots[next_robot_++ % robots.size()].name;
      if (busy_.count(robot.name)) continue;
      busy_.insert(robot.name);
      acl::AclMessage request;
      request.performative = acl::Performative::kRequest;
      request.receivers.push_back(robot);
      request.content = "(go-to " + goals_[next_goal_++ % goals_.size()].id + ")";
      platform::RequestInitiator::Handlers handlers;
      auto done = [this, name = robot.name](const acl::AclMessage&) { busy_.erase(name); };
      handlers.inform = handlers.failure = handlers.refuse = handlers.not_understood = done;
      handlers.timeout = [this, name = robot.name] { busy_.erase(name); };
      add_behaviour(std::make_unique<platform::RequestInitiator>(request, handlers));
      return;
    }
  }

  std::vector<ArenaGoal> goals_;
  ShowcaseOptions options_;
  std::set<std::string> busy_;
  size_t next_robot_ = 0, next_goal_ = 0;
};

}  // namespace

/// A robot agent of the scene: agrees to drive to a goal, informs when there, drives home.
class ShowcaseRobotAgent : public platform::Agent {
 public:
  ShowcaseRobotAgent(ArenaRobot start, std::vector<ArenaGoal> goals, ShowcaseOptions options)
      : robot_(std::move(start)),
        home_x_(robot_.x),
        home_y_(robot_.y),
        goals_(std::move(goals)),
        options_(options) {}

  /// The robot now (thread-safe).
  ArenaRobot robot() const {
    std::lock_guard lock(mutex_);
    return robot_;
  }

 protected:
  void setup() override {
    {
      std::lock_guard lock(mutex_);
      robot_.agent = aid().name;
    }
    register_service(*this, kRobotService);
    platform::RequestResponder::Handlers handlers;
    handlers.request = [this](const acl::AclMessage& request) { return on_request(request); };
    handlers.result = [](const acl::AclMessage&, const acl::AclMessage*) {
      return std::optional<acl::AclMessage>();  // sent on arrival
    };
    responder_ = static_cast<platform::RequestResponder*>(
        add_behaviour(std::make_unique<platform::RequestResponder>(handlers)));
    add_behaviour(std::make_unique<FunctionTicker>(options_.frame_period, [this] { move(); }));
  }
  void take_down() override {
    try {
      platform().df().deregister(aid());
    } catch (const platform::DfError&) {
    }
  }

 private:
  platform::RequestResponder::Response on_request(const acl::AclMessage& request) {
    const ArenaGoal* goal = nullptr;
    for (const auto& g : goals_) {
      if (request.content == "(go-to " + g.id + ")") goal = &g;
    }
    if (goal == nullptr)
      throw platform::NotUnderstood("expected (go-to goal-N), got " + request.content);
    std::lock_guard lock(mutex_);
    if (request_) return request.create_reply(acl::Performative::kRefuse);
    request_ = request;
    goal_ = *goal;
    robot_.state = "TO_GOAL";
    return request.create_reply(acl::Performative::kAgree);
  }

  /// One step toward (x, y); true when there.
  bool step_toward(double x, double y) {
    double dx = x - robot_.x, dy = y - robot_.y, distance = std::hypot(dx, dy);
    robot_.heading_degrees = std::atan2(dy, dx) * 180 / M_PI;
    if (distance <= options_.speed) {
      robot_.x = x, robot_.y = y;
      return true;
    }
    robot_.x += dx / distance * options_.speed;
    robot_.y += dy / distance * options_.speed;
    return false;
  }

  void move() {
    std::optional<acl::AclMessage> inform;
    {
      std::lock_guard lock(mutex_);
      if (robot_.state == "TO_GOAL") {
        if (step_toward(goal_.x, goal_.y)) {
          robot_.state = "AT_GOAL";
          wait_ticks_ = 4;
          inform = request_->create_reply(acl::Performative::kInform);
          inform->content = "(done " + goal_.id + ")";
        }
      } else if (robot_.state == "AT_GOAL") {
        if (--wait_ticks_ <= 0) robot_.state = "TO_HOME";
      } else if (robot_.state == "TO_HOME") {
        if (step_toward(home_x_ + 18, home_y_)) {
          robot_.state = "IDLE";
          request_.reset();
          angle_ = 0;
        }
      } else {  // IDLE: circle around home
        angle_ += 0.3;
        step_toward(home_x_ + 18 * std::cos(angle_), home_y_ + 18 * std::sin(angle_));
      }
    }
    if (inform) responder_->send_result(*request_, *inform);
  }

  mutable std::mutex mutex_;  // robot_ is read by the scene's frame thread
  ArenaRobot robot_;
  double home_x_, home_y_, angle_ = 0;
  std::vector<ArenaGoal> goals_;
  ShowcaseOptions options_;
  platform::RequestResponder* responder_ = nullptr;
  std::optional<acl::AclMessage> request_;
  ArenaGoal goal_;
  int wait_ticks_ = 0;
};

ShowcaseScene::ShowcaseScene(platform::Platform& platform,
                             std::function<void(const ArenaSnapshot&)> publish,
                             ShowcaseOptions options)
    : platform_(platform), options_(options), publish_(std::move(publish)) {
  goals_ = {{.id = "goal-1", .x = 320, .y = 320},
            {.id = "goal-2", .x = 300, .y = 90},
            {.id = "goal-3", .x = 210, .y = 210}};
  platform.create_agent<ShowcaseDispatcherAgent>("showcase-dispatcher", goals_, options_);
  agent_names_.push_back("showcase-dispatcher");
  int count = std::max(1, options.robots);
  for (int k = 0; k < count; ++k) {
    std::string id = "robot-" + std::to_string(k + 1);
    ArenaRobot start;
    start.id = id;
    start.x = 60;
    start.y = 400.0 * (k + 1) / (count + 1);
    start.state = "IDLE";
    start.color = kColors[k % std::size(kColors)];
    auto& container = platform.create_container("host-" + id);
    robots_.push_back(
        container.create_agent<ShowcaseRobotAgent>("showcase-" + id, start, goals_, options_));
    agent_names_.push_back("showcase-" + id);
  }
  frames_ = std::thread([this] {
    std::unique_lock lock(mutex_);
    while (!stopping_) {
      lock.unlock();
      if (publish_) publish_(snapshot());
      lock.lock();
      wake_.wait_for(lock, options_.frame_period, [this] { return stopping_; });
    }
  });
}

ShowcaseScene::~ShowcaseScene() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  frames_.join();
  for (const auto& name : agent_names_) platform_.kill_agent(name);
}

ArenaSnapshot ShowcaseScene::snapshot() const {
  ArenaSnapshot frame;
  frame.title = "showcase scene (not the mission)";
  frame.goals = goals_;
  for (const auto& robot : robots_) {
    frame.robots.push_back(robot->robot());
    for (auto& goal : frame.goals) {
      const auto& r = frame.robots.back();
      if (std::hypot(r.x - goal.x, r.y - goal.y) < goal.radius) goal.covered = true;
    }
  }
  return frame;
}

}  // namespace coral::web
