#include "robots/agents/robot_agent.h"

#include <cmath>

#include <spdlog/spdlog.h>

#include "core/error.h"
#include "platform/agent_management.h"
#include "platform/df_client.h"
#include "platform/platform.h"
#include "platform/protocols/request_initiator.h"
#include "robots/agents/mission_content.h"
#include "robots/sim/geometry.h"
#include "robots/sphero/commands.h"

namespace coral::robots::agents {

namespace {
constexpr std::uint8_t kCollisionAsync = 0x07;  // Sphero API v1 collision-detected message

}  // namespace

const char* to_string(RobotState state) {
  switch (state) {
    case RobotState::kIdle:
      return "IDLE";
    case RobotState::kToLocation:
      return "TO_LOCATION";
    case RobotState::kWait:
      return "WAIT";
    case RobotState::kInform:
      return "INFORM";
    case RobotState::kToStation:
      return "TO_STATION";
    case RobotState::kToGoal:
      return "TO_GOAL";
    case RobotState::kHolding:
      return "HOLDING";
  }
  return "?";
}

RobotAgent::RobotAgent(const RobotAgentConfig& config,
                       std::map<std::string, policy::TeamPolicy> policies, sphero::SpheroLink& link,
                       camera::CameraFeedReceiver& feed,
                       std::function<void(const RobotEvent&)> observer)
    : RobotAgent(config, team_motion(std::move(policies), config.robot_index, config.greedy), link,
                 feed, std::move(observer)) {}

RobotAgent::RobotAgent(const RobotAgentConfig& config, std::unique_ptr<TaskMotion> motion,
                       sphero::SpheroLink& link, camera::CameraFeedReceiver& feed,
                       std::function<void(const RobotEvent&)> observer)
    : config_(config),
      motion_(std::move(motion)),
      link_(link),
      feed_(feed),
      observer_(std::move(observer)),
      rng_(config_.seed) {
  core::require(motion_ != nullptr, "robot agent: no motion");
  core::require(config_.robot_index >= 0 && config_.robot_index < motion_->robots(),
                "robot agent: robot index " + std::to_string(config_.robot_index) +
                    " is outside the team's " + std::to_string(motion_->robots()) + " robots");
  positions_.resize(static_cast<std::size_t>(motion_->robots()));
}

platform::DfAgentDescription robot_service_description(const std::string& local_name,
                                                       int robot_index,
                                                       const std::string& protocol) {
  platform::DfAgentDescription description;
  platform::ServiceDescription service;
  service.name = local_name;
  service.type = kRobotService;
  service.protocols = {protocol};
  service.ontologies = {kArenaOntology};
  service.languages = {platform::kSlLanguage};
  service.properties = {{"robot-index", std::to_string(robot_index)}};
  description.services.push_back(service);
  return description;
}

void register_robot_service(platform::Agent& agent, int robot_index, const std::string& protocol) {
  auto description = robot_service_description(agent.local_name(), robot_index, protocol);
  description.name = agent.aid();
  agent.send(platform::df_register_request(agent.platform().df_aid(), description));

  // The DF's answers to the registration (a failure is logged; the broker will not find us).
  const auto df = agent.platform().df_aid();
  agent.add_behaviour(
      std::make_unique<platform::LambdaCyclic>([&agent, df](platform::Behaviour& b) {
        auto m = agent.receive(acl::MessageTemplate::match_sender(df));
        if (!m) return b.block();
        if (m->performative != acl::Performative::kInform &&
            m->performative != acl::Performative::kAgree)
          spdlog::error("{}: the DF answered {}: {}", agent.local_name(),
                        acl::to_string(m->performative), m->content);
      }));
}

bool collision_reported(sphero::SpheroLink& link) {
  bool collided = false;
  while (auto message = link.receive(sim::SimTime(0))) {
    if (const auto* async = std::get_if<sphero::AsyncMessage>(&*message);
        async && async->id == kCollisionAsync) {
      collided = true;
    }
  }
  return collided;
}

bool StaleStop::stop(sphero::SpheroLink& link) {
  if (stopped_) return false;
  link.send(sphero::stop());
  stopped_ = true;
  return true;
}

bool ActionSteps::ready(platform::Behaviour& behaviour, sphero::SpheroLink& link, sim::SimTime now,
                        sim::SimTime settle_time) {
  // A command goes out only when the link's pacing lets it go at once (send() never waits).
  if (now < link.next_send()) {
    behaviour.block_until(platform::Clock::time_point(link.next_send()));
    return false;
  }
  if (step_ == Step::kLook) return true;
  if (now < until_) {
    behaviour.block_until(platform::Clock::time_point(until_));
    return false;
  }
  if (step_ == Step::kRolling) {
    link.send(sphero::stop());
    last_stop_ = now;
    step_ = Step::kSettling;
    until_ = now + settle_time;
    behaviour.block_until(platform::Clock::time_point(until_));
    return false;
  }
  step_ = Step::kLook;
  return true;
}

void ActionSteps::rolled(platform::Behaviour& behaviour, sim::SimTime now, sim::SimTime roll_time) {
  step_ = Step::kRolling;
  until_ = now + roll_time;
  behaviour.block_until(platform::Clock::time_point(until_));
}

void ActionSteps::stayed(platform::Behaviour& behaviour, sim::SimTime now, sim::SimTime wait) {
  step_ = Step::kSettling;
  last_stop_ = now;
  until_ = now + wait;
  behaviour.block_until(platform::Clock::time_point(until_));
}

sim::SimTime RobotAgent::now() const { return clock().now().time_since_epoch(); }

void RobotAgent::frame_arrived() {
  post([this] {
    if (awaiting_frame_ && driver_ != nullptr) {
      awaiting_frame_ = false;
      driver_->restart();
    }
  });
}

RobotStatistics RobotAgent::statistics() const {
  std::lock_guard lock(stats_mutex_);
  return stats_;
}

void RobotAgent::setup() {
  if (config_.led_color) {
    const auto& c = *config_.led_color;
    link_.send(sphero::set_rgb_led(c[0], c[1], c[2]));
  }
  register_robot_service(*this, config_.robot_index, platform::kFipaRequest);

  platform::RequestResponder::Handlers handlers;
  handlers.request = [this](const acl::AclMessage& m) { return on_request(m); };
  handlers.result = [](const acl::AclMessage&, const acl::AclMessage*) {
    return std::optional<acl::AclMessage>();
  };
  auto responder = std::make_unique<platform::RequestResponder>(handlers);
  responder_ = responder.get();
  add_behaviour(std::move(responder));
  driver_ = add_behaviour(
      std::make_unique<platform::LambdaCyclic>([this](platform::Behaviour& b) { drive_step(b); }));
  enter(RobotState::kIdle, "registered with the DF as a robot");
}

void RobotAgent::take_down() {
  if (state_.load() != RobotState::kIdle) link_.send(sphero::stop());
}

void RobotAgent::begin_task(const std::string& task, RobotState state, const std::string& detail) {
  task_ = task;
  motion_->begin(task_);
  task_started_ = last_fresh_ = now();
  enter(state, detail);
}

platform::RequestResponder::Response RobotAgent::on_thesis_job(const acl::AclMessage& request) {
  const RobotState state = state_.load();
  // Like the thesis' robots: busy from the agree until the inform; on the way back to its
  // station (no request pending) it takes the next job.
  if (state != RobotState::kIdle && !(state == RobotState::kToStation && !stations_request_)) {
    acl::AclMessage refuse = request.create_reply(acl::Performative::kRefuse);
    refuse.content = std::string("busy: the robot is ") + to_string(state);
    return refuse;
  }
  landmarks_request_ = request;
  covered_since_ = sim::SimTime(-1);
  last_failure_.clear();
  begin_task(kLandmarksTask, RobotState::kToLocation, "a job of the thesis' broker");
  driver_->restart();
  return request.create_reply(acl::Performative::kAgree);
}

platform::RequestResponder::Response RobotAgent::on_request(const acl::AclMessage& request) {
  if (config_.thesis_jobs) return on_thesis_job(request);
  const NavigateAction nav = parse_navigate(request);  // NotUnderstood for a bad content
  auto refuse = [&](const std::string& why) {
    acl::AclMessage r = request.create_reply(acl::Performative::kRefuse);
    r.content = platform::error_content(nav.action, "busy", why);
    return r;
  };
  const RobotState state = state_.load();
  if (nav.task == kLandmarksTask) {
    if (state != RobotState::kIdle)
      return refuse(std::string("the robot is in state ") + to_string(state));
    landmarks_request_ = request;
    covered_since_ = sim::SimTime(-1);
    last_failure_.clear();
    begin_task(kLandmarksTask, RobotState::kToLocation, "task landmarks");
  } else {
    if (stations_request_) return refuse("a stations request is already pending");
    stations_request_ = request;
    if (state == RobotState::kInform) {
      // Holding the landmark since it informed: the whole team is done, go back.
      begin_task(kStationsTask, RobotState::kToStation, "task stations");
    } else if (state == RobotState::kIdle) {
      if (!last_failure_.empty()) {
        // The last return to the stations failed (e.g. a collision): report it now.
        const std::string why = last_failure_;
        last_failure_.clear();
        acl::AclMessage failure = request.create_reply(acl::Performative::kFailure);
        failure.content = platform::error_content(nav.action, why.substr(0, why.find(':')), why);
        stations_request_.reset();
        return failure;
      }
      begin_task(kStationsTask, RobotState::kToStation, "task stations");
    }
  }
  driver_->restart();
  acl::AclMessage agree = request.create_reply(acl::Performative::kAgree);
  agree.content = "(" + nav.action.to_string() + " true)";
  return agree;
}

void RobotAgent::enter(RobotState state, const std::string& detail) {
  state_.store(state);
  steps_.reset();
  if (observer_) observer_({local_name(), state, now(), detail});
}

void RobotAgent::answer(std::optional<acl::AclMessage>& request, acl::Performative performative,
                        const std::string& proposition, const std::string& detail) {
  if (!request) return;
  acl::AclMessage result = request->create_reply(performative);
  if (config_.thesis_jobs) {  // the thesis' robots inform "Job is done!"
    result.content =
        performative == acl::Performative::kInform ? "Job is done!" : proposition + ": " + detail;
    responder_->send_result(*request, std::move(result));
    request.reset();
    return;
  }
  const NavigateAction nav = parse_navigate(*request);
  result.content = performative == acl::Performative::kInform
                       ? platform::done_content(nav.action)
                       : platform::error_content(nav.action, proposition, detail);
  responder_->send_result(*request, std::move(result));
  request.reset();
}

void RobotAgent::finish_with_failure(const std::string& proposition, const std::string& detail) {
  link_.send(sphero::stop());
  const bool had_request = landmarks_request_ || stations_request_;
  answer(landmarks_request_, acl::Performative::kFailure, proposition, detail);
  answer(stations_request_, acl::Performative::kFailure, proposition, detail);
  last_failure_ = had_request ? "" : proposition + ": " + detail;
  enter(RobotState::kIdle, proposition + ": " + detail);
}

RobotAgent::Fixes RobotAgent::read_positions(std::vector<policy::XY>& positions) {
  const int n = motion_->robots();
  positions.resize(static_cast<std::size_t>(n));
  // Decide only on a frame taken after the last action came to rest, never on an older one.
  const sim::SimTime rest = steps_.last_stop() + config_.settle_time / 2;
  bool old = false;
  for (int i = 0; i < n; ++i) {
    const auto fix = feed_.fresh(static_cast<std::uint16_t>(i));
    if (!fix || !fix->observation.detected()) return Fixes::kStale;
    old = old || fix->capture_time < rest;
    positions[static_cast<std::size_t>(i)] = {fix->observation.x, fix->observation.y};
  }
  return old ? Fixes::kOld : Fixes::kReady;
}

bool RobotAgent::goals_covered(const std::vector<policy::XY>& positions, const std::string& task,
                               double distance) const {
  const auto& goals = motion_->goals(task);
  std::vector<bool> used(positions.size(), false);
  for (const auto& goal : goals) {
    bool covered = false;
    for (std::size_t r = 0; r < positions.size() && !covered; ++r) {
      if (!used[r] && std::hypot(positions[r].x - goal.x, positions[r].y - goal.y) < distance) {
        used[r] = covered = true;
      }
    }
    if (!covered) return false;
  }
  return true;
}

bool RobotAgent::check_collision() {
  const bool collided = collision_reported(link_);
  if (collided) {
    std::lock_guard lock(stats_mutex_);
    ++stats_.collisions;
  }
  return collided;
}

void RobotAgent::move(platform::Behaviour& behaviour, const std::vector<policy::XY>& positions,
                      sim::SimTime now) {
  const GoalMove move = motion_->act(task_, positions, rng_);
  std::lock_guard lock(stats_mutex_);
  stats_.shielded += move.shielded ? 1 : 0;
  stats_.escapes += move.escaped ? 1 : 0;
  if (move.action == policy::FleetObservationSpec::kStay) {
    // Stay one action's time: look again after a roll and a settle.
    return steps_.stayed(behaviour, now, config_.roll_time + config_.settle_time);
  }
  link_.send(sphero::roll(config_.roll_speed, sim::heading_for_action(move.action)));
  steps_.rolled(behaviour, now, config_.roll_time);
  ++stats_.actions;
}

void RobotAgent::wait_for_frame(platform::Behaviour& behaviour, sim::SimTime timeout) {
  awaiting_frame_ = true;  // a frame event (frame_arrived) ends the wait early
  behaviour.block(timeout);
}

void RobotAgent::drive_step(platform::Behaviour& behaviour) {
  const sim::SimTime t = now();
  if (state_.load() == RobotState::kIdle) return behaviour.block();
  // One action: roll (sent by look), stop after roll_time, look again after settle_time.
  if (steps_.ready(behaviour, link_, t, config_.settle_time)) look(behaviour, t);
}

void RobotAgent::look(platform::Behaviour& behaviour, sim::SimTime now) {
  const RobotState state = state_.load();
  awaiting_frame_ = false;
  if (check_collision()) return finish_with_failure("collision", "the robot reported a collision");
  if (now - task_started_ > config_.task_limit)
    return finish_with_failure("timeout", "task " + task_ + " took too long");
  if (state == RobotState::kInform) {
    // The robot holds its landmark (it stands still) until the broker, having every robot's
    // inform, sends the stations task: leaving now could strand a teammate that is still
    // waiting (SPEC §6.1 as coral runs it; see robot_agent.h).
    answer(landmarks_request_, acl::Performative::kInform);
    if (config_.thesis_jobs)  // the thesis' robots drive back at once
      return begin_task(kStationsTask, RobotState::kToStation, "back to its station");
    return behaviour.block();
  }
  std::vector<policy::XY>& positions = positions_;
  const Fixes fixes = read_positions(positions);
  if (fixes == Fixes::kOld) {
    if (now - last_fresh_ > config_.stale_limit)
      return finish_with_failure("stale-camera", "no new camera frame");
    return wait_for_frame(behaviour, config_.stale_pause / 4);
  }
  if (fixes == Fixes::kStale) {
    if (stale_.stop(link_)) {
      std::lock_guard lock(stats_mutex_);
      ++stats_.stale_stops;
    }
    if (now - last_fresh_ > config_.stale_limit)
      return finish_with_failure("stale-camera", "no fresh camera fix");
    return wait_for_frame(behaviour, config_.stale_pause);
  }
  stale_.clear();
  last_fresh_ = now;
  if (state == RobotState::kWait) {
    if (goals_covered(positions, task_, config_.success_distance + config_.wait_tolerance)) {
      uncovered_since_ = sim::SimTime(-1);
      if (covered_since_ < sim::SimTime(0)) covered_since_ = now;
      if (now - covered_since_ >= config_.wait_time)
        return enter(RobotState::kInform, "goals covered for the wait time");
    } else {
      // Noise makes single frames miss; only a quarter of the wait time uncovered restarts it.
      if (uncovered_since_ < sim::SimTime(0)) uncovered_since_ = now;
      if (now - uncovered_since_ >= config_.wait_time / 4) covered_since_ = sim::SimTime(-1);
      if (now - uncovered_since_ >= config_.wait_time)
        return enter(RobotState::kToLocation, "a landmark was left");
    }
    return behaviour.block(config_.stale_pause);
  }
  if (goals_covered(positions, task_, config_.success_distance)) {
    if (state == RobotState::kToLocation) {
      covered_since_ = now;
      uncovered_since_ = sim::SimTime(-1);
      return enter(RobotState::kWait, "every landmark covered");
    }
    enter(RobotState::kIdle, "back at the stations");
    return answer(stations_request_, acl::Performative::kInform);
  }
  move(behaviour, positions, now);
}

}  // namespace coral::robots::agents
