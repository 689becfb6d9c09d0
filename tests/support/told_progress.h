#pragma once
// What a pipeline run told its progress callbacks (isc/pipeline/progress.h),
// recorded for tests to compare.

#include <cstddef>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "isc/pipeline/progress.h"

namespace isc::test {

/// Every stage announced, every item finished (its count and the total, in
/// the order they were told) and every error and warning; callbacks() feeds
/// it, from any thread.
struct Told {
  std::vector<std::pair<std::string, std::size_t>> stages;
  std::vector<std::size_t> done, totals;
  std::vector<std::string> errors, warnings;
  std::mutex lock;
  ProgressCallbacks callbacks() {
    ProgressCallbacks c;
    c.on_stage = [this](const std::string& stage, std::size_t total) { stages.emplace_back(stage, total); };
    c.on_progress = [this](std::size_t d, std::size_t total, const std::string& error) {
      const std::lock_guard<std::mutex> guard(lock);
      done.push_back(d);
      totals.push_back(total);
      if (!error.empty()) errors.push_back(error);
    };
    c.on_warning = [this](const std::string& text) {
      const std::lock_guard<std::mutex> guard(lock);
      warnings.push_back(text);
    };
    return c;
  }
};

}  // namespace isc::test
