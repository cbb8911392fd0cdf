#include "apps/run_folder.h"

#include "core/error.h"

namespace coral::apps {

RunFolder::RunFolder(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (std::filesystem::exists(dir_, ec) && !std::filesystem::is_directory(dir_, ec)) {
    throw core::Error("--out " + dir_.string() + " is a file, not a folder",
                      "give a new or an existing folder");
  }
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw core::Error("cannot create the run folder " + dir_.string() + ": " + ec.message());
}

void RunFolder::write_config(const std::string& command, const core::Json& learner,
                             const std::string& env_name, const core::Json& env_config) const {
  core::write_json_file(file(kConfig), {{"command", command},
                                        {"learner", learner},
                                        {"env", {{"name", env_name}, {"config", env_config}}}});
}

std::filesystem::path RunFolder::write_policy(const policy::PolicyDocument& document) const {
  policy::write_policy_file(file(kPolicy), document);
  return file(kPolicy);
}

void RunFolder::write_metrics(const std::string& csv) const {
  core::write_text_file(file(kMetrics), csv);
}

void RunFolder::write_summary(const core::Json& summary) const {
  core::write_json_file(file(kSummary), summary);
}

}  // namespace coral::apps
