// Cancellation (cancel.h): only a thread in a CancelScope, or one that
// run_threads and parallel_for start from it, throws on a request; they
// carry Cancelled to their caller and stop taking work.

#include "isc/core/cancel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "isc/core/parallel.h"

namespace {

TEST(Cancel, OutsideAScopeARequestIsIgnored) {
  isc::request_cancel();
  EXPECT_NO_THROW(isc::check_cancelled());
  std::thread other([] { EXPECT_NO_THROW(isc::check_cancelled()); });
  other.join();
}

TEST(Cancel, AScopeThrowsOnARequestAndANewScopeForgetsIt) {
  isc::request_cancel();  // before the scope: forgotten when it begins
  {
    const isc::CancelScope scope;
    EXPECT_NO_THROW(isc::check_cancelled());
    isc::request_cancel();
    EXPECT_THROW(isc::check_cancelled(), isc::Cancelled);
    {
      const isc::CancelScope inner;  // nested: the request stands
      EXPECT_THROW(isc::check_cancelled(), isc::Cancelled);
    }
    EXPECT_THROW(isc::check_cancelled(), isc::Cancelled);
  }
  const isc::CancelScope again;
  EXPECT_NO_THROW(isc::check_cancelled());
}

TEST(Cancel, AnotherThreadsComputationIsNotStopped) {
  const isc::CancelScope scope;
  isc::request_cancel();
  std::thread other([] { EXPECT_NO_THROW(isc::check_cancelled()); });
  other.join();
  EXPECT_THROW(isc::check_cancelled(), isc::Cancelled);
}

TEST(Cancel, ParallelForStopsTakingItemsAndRethrowsIt) {
  for (int threads : {1, 4}) {
    const isc::CancelScope scope;
    std::atomic<int> ran{0};
    EXPECT_THROW(isc::parallel_for(100000, threads,
                                   [&](std::size_t i) {
                                     ++ran;
                                     if (i == 3) isc::request_cancel();
                                   }),
                 isc::Cancelled);
    // Items 0 to 3, and at most one more already taken by each other thread.
    EXPECT_GE(ran.load(), 4);
    EXPECT_LE(ran.load(), 4 + threads);
  }
}

TEST(Cancel, RunThreadsWorkersListenAsTheirCallerDoes) {
  std::atomic<int> threw{0};
  const auto body = [&](int, int) {
    isc::request_cancel();
    try {
      isc::check_cancelled();
    } catch (const isc::Cancelled&) {
      ++threw;
      throw;
    }
  };
  EXPECT_NO_THROW(isc::run_threads(3, body));  // the caller is in no scope
  EXPECT_EQ(threw.load(), 0);
  const isc::CancelScope scope;
  EXPECT_THROW(isc::run_threads(3, body), isc::Cancelled);
  EXPECT_EQ(threw.load(), 3);
}

}  // namespace
