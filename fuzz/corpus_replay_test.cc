// Replays a fuzz target's seed corpus (FUZZ_CORPUS) through its entry point in every normal test
// run, without libFuzzer: the target keeps building with the project's compiler, and its
// properties hold on real bytes (the target aborts on a violated one).

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size);

namespace {

TEST(FuzzCorpusReplay, EverySeedPasses) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FUZZ_CORPUS)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string input = buffer.str();
    EXPECT_EQ(
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size()),
        0)
        << entry.path();
    ++files;
  }
  EXPECT_GE(files, 2) << FUZZ_CORPUS;
}

}  // namespace
