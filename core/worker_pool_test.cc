// core::WorkerPool: every part runs once per run, on its own thread, the caller's part included;
// the ranges cut n items exactly; a part's exception reaches the caller after all parts ended.

#include "core/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace coral::core {
namespace {

TEST(WorkerPool, RunsEveryPartOnceOnItsOwnThreadRunAfterRun) {
  WorkerPool pool(3);
  std::vector<long> sums(3, 0);
  std::vector<std::thread::id> ids(3);
  for (int run = 1; run <= 2000; ++run) {
    pool.run([&](int part) {
      sums[static_cast<std::size_t>(part)] += run;
      ids[static_cast<std::size_t>(part)] = std::this_thread::get_id();
    });
  }
  for (long s : sums) EXPECT_EQ(s, 2000L * 2001 / 2);
  EXPECT_EQ(ids[0], std::this_thread::get_id());
  EXPECT_EQ(std::set<std::thread::id>(ids.begin(), ids.end()).size(), 3u);
}

TEST(WorkerPool, RangesCutTheItemsIntoContiguousPartsWithoutGapOrOverlap) {
  for (int n : {0, 1, 7, 256, 1001}) {
    for (int parts : {1, 2, 3, 8}) {
      int next = 0;
      for (int p = 0; p < parts; ++p) {
        const auto [begin, end] = WorkerPool::range(n, parts, p);
        EXPECT_EQ(begin, next) << n << " " << parts << " " << p;
        EXPECT_LE(end - begin, n / parts + 1);
        next = end;
      }
      EXPECT_EQ(next, n);
    }
  }
}

TEST(WorkerPool, EveryChunkRunsExactlyOnceWhateverTheThreadsAndTheChunkCount) {
  for (int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    for (int chunks : {0, 1, 5, 64, 7, 200}) {  // growing, shrinking and growing again
      std::vector<std::atomic<int>> runs(static_cast<std::size_t>(chunks));
      for (int round = 0; round < 50; ++round)
        pool.for_each_chunk(chunks, [&](int c) { runs[static_cast<std::size_t>(c)].fetch_add(1); });
      for (int c = 0; c < chunks; ++c)
        EXPECT_EQ(runs[static_cast<std::size_t>(c)].load(), 50)
            << threads << " " << chunks << " " << c;
    }
  }
}

TEST(WorkerPool, APartsExceptionReachesTheCallerAndThePoolKeepsWorking) {
  WorkerPool pool(2);
  std::vector<int> done(2, 0);
  EXPECT_THROW(pool.run([&](int part) {
    done[static_cast<std::size_t>(part)] = 1;
    if (part == 1) throw std::runtime_error("part 1 failed");
  }),
               std::runtime_error);
  EXPECT_EQ(done, (std::vector<int>{1, 1}));  // the caller's part ran to its end too
  int count = 0;
  pool.run([&](int part) {
    if (part == 0) ++count;
  });
  EXPECT_EQ(count, 1);
  EXPECT_THROW(WorkerPool(0), std::exception);
}

}  // namespace
}  // namespace coral::core
