#pragma once
// How the batch subcommands show their progress and sum up their failures:
// one progress line on a terminal, that every report and warning is printed
// above, and one wording for "N of M meshes failed".

#include <cstddef>
#include <mutex>
#include <optional>
#include <string>

#include "isc/pipeline/progress.h"

namespace isc::cli {

/// While it lives, a line "isc: <verb> k/total[, f failed]" at the bottom of
/// stderr, redrawn as items finish; shown only when stderr is a terminal
/// and there is more than one item. report() and warn() (common.h) clear it,
/// print their line and draw it again, so that nothing is written over it.
/// Thread-safe: workers call finish() as they end. One at a time.
class Progress {
 public:
  Progress(std::string verb, std::size_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Counts one item as finished; with a non-empty `error` as failed, and
  /// reports the error on its own line.
  void finish(const std::string& error = {});
  std::size_t failed() const;

  /// Writes `line` and a newline to stderr above the progress line of the
  /// live Progress, if any (what report() and warn() use), with the
  /// parameters the library names in it spelt as flags (flag_names.h).
  static void print(const std::string& line);

 private:
  void draw() const;  // with the lock held

  std::string verb_;
  std::size_t total_;
  bool shown_;
  std::size_t done_ = 0, failed_ = 0;
};

/// The pipeline's ProgressCallbacks (isc/pipeline/progress.h) as the
/// command line shows them: a Progress line per stage, each failure
/// reported as it happens, warnings as warn() prints them (kNoCacheWarning
/// with the flag that gives a cache). One at a time, like Progress.
class ProgressLine {
 public:
  ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  const ProgressCallbacks& callbacks() const { return callbacks_; }

 private:
  std::optional<Progress> line_;  ///< the current stage's, until its last item ends
  ProgressCallbacks callbacks_;
};

/// "<where>: <failed> of <total> <things> failed<tail>" (no "<where>: "
/// when `where` is empty): the closing line of a batch with failures.
std::string failure_summary(const std::string& where, std::size_t failed, std::size_t total,
                            const std::string& things = "meshes", const std::string& tail = "");

}  // namespace isc::cli
