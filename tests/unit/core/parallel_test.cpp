#include <papilio/core/parallel.hpp>

#include <atomic>
#include <cstddef>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace papilio {
namespace {

TEST(ParallelFor, RunsEveryJobOnce) {
  std::vector<std::atomic<int>> runs(1000);
  parallel_for(runs.size(), 0, [&](std::size_t i) { ++runs[i]; });
  for (std::size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i], 1) << i;
}

// Every item in exactly one block, blocks no longer than asked, the last one short: for sizes
// below, at and beyond one block.
TEST(ParallelBlocks, CoverEveryItemOnceInBoundedBlocks) {
  for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(64), std::size_t(65), std::size_t(1000)}) {
    std::vector<std::atomic<int>> seen(n);
    std::atomic<std::size_t> longest{0};
    parallel_blocks(n, 64, [&](std::size_t first, std::size_t end) {
      ASSERT_LT(first, end);
      ASSERT_LE(end, n);
      std::size_t len = end - first, prev = longest.load();
      while (len > prev && !longest.compare_exchange_weak(prev, len)) {
      }
      for (std::size_t i = first; i < end; ++i) ++seen[i];
    });
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(seen[i], 1) << "n " << n << " item " << i;
    EXPECT_LE(longest.load(), 64u) << n;
  }
}

TEST(ParallelBlocks, NestedInsideAJobRunsOnThatWorker) {
  std::vector<std::atomic<int>> seen(4 * 300);
  parallel_for(4, 0, [&](std::size_t job) {
    parallel_blocks(300, 7, [&](std::size_t first, std::size_t end) {
      for (std::size_t i = first; i < end; ++i) ++seen[job * 300 + i];
    });
  });
  for (std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], 1) << i;
}

TEST(ThreadLimit, CapsTheLoopsOfItsThreadAndRestoresTheOuterLimit) {
  EXPECT_EQ(thread_count(4), 4u);
  {
    const ThreadLimit one(1);
    EXPECT_EQ(thread_count(4), 1u);
    EXPECT_EQ(thread_count(0), 1u);
    std::set<std::thread::id> workers;
    std::mutex lock;
    parallel_for(64, 4, [&](std::size_t) {
      const std::lock_guard<std::mutex> guard(lock);
      workers.insert(std::this_thread::get_id());
    });
    EXPECT_EQ(workers, std::set<std::thread::id>{std::this_thread::get_id()});
    {
      const ThreadLimit three(3);
      EXPECT_EQ(thread_count(8), 3u);
    }
    EXPECT_EQ(thread_count(8), 1u);
  }
  EXPECT_EQ(thread_count(4), 4u);
}

}  // namespace
}  // namespace papilio
