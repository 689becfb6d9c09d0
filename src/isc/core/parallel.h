#pragma once
// Running work on a few threads so that the result does not depend on how
// many: every item (or every thread's share) writes only its own output, and
// of several errors the one of the lowest item (or thread) is rethrown.
// The threads listen for cancellation as their caller does (cancel.h), and
// parallel_for polls it before each item (a cancelled thread takes no more).
// Threads are plain std::thread, started per call (no pool).

#include <cstddef>
#include <functional>
#include <limits>

namespace isc {

/// The most threads a caller may ask for (the command line's --threads, the
/// Python module's threads=): far beyond any machine's cores, so that a
/// typo cannot start a million threads.
constexpr int kMaxThreads = 1024;

/// The thread count to use for `threads`: itself when positive, else one per
/// core (std::thread::hardware_concurrency, at least 1).
int resolve_threads(int threads);

/// Runs body(t, T) for t = 0 … T−1 on T threads, T = resolve_threads(threads)
/// but at most max(1, limit) (pass the number of work items), and body(0, 1)
/// on the calling thread when T = 1. The body splits the work by t, e.g.
/// rows t, t + T, …; waits for all and rethrows the error of the lowest t.
void run_threads(int threads, const std::function<void(int t, int T)>& body,
                 std::size_t limit = std::numeric_limits<std::size_t>::max());

/// Runs job(i) for every i in [0, n) on up to resolve_threads(threads)
/// threads, each taking the next unclaimed item (so uneven items balance);
/// every item runs even when another fails, then the error of the lowest i
/// is rethrown.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t i)>& job);

}  // namespace isc
