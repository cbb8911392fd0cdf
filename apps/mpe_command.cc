// coral mpe replay FILE.json --out OUT.json: plays a reference episode of MPE's simple_spread_v3
// (envs/mpe/reference.h: params, initial_state, steps[].actions, the format of data/mpe/) from its
// initial state and writes the same structure with coral's numbers (shortest round-trip text).

#include <cstdio>

#include "apps/command.h"
#include "core/error.h"
#include "core/json.h"
#include "envs/mpe/reference.h"

namespace coral::apps {
namespace {

struct ReplayArgs {
  std::string file, out;
};

void run_replay(const ReplayArgs& a) {
  const core::Json reference = core::read_json_file(a.file);
  const core::Json result = envs::mpe::replay_reference(reference, a.file);
  core::write_json_file(a.out, result);
  std::printf("replayed %zu steps of %s: %s\n", result["steps"].size(), a.file.c_str(),
              a.out.c_str());
}

void setup_mpe(CLI::App& root) {
  CLI::App& mpe = command_group(root, "mpe", "MPE's cooperative navigation, simple_spread_v3");
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* replay = mpe.add_subcommand(
      "replay", "play a reference episode from its initial state and write coral's numbers");
  replay->add_option("file", a->file, "the reference episode (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  replay->add_option("--out", a->out, "where to write the replay (JSON)")->required();
  replay->callback([a] { run_replay(*a); });
}

CORAL_REGISTER_COMMAND("mpe", setup_mpe);

}  // namespace
}  // namespace coral::apps
