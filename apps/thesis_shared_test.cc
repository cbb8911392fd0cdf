// The thesis' mission with the shared goal-assigned policy behind the shield (issue 34), on the
// arena's own layout (envs::arena_for through thesis_shared_tasks) and the built-in policy: the
// teams the MAAC policies cannot keep apart (5, 8, 16) and the thesis' two succeed in virtual time
// without a contact, over several seeds, with the thesis' state machine and conversation; robot
// k's landmark is the stations' optimal assignment; bad configurations are named.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "apps/fleet_task.h"
#include "core/error.h"
#include "envs/arena/arena.h"
#include "robots/agents/mission.h"
#include "robots/agents/mission_test_util.h"

namespace coral::apps {
namespace {

using robots::agents::Mission;
using robots::agents::MissionConfig;
using robots::agents::MissionResult;

MissionConfig shared_mission(int robots, std::uint64_t seed) {
  MissionConfig config;
  config.robots = robots;
  config.speed = 0;  // virtual time
  config.seed = seed;
  config.shared = thesis_shared_tasks("", robots);
  return config;
}

// Every robot went IDLE → TO_LOCATION → WAIT → INFORM → TO_STATION → IDLE (with WAIT ⇄
// TO_LOCATION allowed in between), and the broker's requests were agreed and informed.
void expect_thesis_conversation(const MissionResult& result, int robots) {
  std::map<std::string, std::vector<std::string>> states;
  int requests = 0, agrees = 0, informs = 0;
  for (const auto& e : result.timeline) {
    if (e.kind == "state") {
      const auto space = e.text.find("  ");
      const auto rest = e.text.substr(space + 2);
      states[e.text.substr(0, space)].push_back(rest.substr(0, rest.find(' ')));
    } else if (e.kind == "acl" && e.text.rfind("broker -> robot", 0) == 0) {
      requests += e.text.find("  request [fipa-request]") != std::string::npos;
    } else if (e.kind == "acl" && e.text.rfind("robot", 0) == 0 &&
               e.text.find("-> broker  ") != std::string::npos) {
      agrees += e.text.find("  agree [fipa-request]") != std::string::npos;
      informs += e.text.find("  inform [fipa-request]") != std::string::npos;
    }
  }
  EXPECT_EQ(requests, 2 * robots);
  EXPECT_EQ(agrees, 2 * robots);
  EXPECT_EQ(informs, 2 * robots);
  ASSERT_EQ(static_cast<int>(states.size()), robots);
  for (auto& [robot, seen] : states) {
    seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
    std::vector<std::string> order;
    for (const auto& s : seen)
      if (order.empty() || order.back() != s) order.push_back(s);
    // Leave out a WAIT → TO_LOCATION → WAIT detour: the order of first entries.
    std::vector<std::string> firsts;
    for (const auto& s : order)
      if (std::find(firsts.begin(), firsts.end(), s) == firsts.end() || s == "IDLE")
        firsts.push_back(s);
    EXPECT_EQ(firsts, (std::vector<std::string>{"IDLE", "TO_LOCATION", "WAIT", "INFORM",
                                                "TO_STATION", "IDLE"}))
        << robot;
  }
}

class SharedThesisMission : public ::testing::TestWithParam<int> {};

TEST_P(SharedThesisMission, SucceedsWithoutAContactOverSeeds) {
  const int robots = GetParam();
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    const auto result = Mission(shared_mission(robots, seed)).run();
    EXPECT_TRUE(result.success) << robots << " robots, seed " << seed << ": "
                                << result.outcome.detail;
    EXPECT_TRUE(result.contacts.empty()) << result.contacts.size() << " contacts";
    expect_thesis_conversation(result, robots);
    // Every robot ends back at its own station.
    for (int r = 0; r < robots; ++r) {
      const auto end = result.trajectories[static_cast<std::size_t>(r)].back();
      const auto station = result.stations[static_cast<std::size_t>(r)];
      EXPECT_LT(std::hypot(end.x - station.x, end.y - station.y), 5.0) << "robot" << r;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Teams, SharedThesisMission, ::testing::Values(2, 5, 8, 16));

TEST(SharedThesisTasks, RobotKsLandmarkIsTheStationsOptimalAssignment) {
  // Three robots on the thesis' lines: stations (100,100), (100,200), (100,300); landmarks
  // (200,200), (250,200), (300,200). By hand, the least total is 503.9 (0→1, 1→0, 2→2: 180.3 +
  // 100 + 223.6, tied with 0→2, 1→0, 2→1), below the identity's 515.0; brute force agrees.
  const auto tasks = thesis_shared_tasks("", 3);
  const auto of = robots::agents::thesis_landmark_of(tasks.stations, tasks.landmarks);
  auto cost = [&](const std::vector<int>& order) {
    double total = 0;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const auto& s = tasks.stations[k];
      const auto& l = tasks.landmarks[static_cast<std::size_t>(order[k])];
      total += std::hypot(l.x - s.x, l.y - s.y);
    }
    return total;
  };
  std::vector<int> order = {0, 1, 2};
  double least = 1e9;
  do least = std::min(least, cost(order));
  while (std::next_permutation(order.begin(), order.end()));
  EXPECT_NEAR(least, 100 + std::hypot(150, 100) + std::hypot(200, 100), 1e-9);
  EXPECT_NEAR(cost(of), least, 1e-9);
  EXPECT_EQ(of[1], 0);  // the middle station's landmark is the nearest one in both optima
  // From 5 robots on, the grid: landmark k half a spacing up and right of station k, every goal
  // at least 28 units from every other, all inside the arena.
  for (int n : {5, 16, 64}) {
    const auto t = thesis_shared_tasks("", n);
    ASSERT_EQ(t.stations.size(), static_cast<std::size_t>(n));
    std::vector<policy::XY> all = t.stations;
    all.insert(all.end(), t.landmarks.begin(), t.landmarks.end());
    double nearest = 1e9;
    for (std::size_t i = 0; i < all.size(); ++i) {
      EXPECT_TRUE(all[i].x >= 1 && all[i].x <= 400 && all[i].y >= 1 && all[i].y <= 400);
      for (std::size_t j = i + 1; j < all.size(); ++j)
        nearest = std::min(nearest, std::hypot(all[i].x - all[j].x, all[i].y - all[j].y));
    }
    EXPECT_GT(nearest, 28.0) << n << " robots";
    EXPECT_NEAR(nearest, envs::kArenaGridSpacing / std::sqrt(2.0), 1e-9);
    const auto of = robots::agents::thesis_landmark_of(t.stations, t.landmarks);
    double total = 0;
    for (int k = 0; k < n; ++k)
      total += std::hypot(t.landmarks[static_cast<std::size_t>(of[static_cast<std::size_t>(k)])].x -
                              t.stations[static_cast<std::size_t>(k)].x,
                          t.landmarks[static_cast<std::size_t>(of[static_cast<std::size_t>(k)])].y -
                              t.stations[static_cast<std::size_t>(k)].y);
    EXPECT_NEAR(total, n * envs::kArenaGridSpacing / std::sqrt(2.0), 1e-6);
  }
}

TEST(SharedThesisTasks, BadConfigurationsAreNamed) {
  const auto message = robots::agents::testing::mission_error;
  auto config = shared_mission(4, 0);
  config.shared->landmarks.pop_back();
  EXPECT_NE(message(config).find("3 landmarks and 4 stations for 4 robots"), std::string::npos)
      << message(config);
  config = shared_mission(4, 0);
  config.starts.assign(4, {10, 10});
  EXPECT_NE(message(config).find("start at the stations"), std::string::npos) << message(config);
  config = shared_mission(4, 0);
  config.shared->policy.reset();
  EXPECT_NE(message(config).find("no policy"), std::string::npos) << message(config);
}

}  // namespace
}  // namespace coral::apps
