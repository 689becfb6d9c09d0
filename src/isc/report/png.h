#pragma once
// Writing and reading 8-bit images as PNG with libpng's simplified API, so
// that neither the tool nor its tests need OpenCV's imgcodecs module (and
// the image libraries it links).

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

/// Reads the PNG file at `path` as 8-bit pixels: CV_8UC1 for a grey image,
/// CV_8UC3 (BGR) for colour, CV_8UC4 (BGRA) when the file has an alpha
/// channel (grey with alpha becomes BGRA). 16-bit files are reduced to 8 bits
/// and palettes expanded. Throws IoError naming the path if the file cannot
/// be opened, InvalidInput naming it if it is not a readable PNG.
cv::Mat read_png(const std::string& path);

}  // namespace isc
