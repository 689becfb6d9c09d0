#pragma once
// A descriptor matrix as a colour-mapped PNG picture.

#include <opencv2/core.hpp>
#include <string>

namespace isc {

/// The matrix as a picture: each column scaled to [0, 255] on its own (so the
/// small harmonics stay visible beside the mean columns), colour-mapped
/// blue → red (OpenCV's JET), each entry drawn as a
/// cell_width × cell_height block. Atomic; throws IoError naming the path.
void write_descriptor_png(const std::string& path, const cv::Mat& matrix, int cell_width = 16, int cell_height = 2);

}  // namespace isc
