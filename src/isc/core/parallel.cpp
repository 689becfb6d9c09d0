#include "isc/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

#include "isc/core/cancel.h"

// Plain std::thread per call, no pool: the calls that use these run for
// milliseconds to minutes, so a pool would save nothing measurable.

namespace isc {

int resolve_threads(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void run_threads(int threads, const std::function<void(int, int)>& body, std::size_t limit) {
  const std::size_t T = std::min(static_cast<std::size_t>(resolve_threads(threads)), std::max<std::size_t>(limit, 1));
  if (T == 1) {
    body(0, 1);
    return;
  }
  const int count = static_cast<int>(T);
  const bool listening = detail::cancel_listening();  // the workers stop when the caller is cancelled
  std::vector<std::exception_ptr> errors(T);
  std::vector<std::thread> workers;
  workers.reserve(T);
  for (int t = 0; t < count; ++t)
    workers.emplace_back([&, t] {
      const detail::InheritCancel cancel(listening);
      try {
        body(t, count);
      } catch (...) {
        errors[static_cast<std::size_t>(t)] = std::current_exception();
      }
    });
  for (auto& w : workers) w.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& job) {
  if (n == 0) return;
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  run_threads(
      threads,
      [&](int, int) {
        for (std::size_t i = next++; i < n; i = next++) {
          try {
            check_cancelled();
            job(i);
          } catch (const Cancelled&) {
            errors[i] = std::current_exception();
            break;  // once cancelled, this thread takes no more items
          } catch (...) {
            errors[i] = std::current_exception();
          }
        }
      },
      n);
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace isc
