#pragma once
// OpenCV's exception text as one line for isc's messages: cv::Exception::msg
// is a multi-line report with source paths; err is the description alone.

#include <opencv2/core.hpp>
#include <string>

namespace isc::detail {

inline std::string opencv_error_text(const cv::Exception& e) {
  std::string text = e.err.empty() ? e.msg : e.err;
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace isc::detail
