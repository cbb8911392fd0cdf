// Learning curves from the three kinds of run folder, and errors that name the file and line.
#include "web/run_curves.h"

#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"

namespace coral::web {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("coral_web_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

TEST(RunCurves, BlocksCsvAsWritten) {
  auto dir = fresh_dir("blocks");
  write(dir / "blocks.csv", "block,mean,std,success_rate\n0,-500,20,0.1\n1,-120.5,8,0.9\n");
  auto curve = load_run_curve(dir);
  EXPECT_EQ(curve.source, "blocks.csv");
  ASSERT_EQ(curve.points.size(), 2u);
  EXPECT_DOUBLE_EQ(curve.points[1].mean, -120.5);
  EXPECT_DOUBLE_EQ(curve.points[1].std, 8);
  EXPECT_DOUBLE_EQ(*curve.points[0].success_rate, 0.1);
}

TEST(RunCurves, MetricsCsvGroupedIntoBlocks) {
  auto dir = fresh_dir("metrics");
  write(dir / "metrics.csv", "episode,steps,return\n0,10,-1\n1,10,-3\n2,5,4\n");
  auto curve = load_run_curve(dir, 2);
  ASSERT_EQ(curve.points.size(), 2u);
  EXPECT_DOUBLE_EQ(curve.points[0].mean, -2);
  EXPECT_DOUBLE_EQ(curve.points[0].std, 1);
  EXPECT_DOUBLE_EQ(curve.points[1].mean, 4);
  EXPECT_FALSE(curve.points[0].success_rate);
}

TEST(RunCurves, SeedsAveragedAcrossSeeds) {
  auto dir = fresh_dir("seeds");
  write(dir / "seed-0/metrics.csv", "episode,steps,return,outcome\n0,1,2,success\n1,1,4,timeout\n");
  write(dir / "seed-1/metrics.csv", "episode,steps,return,outcome\n0,1,6,success\n1,1,8,success\n");
  auto curve = load_run_curve(dir, 2);
  ASSERT_EQ(curve.points.size(), 1u);
  EXPECT_DOUBLE_EQ(curve.points[0].mean, 5);  // seed means 3 and 7
  EXPECT_DOUBLE_EQ(curve.points[0].std, 2);
}

TEST(RunCurves, ErrorsNameTheFileAndLine) {
  auto dir = fresh_dir("bad");
  write(dir / "metrics.csv", "episode,steps,return\n0,10,-1\n1,10,oops\n");
  try {
    load_run_curve(dir);
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("metrics.csv:3: \"oops\" in column \"return\""),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load_run_curve(fresh_dir("empty")), core::Error);
  EXPECT_THROW(load_run_curve(dir / "missing"), core::Error);
}

}  // namespace
}  // namespace coral::web
