#include "core/progress.h"

#include <cstdlib>

#include <unistd.h>

#include <gtest/gtest.h>

namespace coral::core {
namespace {

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(format_duration(4.25), "4.2s");
  EXPECT_EQ(format_duration(185), "3m05s");
  EXPECT_EQ(format_duration(3720), "1h02m");
}

TEST(Progress, DrawsOnlyOnATerminal) {
  {
    Progress progress("test", 10);
    EXPECT_EQ(progress.enabled(), isatty(STDERR_FILENO) == 1);
  }
  setenv("CORAL_PROGRESS", "0", 1);
  Progress progress("test", 10);
  for (int i = 0; i < 1000; ++i) progress.update(i);
  EXPECT_FALSE(progress.enabled());
  unsetenv("CORAL_PROGRESS");
}

}  // namespace
}  // namespace coral::core
