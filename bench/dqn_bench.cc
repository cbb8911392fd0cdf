// DQN benchmark (issue 3): the thesis' network and update (2700-40-40-4 sigmoid, plain SGD 0.1,
// single-sample updates from a full 30 000-transition replay buffer, no target network; thesis
// §2.3.5, SPEC §2.3) in coral against the same in PyTorch (bench/dqn_torch.py), side by side;
// with --full, the whole faithful 20 000-episode DQN run (the thesis: 37 hours in MATLAB).
//
//   dqn_bench [--updates N] [--torch-updates N] [--python /usr/bin/python3] [--torch-script PATH]
//             [--full] [--episodes N] [--json]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "algos/deep/dqn.h"
#include "algos/grid_evaluation.h"
#include "core/json.h"
#include "policy/features.h"
#include "policy/mlp.h"
#include "policy/replay_buffer.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Transition {
  int state, action, next_state;
  bool terminal;
  double reward;
};

/// coral's update, written out exactly as algos/deep/dqn.cc applies it with the thesis preset.
double coral_updates_per_second(long updates) {
  using namespace coral;
  const policy::GridGeometry grid;
  const policy::OneHotPlanes planes(grid);
  policy::Mlp net({2700, 40, 40, 4}, policy::Activation::kSigmoid);
  core::Rng init(0), rng(1);
  net.initialize(init);
  policy::ReplayBuffer<Transition> buffer(30000);
  const int moves[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  int i = 5, j = 5;
  const int goal = grid.state_of(25, 25), obstacle = grid.state_of(15, 15);
  while (!buffer.full()) {
    const int a = static_cast<int>(rng.below(4));
    const int ni = std::clamp(i + moves[a][0], 1, 30), nj = std::clamp(j + moves[a][1], 1, 30);
    const int s = grid.state_of(i, j), s2 = grid.state_of(ni, nj);
    const bool terminal = s2 == goal || s2 == obstacle;
    buffer.push({s, a, s2, terminal, s2 == goal ? 1.0 : s2 == obstacle ? -1.0 : 0.0});
    i = terminal ? 5 : ni;
    j = terminal ? 5 : nj;
  }
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(4);
  auto update = [&] {
    const Transition& t = buffer.sample(rng);
    double y = t.reward;
    if (!t.terminal) y += 0.9 * net.forward_sparse(planes.active(t.next_state)).maxCoeff();
    const double q = net.forward_sparse(planes.active(t.state))[t.action];
    gradient.setZero();
    gradient[t.action] = q - y;
    net.backward(gradient);
    net.sgd_step(0.1);
  };
  for (int n = 0; n < 10000; ++n) update();  // warm-up
  const auto start = Clock::now();
  for (long n = 0; n < updates; ++n) update();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  // Keep the result observable.
  if (!std::isfinite(net.weight(2).sum())) std::fprintf(stderr, "diverged\n");
  return updates / seconds;
}

coral::core::Json run_torch(const std::string& python, const std::string& script, long updates) {
  const std::string command =
      python + " " + script + " --updates " + std::to_string(updates) + " --threads 1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw coral::core::Error("cannot run " + command);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = pclose(pipe);
  if (status != 0)
    throw coral::core::Error("the PyTorch baseline failed: " + command,
                             "is python3-torch installed?");
  return coral::core::Json::parse(out);
}

}  // namespace

int main(int argc, char** argv) {
  long updates = 3'000'000, torch_updates = 30'000;
  int episodes = 20'000;
  bool full = false, json = false;
  std::string python = "/usr/bin/python3", script = CORAL_SOURCE_DIR "/bench/dqn_torch.py";
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) {
        std::fprintf(stderr, "dqn_bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++k];
    };
    if (a == "--updates")
      updates = std::stol(value());
    else if (a == "--torch-updates")
      torch_updates = std::stol(value());
    else if (a == "--python")
      python = value();
    else if (a == "--torch-script")
      script = value();
    else if (a == "--full")
      full = true;
    else if (a == "--episodes")
      episodes = std::stoi(value());
    else if (a == "--json")
      json = true;
    else {
      std::fprintf(stderr, "dqn_bench: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  try {
    coral::core::Json result;
    const double coral_rate = coral_updates_per_second(updates);
    const auto torch = run_torch(python, script, torch_updates);
    const double torch_rate = torch.at("updates_per_second").get<double>();
    result["update"] = {
        {"network", "2700-40-40-4 sigmoid, SGD 0.1, single sample, no target network"},
        {"coral_updates_per_second", coral_rate},
        {"coral_updates", updates},
        {"torch", torch},
        {"ratio", coral_rate / torch_rate}};
    std::printf(
        "DQN update (thesis network, single sample): coral %.0f updates/s, PyTorch %s %.0f "
        "updates/s "
        "(%s, %d thread(s), BLAS %s): %.1fx\n",
        coral_rate, torch.at("torch").get<std::string>().c_str(), torch_rate,
        torch.at("dtype").get<std::string>().c_str(), torch.at("threads").get<int>(),
        torch.at("blas").empty() ? "none found" : torch.at("blas")[0].get<std::string>().c_str(),
        coral_rate / torch_rate);
    std::fflush(stdout);
    if (full) {
      coral::envs::GridWorldConfig c;
      c.random_start = true;
      coral::envs::GridWorld world(c);
      auto config = coral::algos::deep::DqnConfig::thesis();
      config.episodes = episodes;
      config.seed = 1;
      const auto start = Clock::now();
      auto run = coral::algos::deep::train_dqn(world, config);
      const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
      coral::envs::GridWorld test;
      const coral::policy::OneHotPlanes planes(coral::algos::geometry_of(test.config()));
      const auto threshold = static_cast<std::uint64_t>(config.test_epsilon * 4294967296.0);
      const auto eval =
          coral::algos::evaluate_on_grid(test, 200, 2, [&](int s, coral::core::Rng& rng) {
            const std::uint64_t u = rng.next();
            if ((u >> 32) < threshold) return static_cast<int>((u & 0xFFFFFFFFu) % 4);
            const auto& q = run.network.forward_sparse(planes.active(s));
            int best = 0;
            for (int a = 1; a < 4; ++a) best = q[a] > q[best] ? a : best;
            return best;
          });
      result["full_run"] = {{"episodes", episodes},
                            {"wall_seconds", seconds},
                            {"updates", run.updates},
                            {"env_steps", run.total_steps},
                            {"test_success_rate", eval.success_rate},
                            {"test_mean_steps_to_goal", eval.mean_steps_to_goal}};
      std::printf(
          "faithful DQN run: %d episodes, %llu updates, %llu steps in %.1f s (thesis: 37 h); "
          "200 test episodes (epsilon 0.3) from (5,5): success %.1f %%, mean steps to the goal "
          "%.1f\n",
          episodes, static_cast<unsigned long long>(run.updates),
          static_cast<unsigned long long>(run.total_steps), seconds, 100 * eval.success_rate,
          eval.mean_steps_to_goal);
    }
    if (json) std::printf("%s\n", result.dump().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dqn_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
