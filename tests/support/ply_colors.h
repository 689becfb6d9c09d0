#pragma once
// Reading back the vertex colours of a PLY that isc wrote, for tests of
// hks, describe --chart-ply and match --ply.

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace isc::test {

/// The vertex colours of a PLY that isc wrote (binary little endian, x y z
/// as doubles, then red green blue as uchar), one row per vertex. A header
/// without the colours, or a file shorter than its vertices, is a test
/// failure (and an empty result for the latter).
inline std::vector<std::array<int, 3>> ply_colors(const std::string& bytes) {
  const std::size_t end = bytes.find("end_header\n");
  const std::string header = bytes.substr(0, end);
  EXPECT_NE(header.find("property double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"),
            std::string::npos)
      << header;
  const std::size_t count_at = header.find("element vertex ") + 15;
  const std::size_t n = std::stoul(header.substr(count_at, header.find('\n', count_at) - count_at));
  std::vector<std::array<int, 3>> colors(n);
  const std::size_t first = end + 11, stride = 3 * sizeof(double) + 3;
  if (bytes.size() < first + n * stride) {
    ADD_FAILURE() << "the PLY is shorter than its " << n << " vertices";
    return {};
  }
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t c = 0; c < 3; ++c) colors[v][c] = static_cast<unsigned char>(bytes[first + v * stride + 24 + c]);
  return colors;
}

}  // namespace isc::test
