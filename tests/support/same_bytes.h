#pragma once
// Byte equality of two matrices, the tests' check that outputs are
// bit-identical (not merely close).

#include <cstring>
#include <opencv2/core.hpp>

namespace isc::test {

/// True when a and b have the same shape and type and the same bytes.
inline bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.size != b.size || a.type() != b.type()) return false;
  const cv::Mat ca = a.isContinuous() ? a : a.clone(), cb = b.isContinuous() ? b : b.clone();
  return std::memcmp(ca.data, cb.data, ca.total() * ca.elemSize()) == 0;
}

}  // namespace isc::test
