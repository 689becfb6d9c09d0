#pragma once
// How a run of the pipeline stage tells its caller how far it is: a stage
// of so many items begins, an item ends (with its one-line error when it
// failed), a warning. Every callback may be empty (nothing is told); they
// are called from the run's worker threads, one call at a time.

#include <cstddef>
#include <functional>
#include <mutex>
#include <string>

namespace isc {

struct ProgressCallbacks {
  /// A stage of `total` items begins, named by what is done to each
  /// ("described", "ranked", "matched pairs:"); its items end before the
  /// next stage begins or the run returns.
  std::function<void(const std::string& stage, std::size_t total)> on_stage;
  /// An item of the current stage ended, the `done`-th of `total` (done
  /// counts 1, 2, ... total); `error` is its one-line failure ("<file>:
  /// <reason>"), empty when it worked or was skipped.
  std::function<void(std::size_t done, std::size_t total, const std::string& error)> on_progress;
  /// A remark that is no failure: a repair made to a mesh ("<file>:
  /// <repair>"), a cache entry not written.
  std::function<void(const std::string& text)> on_warning;
};

/// One stage of a run: begins it (on_stage) and counts its items as they
/// end (on_progress), one call at a time, from any thread.
class StageProgress {
 public:
  StageProgress(const ProgressCallbacks& callbacks, const std::string& stage, std::size_t total);
  StageProgress(const StageProgress&) = delete;
  StageProgress& operator=(const StageProgress&) = delete;

  /// Counts one item as ended; with a non-empty `error` as failed.
  void finish(const std::string& error = {});

 private:
  const ProgressCallbacks& callbacks_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::mutex lock_;
};

/// Passes `text` to callbacks.on_warning, if any, one call at a time.
void warn_through(const ProgressCallbacks& callbacks, const std::string& text);

}  // namespace isc
