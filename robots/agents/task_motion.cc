#include "robots/agents/task_motion.h"

#include <cmath>

#include "core/assignment.h"
#include "core/error.h"
#include "robots/agents/mission_content.h"

namespace coral::robots::agents {

namespace {

class TeamMotion : public TaskMotion {
 public:
  TeamMotion(std::map<std::string, policy::TeamPolicy> policies, int robot, bool greedy)
      : policies_(std::move(policies)), robot_(robot), greedy_(greedy) {
    for (const char* task : {kLandmarksTask, kStationsTask}) {
      auto it = policies_.find(task);
      if (it == policies_.end())
        throw core::Error(std::string("robot agent: no policy for the ") + task + " task");
      if (robot < 0 || robot >= it->second.num_agents())
        throw core::Error("robot agent: robot index " + std::to_string(robot) + " is outside the " +
                          task + " policy's " + std::to_string(it->second.num_agents()) +
                          " robots");
    }
    if (policies_.at(kLandmarksTask).num_agents() != policies_.at(kStationsTask).num_agents())
      throw core::Error(
          "robot agent: the landmarks and stations policies drive different numbers of robots");
    actions_.resize(static_cast<std::size_t>(robots()));
  }
  int robots() const override { return policies_.at(kLandmarksTask).num_agents(); }
  const std::vector<policy::XY>& goals(const std::string& task) const override {
    return policies_.at(task).features().goals();
  }
  void begin(const std::string&) override {}
  GoalMove act(const std::string& task, const std::vector<policy::XY>& positions,
               core::Rng& rng) override {
    policies_.at(task).act(positions, rng, greedy_, actions_);  // sized for the team
    GoalMove move;
    move.action = actions_[static_cast<std::size_t>(robot_)];
    return move;
  }

 private:
  std::map<std::string, policy::TeamPolicy> policies_;
  int robot_;
  bool greedy_;
  std::vector<int> actions_;  // every robot's action of one step
};

class SharedMotion : public TaskMotion {
 public:
  SharedMotion(const SharedTasks& tasks, int robot)
      : driver_(checked_policy(tasks), tasks.shield), robot_(robot) {
    goals_[kLandmarksTask] = tasks.landmarks;
    goals_[kStationsTask] = tasks.stations;
    const int n = static_cast<int>(tasks.stations.size());
    if (robot < 0 || robot >= n)
      throw core::Error("robot agent: robot index " + std::to_string(robot) +
                        " is outside the mission's " + std::to_string(n) + " robots");
    goal_[kLandmarksTask] = tasks.landmarks[static_cast<std::size_t>(
        thesis_landmark_of(tasks.stations, tasks.landmarks)[static_cast<std::size_t>(robot)])];
    goal_[kStationsTask] = tasks.stations[static_cast<std::size_t>(robot)];
    others_.reserve(tasks.stations.size());
  }
  int robots() const override { return static_cast<int>(goals_.at(kStationsTask).size()); }
  const std::vector<policy::XY>& goals(const std::string& task) const override {
    return goals_.at(task);
  }
  void begin(const std::string&) override { driver_.reset(); }
  GoalMove act(const std::string& task, const std::vector<policy::XY>& positions,
               core::Rng& rng) override {
    const policy::XY self = positions[static_cast<std::size_t>(robot_)], goal = goal_.at(task);
    // At its goal the robot holds it, standing still, as the fleet's robots do: the team's
    // coverage is then a matter of the camera's fixes, not of a policy nudging it about.
    if (std::hypot(self.x - goal.x, self.y - goal.y) < driver_.policy().spec().success_distance)
      return {};
    others_.clear();
    for (std::size_t k = 0; k < positions.size(); ++k)
      if (static_cast<int>(k) != robot_) others_.push_back(positions[k]);
    return driver_.decide(self, goal, others_, rng);
  }

 private:
  static policy::FleetPolicy checked_policy(const SharedTasks& tasks) {
    if (!tasks.policy) throw core::Error("robot agent: the shared tasks have no policy");
    if (tasks.landmarks.size() != tasks.stations.size() || tasks.stations.empty())
      throw core::Error("robot agent: " + std::to_string(tasks.landmarks.size()) +
                        " landmarks and " + std::to_string(tasks.stations.size()) +
                        " stations; give one of each per robot");
    return *tasks.policy;
  }
  GoalDriver driver_;
  int robot_;
  std::map<std::string, std::vector<policy::XY>> goals_;
  std::map<std::string, policy::XY> goal_;  // this robot's goal of each task
  std::vector<policy::XY> others_;
};

}  // namespace

std::unique_ptr<TaskMotion> team_motion(std::map<std::string, policy::TeamPolicy> policies,
                                        int robot, bool greedy) {
  return std::make_unique<TeamMotion>(std::move(policies), robot, greedy);
}

std::vector<int> thesis_landmark_of(const std::vector<policy::XY>& stations,
                                    const std::vector<policy::XY>& landmarks) {
  core::require(stations.size() == landmarks.size() && !stations.empty(),
                "robot agent: " + std::to_string(landmarks.size()) + " landmarks and " +
                    std::to_string(stations.size()) + " stations",
                "give one of each per robot");
  const int n = static_cast<int>(stations.size());
  std::vector<double> costs;
  costs.reserve(stations.size() * landmarks.size());
  for (const auto& s : stations)
    for (const auto& l : landmarks) costs.push_back(std::hypot(l.x - s.x, l.y - s.y));
  return core::solve_assignment(costs, n, n).column_of_row;
}

std::unique_ptr<TaskMotion> shared_motion(const SharedTasks& tasks, int robot) {
  return std::make_unique<SharedMotion>(tasks, robot);
}

}  // namespace coral::robots::agents
