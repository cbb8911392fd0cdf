// Replays the fuzz corpus (fuzz/corpus) and hostile inputs through the fuzz target's entry point,
// so the target builds and its properties hold in every normal test run, without libFuzzer.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size);

namespace {

int run(const std::string& input) {
  return LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

TEST(FuzzCorpus, EveryCorpusFilePasses) {
  std::filesystem::path dir = std::filesystem::path(CORAL_SOURCE_DIR) / "fuzz" / "corpus";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    EXPECT_EQ(run(buffer.str()), 0) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 5);
}

TEST(FuzzCorpus, HostileInputsPass) {
  EXPECT_EQ(run(std::string(100000, '(')), 0);
  EXPECT_EQ(run(std::string(100000, ')')), 0);
  EXPECT_EQ(run("(inform :content #99999999999\""), 0);
  EXPECT_EQ(run(std::string("(inform :content \"\0\xff\"", 21)), 0);
  EXPECT_EQ(run("(inform :reply-by -99999999T999999999z)"), 0);
}

}  // namespace
