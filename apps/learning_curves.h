#pragma once
/// \file
/// Learning curves of `coral mpe train` run folders for `coral plot`: each folder's metrics.csv
/// (its env_steps and mean_return columns, whatever the algorithm's other columns) and
/// summary.json (the run's wall time), folders of one method (the learner's algo, and its
/// opponents where it had some) gathered into one curve: the mean return at each report and its
/// 95 % interval over the folders (Student's t with n − 1 degrees of freedom; none for one
/// folder), against environment steps or against wall time (a report's time taken as its share
/// of the steps times the run's seconds: the runs step at an even rate).

#include <filesystem>
#include <string>
#include <vector>

#include "viz/line_chart.h"

namespace coral::apps {

/// One run folder's curve.
struct RunCurve {
  std::string method;    ///< "qmix", "maddpg vs agent=scripted", …
  std::string scenario;  ///< the env's name in config.json
  std::vector<double> env_steps, mean_return;
  double seconds = 0;  ///< the whole run's wall time (summary.json)
};

/// Whether `dir` is a run folder of `coral mpe train`.
bool is_mpe_training(const std::filesystem::path& dir);
/// Reads it; throws core::Error naming the file and the line that is wrong.
RunCurve read_run_curve(const std::filesystem::path& dir);

/// t_{0.975} for `dof` degrees of freedom (1.96 beyond 30).
double t_quantile_975(int dof);

/// One series per method (in the order first seen), over the reports every folder of it has.
/// `wall_time`: x is seconds, else environment steps.
std::vector<viz::Series> method_series(const std::vector<RunCurve>& runs, bool wall_time);

}  // namespace coral::apps
