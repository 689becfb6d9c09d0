#include "isc/report/colormap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace isc {

RgbColors blue_green_yellow_red(const Eigen::VectorXd& values) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (std::isfinite(values[i])) {
      lo = std::min(lo, values[i]);
      hi = std::max(hi, values[i]);
    }
  static constexpr std::array<std::array<double, 3>, 4> stops = {
      {{0, 0, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}}};
  RgbColors colors(values.size(), 3);
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      colors.row(i).setConstant(128);
      continue;
    }
    const double x = hi > lo ? std::clamp((values[i] - lo) / (hi - lo), 0.0, 1.0) : 0.0;
    const double s = x * 3.0;
    const int seg = std::min(static_cast<int>(s), 2);
    const double f = s - seg;
    for (int c = 0; c < 3; ++c)
      colors(i, c) = static_cast<unsigned char>(std::lround(stops[seg][c] + f * (stops[seg + 1][c] - stops[seg][c])));
  }
  return colors;
}

}  // namespace isc
