#pragma once
// A line chart of one or more curves over a common x axis (e.g. the
// geodesic-error curves of evaluate-matches). Drawn with OpenCV's Hershey
// font like plot.h, so the same input gives the same bytes on every machine;
// write it with write_png (plot.h).

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace isc {

struct Curve {
  std::string label;      ///< shown in the legend
  std::vector<double> y;  ///< one value per x, in [0, 1]
};

/// Curves y(x) on a 0..1 y axis (gridlines and ticks at 0.25 steps) over
/// x from x.front() to x.back() (increasing; 5 labelled ticks), each a
/// polyline with a dot at every x, in its own colour (BGR (180, 119, 31),
/// (14, 127, 255), (44, 160, 44), (40, 39, 214), then repeating), a legend
/// in the top left corner, axis captions and a title. Returns CV_8UC3 on
/// white, 608 × 424 pixels whatever the data: the plot area is the 520 × 320
/// box with its top-left corner at column 64, row 48; x.front() is column
/// 64, x.back() column 584, y = 1 row 48 and y = 0 row 368 (linear between,
/// rounded to the nearest pixel), and the dot of each point is centred
/// there. Throws InvalidInput for fewer than 2 x values, x not increasing or
/// not finite, no curves, a curve of another length, or a y value that is
/// not finite or outside [0, 1].
cv::Mat line_chart(const std::vector<double>& x, const std::vector<Curve>& curves, const std::string& title,
                   const std::string& x_caption, const std::string& y_caption);

}  // namespace isc
