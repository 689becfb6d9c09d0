// run_threads and parallel_for: every item once, on the asked number of
// threads, errors rethrown by the lowest index, nothing left running.

#include "isc/core/parallel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

TEST(ResolveThreads, ZeroMeansOnePerCoreAndPositiveIsKept) {
  EXPECT_EQ(isc::resolve_threads(3), 3);
  EXPECT_EQ(isc::resolve_threads(0), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  EXPECT_GE(isc::resolve_threads(-2), 1);
}

TEST(RunThreads, RunsEachShareOnceOnItsOwnThread) {
  for (int threads : {1, 2, 3, 7}) {
    std::mutex lock;
    std::vector<int> seen;
    std::set<std::thread::id> ids;
    int reported_total = 0;
    isc::run_threads(threads, [&](int t, int T) {
      std::lock_guard<std::mutex> guard(lock);
      seen.push_back(t);
      ids.insert(std::this_thread::get_id());
      reported_total = T;
    });
    EXPECT_EQ(reported_total, threads);
    std::sort(seen.begin(), seen.end());
    std::vector<int> expected(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) expected[static_cast<std::size_t>(t)] = t;
    EXPECT_EQ(seen, expected) << threads << " threads";
    EXPECT_EQ(ids.size(), static_cast<std::size_t>(threads));
    if (threads == 1) {
      EXPECT_EQ(*ids.begin(), std::this_thread::get_id()) << "one thread: the caller's";
    } else {
      EXPECT_EQ(ids.count(std::this_thread::get_id()), 0u);
    }
  }
}

TEST(RunThreads, TheLimitCapsTheCountAndZeroWorkStillRunsOnce) {
  int calls = 0, total = 0;
  isc::run_threads(
      8, [&](int, int T) { ++calls, total = T; }, 1);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(total, 1);
  calls = 0;
  isc::run_threads(
      8, [&](int, int T) { ++calls, total = T; }, 0);  // no items: max(1, limit)
  EXPECT_EQ(calls, 1);
  std::atomic<int> shares{0};
  isc::run_threads(
      8, [&](int, int T) { ++shares, total = T; }, 3);
  EXPECT_EQ(shares.load(), 3);
}

TEST(RunThreads, RethrowsTheErrorOfTheLowestShareAfterAllFinish) {
  std::atomic<int> finished{0};
  try {
    isc::run_threads(4, [&](int t, int) {
      ++finished;
      if (t >= 1) throw std::runtime_error("share " + std::to_string(t));
    });
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "share 1");
  }
  EXPECT_EQ(finished.load(), 4);
}

TEST(ParallelFor, RunsEveryItemExactlyOnceAtAnyCount) {
  for (int threads : {1, 2, 3, 16}) {
    for (std::size_t n : {0u, 1u, 2u, 5u, 100u}) {
      std::vector<std::atomic<int>> runs(n);
      isc::parallel_for(n, threads, [&](std::size_t i) { ++runs[i]; });
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(runs[i].load(), 1) << "item " << i << ", " << threads << " threads";
    }
  }
}

TEST(ParallelFor, EveryItemRunsDespiteErrorsAndTheLowestFailingItemIsRethrown) {
  for (int threads : {1, 3}) {
    std::vector<std::atomic<int>> runs(50);
    try {
      isc::parallel_for(runs.size(), threads, [&](std::size_t i) {
        ++runs[i];
        if (i % 7 == 3) throw std::invalid_argument("item " + std::to_string(i));
      });
      FAIL() << "no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_STREQ(e.what(), "item 3") << threads << " threads";
    }
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
  }
}

}  // namespace
