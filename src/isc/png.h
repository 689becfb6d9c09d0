#pragma once
// Writing 8-bit images as PNG with libpng. isc writes pictures (descriptor
// images, plots) but reads none, and OpenCV's imgcodecs module would pull
// about 120 further shared libraries (GDAL, GDCM, Poppler, HDF5, ...) into
// every run of the tool: loading them cost more time than a whole chart
// pass (BENCHMARKS.md).

#include <opencv2/core.hpp>
#include <string>

namespace isc {

/// Writes `image` as a PNG file at `path`, whatever its extension, under a
/// temporary name renamed into place (atomic_file.h). Accepts CV_8UC1
/// (grey), CV_8UC3 (BGR, OpenCV's channel order) and CV_8UC4 (BGRA), any
/// step. The bytes depend only on the pixels. Throws InvalidInput (naming
/// the path) for an empty image or another type, IoError naming the path if
/// the file cannot be written.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace isc
