#include "progress.h"

#include <iostream>

#include "common.h"
#include "flag_names.h"
#include "isc/pipeline/describe_batch.h"

namespace isc::cli {

namespace {
std::mutex stderr_lock;          // guards the stream and `live`
const Progress* live = nullptr;  // the Progress whose line is at the bottom of stderr
}  // namespace

Progress::Progress(std::string verb, std::size_t total)
    : verb_(std::move(verb)), total_(total), shown_(stderr_is_terminal() && total > 1) {
  std::lock_guard<std::mutex> guard(stderr_lock);
  live = this;
}

Progress::~Progress() {
  std::lock_guard<std::mutex> guard(stderr_lock);
  if (shown_) std::cerr << "\r\033[K" << std::flush;
  live = nullptr;
}

void Progress::finish(const std::string& error) {
  if (!error.empty()) report(error);
  std::lock_guard<std::mutex> guard(stderr_lock);
  ++done_;
  if (!error.empty()) ++failed_;
  draw();
}

std::size_t Progress::failed() const {
  std::lock_guard<std::mutex> guard(stderr_lock);
  return failed_;
}

void Progress::draw() const {
  if (!shown_) return;
  std::cerr << "\r\033[Kisc: " << verb_ << ' ' << done_ << '/' << total_
            << (failed_ != 0 ? ", " + std::to_string(failed_) + " failed" : std::string()) << std::flush;
}

void Progress::print(const std::string& line) {
  std::lock_guard<std::mutex> guard(stderr_lock);
  const bool redraw = live != nullptr && live->shown_;
  if (redraw) std::cerr << "\r\033[K";
  std::cerr << with_flags(line) << '\n';  // the library's parameter names as flags
  if (redraw) live->draw();
}

ProgressLine::ProgressLine() {
  callbacks_.on_stage = [this](const std::string& stage, std::size_t total) {
    line_.reset();
    line_.emplace(stage, total);
  };
  callbacks_.on_progress = [this](std::size_t done, std::size_t total, const std::string& error) {
    if (!line_) return;
    line_->finish(error);
    if (done == total) line_.reset();
  };
  callbacks_.on_warning = [](const std::string& text) {
    warn(text == kNoCacheWarning ? text + " (give --cache DIR)" : text);
  };
}

std::string failure_summary(const std::string& where, std::size_t failed, std::size_t total, const std::string& things,
                            const std::string& tail) {
  return (where.empty() ? "" : where + ": ") + std::to_string(failed) + " of " + std::to_string(total) + " " + things +
         " failed" + tail;
}

}  // namespace isc::cli
