#include "isc/report/descriptor_png.h"

#include <opencv2/imgproc.hpp>

#include "isc/core/exceptions.h"
#include "isc/report/png.h"

namespace isc {

void write_descriptor_png(const std::string& path, const cv::Mat& matrix, int cell_width, int cell_height) {
  if (matrix.empty() || matrix.channels() != 1) throw InvalidInput(path + ": cannot draw an empty descriptor");
  if (cell_width < 1 || cell_height < 1) throw InvalidInput(path + ": cell size must be positive");
  // Each column on its own scale: the |DFT| harmonics are far smaller than
  // the mean (k = 0) columns and would all look alike on one shared scale.
  cv::Mat scaled(matrix.size(), CV_32F), gray, colour, big;
  for (int c = 0; c < matrix.cols; ++c) {
    cv::Mat column = scaled.col(c);
    cv::normalize(matrix.col(c), column, 0.0, 255.0, cv::NORM_MINMAX, CV_32F);
  }
  scaled.convertTo(gray, CV_8U);
  cv::applyColorMap(gray, colour, cv::COLORMAP_JET);
  cv::resize(colour, big, cv::Size(matrix.cols * cell_width, matrix.rows * cell_height), 0, 0, cv::INTER_NEAREST);
  write_png(path, big);
}

}  // namespace isc
