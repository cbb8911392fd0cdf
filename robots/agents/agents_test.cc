// The robot and broker agents of SPEC §6.1 on the simulated robots and camera: the mission
// content language and whole missions with real agents, ACL messages and UDP camera datagrams —
// in the platform's virtual time, so faster than real time.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include <filesystem>
#include "platform/protocols/request_responder.h"

#include "platform/test_util.h"
#include "robots/agents/mission.h"
#include "robots/agents/mission_content.h"
#include "robots/agents/showcase.h"
#include "robots/camera/udp.h"

namespace coral::robots::agents {
namespace {

// The thesis' learned actor weights (SPEC §4, Table 5.1) as team policies, built with policy/
// alone: column c of the CSV is agent c % 2 of task c / 2.
policy::TeamPolicy table_policy(const std::string& task) {
  std::ifstream in(std::string(CORAL_DATA_DIR) + "/table5_1.csv");
  EXPECT_TRUE(in.good());
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> columns(4);
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field;
    for (auto& column : columns) {
      std::getline(fields, field, ',');
      column.push_back(std::stod(field));
    }
  }
  std::vector<policy::XY> goals = task == kLandmarksTask
                                      ? std::vector<policy::XY>{{200, 200}, {300, 200}}
                                      : std::vector<policy::XY>{{100, 100}, {100, 300}};
  policy::TeamFeatures features(policy::TeamFeatureSet::kBearings, goals, 399 * std::sqrt(2.0),
                                22.0);
  policy::TeamPolicy team("table5.1", features, policy::ActionRule::kSoftmax, false);
  const int first = task == kLandmarksTask ? 0 : 2;
  team.weights()[0].set_weights(columns[first]);
  team.weights()[1].set_weights(columns[first + 1]);
  return team;
}

TEST(MissionContent, NavigateRoundTripAndErrors) {
  acl::AgentId robot("robot0@coral");
  acl::AclMessage request(acl::Performative::kRequest);
  request.content = navigate_content(robot, kLandmarksTask);
  EXPECT_EQ(request.content,
            "((action (agent-identifier :name robot0@coral) (navigate :task landmarks)))");
  EXPECT_EQ(parse_navigate(request).task, "landmarks");
  request.content = navigate_content(robot, "kitchen");
  EXPECT_THROW(parse_navigate(request), platform::NotUnderstood);
  request.content = "((action (agent-identifier :name robot0@coral) (dance :task landmarks)))";
  EXPECT_THROW(parse_navigate(request), platform::NotUnderstood);
  request.content = "((action (agent-identifier :name robot0@coral) (navigate))";
  EXPECT_THROW(parse_navigate(request), platform::NotUnderstood);
}

MissionConfig virtual_time(std::uint64_t seed) {
  MissionConfig config;
  config.speed = 0;
  config.seed = seed;
  config.wall_limit = std::chrono::milliseconds(60000);
  return config;
}

TEST(Mission, SucceedsInVirtualTimeWithTheThesisPolicies) {
  std::vector<std::string> states;
  auto config = virtual_time(1);
  const auto result =
      run_mission(table_policy(kLandmarksTask), table_policy(kStationsTask), config);
  ASSERT_TRUE(result.success) << result.outcome.detail;
  EXPECT_TRUE(result.contacts.empty());
  // The ACL conversation of SPEC §6.1, in order for each robot.
  for (const std::string robot : {"robot0", "robot1"}) {
    std::vector<std::string> messages, states;
    for (const auto& e : result.timeline) {
      if (e.kind == "acl" && e.text.find("broker -> " + robot + "  request") == 0)
        messages.push_back("request");
      if (e.kind == "acl" && e.text.find(robot + " -> broker  agree") == 0)
        messages.push_back("agree");
      if (e.kind == "acl" && e.text.find(robot + " -> broker  inform") == 0)
        messages.push_back("inform");
      if (e.kind == "state" && e.text.find(robot + "  ") == 0) {
        const std::string rest = e.text.substr(robot.size() + 2);
        states.push_back(rest.substr(0, rest.find(' ')));
      }
    }
    const std::vector<std::string> conversation = {"request", "agree", "inform",
                                                   "request", "agree", "inform"};
    const std::vector<std::string> machine = {"IDLE",   "TO_LOCATION", "WAIT",
                                              "INFORM", "TO_STATION",  "IDLE"};
    EXPECT_EQ(messages, conversation) << robot;
    EXPECT_EQ(states, machine) << robot;
  }
  // The end of a task is the team's: no robot leaves its landmark (TO_STATION) before every
  // robot has informed the broker and the broker has sent the stations task.
  std::size_t last_inform = 0, first_return = result.timeline.size(), stations_request = 0;
  int informs = 0;
  for (std::size_t i = 0; i < result.timeline.size(); ++i) {
    const auto& e = result.timeline[i];
    const bool robot_inform = e.kind == "acl" && e.text.find("robot") == 0 &&
                              e.text.find(" -> broker  inform") != std::string::npos;
    if (robot_inform && informs++ < 2) last_inform = i;
    if (e.kind == "acl" && e.text.find("broker -> robot") == 0 &&
        e.text.find("stations") != std::string::npos && !stations_request)
      stations_request = i;
    if (e.kind == "state" && e.text.find("TO_STATION") != std::string::npos)
      first_return = std::min(first_return, i);
  }
  EXPECT_EQ(informs, 4);
  EXPECT_LT(last_inform, stations_request);
  EXPECT_LT(stations_request, first_return);
  // Registration and search went through the DF over ACL.
  int df_requests = 0;
  for (const auto& e : result.timeline)
    df_requests += e.text.find(" -> df  request") != std::string::npos;
  EXPECT_GE(df_requests, 4);  // 3 registrations, at least one search
  // The robots really drove: about 4 units per action, and ended at the stations.
  for (int r = 0; r < 2; ++r) {
    EXPECT_GT(result.robot_statistics[static_cast<std::size_t>(r)].actions, 40u);
    const auto end = result.trajectories[static_cast<std::size_t>(r)].back();
    double nearest = 1e9;
    for (auto s : result.stations) nearest = std::min(nearest, (end - s).norm());
    EXPECT_LT(nearest, 6.0);
  }
  EXPECT_GT(result.sim_seconds, 5.0);
  EXPECT_LT(result.wall_seconds, result.sim_seconds);  // faster than real time
}

// Teams larger than 16 (an old fixed action buffer overflowed on them): every robot agent acts
// on the whole team's policy; more than the mission allows is refused naming the limit.
TEST(Mission, SeventeenRobotsAllActAndTooManyAreRefused) {
  auto untrained = [](double y) {  // zero weights: every action equally likely
    std::vector<policy::XY> goals;
    for (int i = 0; i < 17; ++i) goals.push_back({24.0 + 22.0 * i, y});
    policy::TeamFeatures features(policy::TeamFeatureSet::kLocal, goals, 400 * std::sqrt(2.0),
                                  22.0);
    return policy::TeamPolicy("untrained", features, policy::ActionRule::kSoftmax, false);
  };
  auto config = virtual_time(4);
  config.robots = 17;
  config.wall_limit = std::chrono::milliseconds(3000);
  const auto result = run_mission(untrained(150), untrained(380), config);
  ASSERT_EQ(result.robot_statistics.size(), 17u);
  for (const auto& s : result.robot_statistics) EXPECT_GT(s.actions, 0u);
  config.robots = kMaxMissionRobots + 1;
  try {
    run_mission(untrained(150), untrained(380), config);
    ADD_FAILURE() << "no error for " << config.robots << " robots";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("1..64"), std::string::npos) << e.what();
  }
}

// Threads of this process now (Linux).
int thread_count() {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator("/proc/self/task"))
    ++n;
  return n;
}

// A robot agent costs no thread: 2 robots and 16 robots run on the same number of threads (the
// containers' workers, the feed's reader), and every robot agent acts.
TEST(Mission, TheThreadCountDoesNotGrowWithTheRobots) {
  auto untrained = [](int robots, double y) {
    std::vector<policy::XY> goals;
    for (int i = 0; i < robots; ++i) goals.push_back({24.0 + 22.0 * i, y});
    policy::TeamFeatures features(policy::TeamFeatureSet::kLocal, goals, 400 * std::sqrt(2.0),
                                  22.0);
    return policy::TeamPolicy("untrained", features, policy::ActionRule::kSoftmax, false);
  };
  std::vector<int> most;
  for (int robots : {2, 16}) {
    auto config = virtual_time(7);
    config.robots = robots;
    config.robot.task_limit = sim::milliseconds(5000);  // untrained: ends by the time limit
    std::atomic<int> peak{0}, frames{0};
    config.on_frame = [&](std::uint16_t) {
      peak = std::max(peak.load(), thread_count());
      ++frames;
    };
    const auto result = run_mission(untrained(robots, 150), untrained(robots, 380), config);
    ASSERT_GT(frames.load(), 10);
    ASSERT_EQ(result.robot_statistics.size(), static_cast<std::size_t>(robots));
    for (const auto& s : result.robot_statistics) EXPECT_GT(s.actions, 0u);
    most.push_back(peak.load());
  }
  EXPECT_EQ(most[0], most[1]) << "threads with 2 robots: " << most[0] << ", with 16: " << most[1];
}

// A running mission ends at cancel() (a dashboard's showcase stops this way), in real time.
TEST(Mission, CancelEndsARunningMission) {
  MissionConfig config;
  config.speed = 1;
  config.wall_limit = std::chrono::milliseconds(60000);
  Mission* running = nullptr;
  std::atomic<int> frames{0};
  config.on_frame = [&](std::uint16_t) {
    if (++frames == 5) running->cancel();
  };
  Mission mission(table_policy(kLandmarksTask), table_policy(kStationsTask), config);
  running = &mission;
  const auto result = mission.run();
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.outcome.detail, "the mission was cancelled");
  EXPECT_LT(result.wall_seconds, 30.0);
  EXPECT_THROW(mission.run(), core::Error);  // once
}

// The showcase runs one mission after another, each on a fresh platform the hooks see, and stops
// at once when destroyed mid-mission.
TEST(Showcase, RunsMissionsOneAfterAnotherAndStopsWhenDestroyed) {
  MissionConfig config;
  config.speed = 25;  // scaled real time: a mission of ~20 simulated seconds in under a second
  std::atomic<int> starts{0}, ends{0};
  config.on_platform_start = [&](platform::Platform&) { ++starts; };
  config.on_platform_end = [&](platform::Platform&) { ++ends; };
  {
    Showcase showcase(table_policy(kLandmarksTask), table_policy(kStationsTask), config);
    ASSERT_TRUE(platform::testing::eventually([&] { return showcase.runs() >= 2; },
                                              std::chrono::seconds(60)));
    EXPECT_GE(showcase.successes(), 1);
  }
  EXPECT_GE(starts.load(), 2);
  EXPECT_EQ(starts.load(), ends.load());  // the running one was cancelled and wound down
  config.robots = 3;                      // the policies drive 2
  EXPECT_THROW(Showcase(table_policy(kLandmarksTask), table_policy(kStationsTask), config),
               core::Error);
}

TEST(Mission, MalformedDatagramsAreCountedAndIgnored) {
  auto config = virtual_time(2);
  std::atomic<int> sent{0};
  std::unique_ptr<camera::UdpSender> garbage;
  std::mutex mutex;
  config.on_frame = [&](std::uint16_t port) {
    std::lock_guard lock(mutex);
    if (!garbage) garbage = std::make_unique<camera::UdpSender>(camera::kLocalBroadcast, port);
    if (sent.load() >= 200) return;
    const std::vector<std::uint8_t> junk = {'n', 'o', 't', ' ', 'a',  ' ', 'f',
                                            'r', 'a', 'm', 'e', 0xFF, 0x00};
    garbage->send(junk);
    ++sent;
  };
  const auto result =
      run_mission(table_policy(kLandmarksTask), table_policy(kStationsTask), config);
  std::string stats;
  for (const auto& f : result.feed_statistics)
    stats += " [accepted " + std::to_string(f.accepted) + ", stale " + std::to_string(f.stale) +
             ", out of order " + std::to_string(f.out_of_order) + ", malformed " +
             std::to_string(f.malformed()) + "]";
  ASSERT_TRUE(result.success) << result.outcome.detail << stats << " frames "
                              << result.frames_captured;
  EXPECT_EQ(sent.load(), 200);
  for (const auto& s : result.feed_statistics) {
    EXPECT_EQ(s.malformed(), 200u);  // the robots' feed saw each and counted it
    EXPECT_GT(s.accepted, 100u);
  }
}

// Camera noise (the low preset: σ = 1 unit, 30 ms latency, misses, swaps) with 10 % of the
// frames dropped: the mission succeeds in at least 90 % of 50 seeded runs, and no robot ever
// touches another.
TEST(Mission, NoisyCameraFiftySeeds) {
  int successes = 0, contacts = 0;
  std::size_t stale_stops = 0;
  std::uint32_t dropped = 0, captured = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    auto config = virtual_time(100 + seed);
    config.noise = camera::CameraNoise::low();
    config.noise.drop_probability = 0.10;
    const auto result =
        run_mission(table_policy(kLandmarksTask), table_policy(kStationsTask), config);
    successes += result.success;
    contacts += static_cast<int>(result.contacts.size());
    dropped += result.frames_dropped;
    captured += result.frames_captured;
    for (const auto& s : result.robot_statistics) stale_stops += s.stale_stops;
    if (!result.success) {
      std::string tail;
      for (std::size_t k = result.timeline.size() > 8 ? result.timeline.size() - 8 : 0;
           k < result.timeline.size(); ++k)
        tail += "\n  " + std::to_string(result.timeline[k].time) + " " + result.timeline[k].text;
      for (const auto& t : result.trajectories)
        if (!t.empty())
          tail += "\n  end at " + std::to_string(t.back().x) + "," + std::to_string(t.back().y);
      ADD_FAILURE() << "seed " << seed << ": " << result.outcome.detail << tail;
    }
  }
  RecordProperty("successes", successes);
  EXPECT_GE(successes, 45);
  EXPECT_EQ(contacts, 0);
  EXPECT_GT(dropped, captured / 20);  // the drops really happened
}

}  // namespace
}  // namespace coral::robots::agents
