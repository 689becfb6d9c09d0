#pragma once
// What a fuzz target counts as a proper refusal: the exception type the
// reader documents, with a message of one line that names the input's file.
// Anything else aborts the run (libFuzzer keeps the input): another
// exception type (std::out_of_range, std::bad_alloc, cv::Exception, a
// plain isc::Error), a message that does not name the file, or one of
// several lines.

#include <cstdio>
#include <cstdlib>
#include <string>

namespace isc::fuzz {

/// Aborts unless `what` is one line beginning with "<path>:".
inline void expect_refusal_naming(const std::string& what, const std::string& path) {
  if (what.rfind(path + ":", 0) == 0 && what.find('\n') == std::string::npos) return;
  std::fprintf(stderr, "refusal does not name %s on one line: %s\n", path.c_str(), what.c_str());
  std::abort();
}

/// Aborts with `why` (an accepted input that breaks the reader's promise).
[[noreturn]] inline void broken_promise(const std::string& why) {
  std::fprintf(stderr, "%s\n", why.c_str());
  std::abort();
}

}  // namespace isc::fuzz
