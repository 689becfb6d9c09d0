#pragma once
// OpenCV's exception text as one line for isc's messages: cv::Exception::msg
// is a multi-line report with source paths; err is the description alone.
// And the one way isc's readers of OpenCV FileStorage text report a file
// that does not parse.

#include <exception>
#include <new>
#include <opencv2/core.hpp>
#include <string>
#include <utility>

#include "isc/core/exceptions.h"

namespace isc::detail {

inline std::string opencv_error_text(const cv::Exception& e) {
  std::string text = e.err.empty() ? e.msg : e.err;
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

/// Runs read(), a parse of OpenCV FileStorage text and the checks of what
/// it holds, with its failures as IoError "<path>: malformed <what>
/// (<reason>)": OpenCV's exceptions, an InvalidInput of the checks, and the
/// standard exceptions OpenCV's parser lets out on malformed text (found by
/// fuzzing: std::length_error from a mangled key). isc's own Error
/// (already naming the file) passes as it is, and so does running out of
/// memory, as std::bad_alloc (OpenCV's StsNoMem too): no fault of the file,
/// named by the caller, which knows the stage.
template <typename Read>
void with_storage_errors(const std::string& path, const std::string& what, Read&& read) {
  try {
    std::forward<Read>(read)();
  } catch (const cv::Exception& e) {
    if (e.code == cv::Error::StsNoMem) throw std::bad_alloc();  // memory, not the file
    throw IoError(path + ": malformed " + what + " (" + opencv_error_text(e) + ")");
  } catch (const InvalidInput& e) {
    throw IoError(path + ": malformed " + what + " (" + e.what() + ")");
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;  // the caller names the file and the stage
  } catch (const std::exception& e) {
    throw IoError(path + ": malformed " + what + " (" + e.what() + ")");
  }
}

}  // namespace isc::detail
