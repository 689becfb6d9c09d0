#include "isc/pipeline/progress.h"

namespace isc {

namespace {
std::mutex warning_lock;  // one on_warning call at a time, from any run
}  // namespace

StageProgress::StageProgress(const ProgressCallbacks& callbacks, const std::string& stage, std::size_t total)
    : callbacks_(callbacks), total_(total) {
  if (callbacks_.on_stage) callbacks_.on_stage(stage, total);
}

void StageProgress::finish(const std::string& error) {
  std::lock_guard<std::mutex> guard(lock_);
  ++done_;
  if (callbacks_.on_progress) callbacks_.on_progress(done_, total_, error);
}

void warn_through(const ProgressCallbacks& callbacks, const std::string& text) {
  if (!callbacks.on_warning) return;
  std::lock_guard<std::mutex> guard(warning_lock);
  callbacks.on_warning(text);
}

}  // namespace isc
