#include "apps/learning_curves.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "apps/run_folder.h"
#include "core/error.h"
#include "core/json.h"

namespace coral::apps {

namespace fs = std::filesystem;

bool is_mpe_training(const fs::path& dir) {
  if (!fs::exists(dir / RunFolder::kConfig)) return false;
  const auto config = core::read_json_file(dir / RunFolder::kConfig);
  return core::get_field_or<std::string>(config, "command", (dir / RunFolder::kConfig).string(),
                                         "") == "coral mpe train";
}

namespace {

// The method's name (the learner's algo, with its opponents) and the scenario, from config.json.
void method_of(const fs::path& dir, RunCurve& run) {
  const auto config = core::read_json_file(dir / RunFolder::kConfig);
  const std::string where = (dir / RunFolder::kConfig).string();
  const auto learner = core::get_field<core::Json>(config, "learner", where);
  run.method = core::get_field<std::string>(learner, "algo", where + ".learner");
  if (learner.contains("opponents"))
    for (const auto& o : learner["opponents"]) run.method += " vs " + o.get<std::string>();
  if (config.contains("env") && config["env"].contains("name"))
    run.scenario = config["env"]["name"].get<std::string>();
}

}  // namespace

RunCurve read_run_curve(const fs::path& dir) {
  RunCurve run;
  method_of(dir, run);
  const fs::path metrics = dir / RunFolder::kMetrics;
  std::ifstream in(metrics);
  if (!in) throw core::Error(metrics.string() + " cannot be read", "is the run finished?");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string h; std::getline(names, h, ',');) header.push_back(h);
  const auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    if (at == header.end())
      throw core::Error(metrics.string() + " has no " + name + " column (header \"" + line + "\")");
    return static_cast<std::size_t>(at - header.begin());
  };
  const std::size_t steps = column("env_steps"), ret = column("mean_return");
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    double x = 0, y = 0;
    try {
      if (cells.size() != header.size()) throw std::invalid_argument("cells");
      x = std::stod(cells[steps]);
      y = std::stod(cells[ret]);
    } catch (const std::exception&) {
      throw core::Error(metrics.string() + ":" + std::to_string(number) + ": malformed row");
    }
    run.env_steps.push_back(x);
    run.mean_return.push_back(y);
  }
  if (run.env_steps.empty()) throw core::Error(metrics.string() + " has no report");
  const fs::path summary = dir / RunFolder::kSummary;
  if (fs::exists(summary))
    run.seconds =
        core::get_field_or<double>(core::read_json_file(summary), "seconds", summary.string(), 0.0);
  return run;
}

double t_quantile_975(int dof) {
  static constexpr double kT[] = {0,     12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365,
                                  2.306, 2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
                                  2.120, 2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069,
                                  2.064, 2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  return dof >= 1 && dof <= 30 ? kT[dof] : 1.96;
}

std::vector<viz::Series> method_series(const std::vector<RunCurve>& runs, bool wall_time) {
  std::vector<std::string> methods;
  for (const auto& r : runs)
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
      methods.push_back(r.method);
  std::vector<viz::Series> out;
  for (const auto& method : methods) {
    std::vector<const RunCurve*> of;
    std::size_t reports = SIZE_MAX;
    for (const auto& r : runs)
      if (r.method == method) {
        of.push_back(&r);
        reports = std::min(reports, r.env_steps.size());
      }
    viz::Series s;
    const auto n = static_cast<double>(of.size());
    s.name = method + (of.size() > 1 ? " (" + std::to_string(of.size()) + " runs, 95 %)" : "");
    for (std::size_t k = 0; k < reports; ++k) {
      double x = 0, mean = 0, squares = 0;
      for (const RunCurve* r : of) {
        const double last = r->env_steps.back();
        x += wall_time ? r->env_steps[k] / last * r->seconds : r->env_steps[k];
        mean += r->mean_return[k];
      }
      x /= n;
      mean /= n;
      for (const RunCurve* r : of)
        squares += (r->mean_return[k] - mean) * (r->mean_return[k] - mean);
      s.x.push_back(x);
      s.y.push_back(mean);
      if (of.size() > 1)
        s.error.push_back(t_quantile_975(static_cast<int>(of.size()) - 1) *
                          std::sqrt(squares / (n - 1)) / std::sqrt(n));
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace coral::apps
