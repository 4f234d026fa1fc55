#include "Core/Common/WorkerPool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace spacetime {
namespace {

TEST(WorkerPool, RunsEveryBlockOnceAndTheFirstOnTheCallingThread) {
  WorkerPool pool(3);
  ASSERT_EQ(pool.size(), 3);
  for (int call = 0; call < 200; ++call) {  // many calls: the hand-over between them must not lose one
    std::vector<int> runs(3, 0);
    std::vector<std::thread::id> ids(3);
    pool.run([&](int b) {
      ++runs[b];
      ids[b] = std::this_thread::get_id();
    });
    EXPECT_EQ(runs, (std::vector<int>{1, 1, 1})) << "call " << call;
    EXPECT_EQ(ids[0], std::this_thread::get_id());
    EXPECT_EQ(std::set<std::thread::id>(ids.begin(), ids.end()).size(), 3u);
  }
}

TEST(WorkerPool, ReturnsOnlyWhenEveryBlockIsDone) {
  WorkerPool pool(2);
  std::atomic<int> done{0};
  pool.run([&](int b) {
    if (b == 1) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ++done;
  });
  EXPECT_EQ(done.load(), 2);
}

TEST(WorkerPool, RethrowsTheLowestFailingBlocksExceptionAfterAllFinish) {
  WorkerPool pool(3);
  std::atomic<int> finished{0};
  try {
    pool.run([&](int b) {
      ++finished;
      if (b >= 1) throw std::runtime_error("block " + std::to_string(b));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "block 1");
  }
  EXPECT_EQ(finished.load(), 3);
  // The pool still works after a failure.
  std::atomic<int> runs{0};
  pool.run([&](int) { ++runs; });
  EXPECT_EQ(runs.load(), 3);
}

TEST(WorkerPool, OfSizeOneRunsOnTheCaller) {
  WorkerPool pool(0);  // clamped to 1
  EXPECT_EQ(pool.size(), 1);
  std::thread::id id;
  pool.run([&](int b) {
    EXPECT_EQ(b, 0);
    id = std::this_thread::get_id();
  });
  EXPECT_EQ(id, std::this_thread::get_id());
}

}  // namespace
}  // namespace spacetime
