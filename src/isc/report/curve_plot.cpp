#include "isc/report/curve_plot.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "isc/core/exceptions.h"

namespace isc {

namespace {

constexpr int kFace = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kWidth = 520, kHeight = 320;  // the plot area
constexpr int kLeft = 64, kRight = 24, kTop = 48, kBottom = 56;
const cv::Scalar kWhite(255, 255, 255), kBlack(0, 0, 0), kText(25, 25, 25), kGrid(220, 220, 220);
const cv::Scalar kColours[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214}};

void put(cv::Mat& image, const std::string& s, cv::Point org, double scale, int thickness) {
  cv::putText(image, s, org, kFace, scale, kText, thickness, cv::LINE_AA);
}

int text_width(const std::string& s, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(s, kFace, scale, thickness, &baseline).width;
}

std::string format(double v, int decimals) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

}  // namespace

cv::Mat line_chart(const std::vector<double>& x, const std::vector<Curve>& curves, const std::string& title,
                   const std::string& x_caption, const std::string& y_caption) {
  if (x.size() < 2) throw InvalidInput("line chart: needs at least 2 x values");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || (i > 0 && !(x[i] > x[i - 1])))
      throw InvalidInput("line chart: x values must be finite and increasing");
  if (curves.empty()) throw InvalidInput("line chart: no curves");
  for (const auto& c : curves) {
    if (c.y.size() != x.size())
      throw InvalidInput("line chart: curve '" + c.label + "' has " + std::to_string(c.y.size()) + " values for " +
                         std::to_string(x.size()) + " x values");
    for (double y : c.y)
      if (!std::isfinite(y) || y < 0.0 || y > 1.0)
        throw InvalidInput("line chart: curve '" + c.label + "' has a value outside [0, 1]");
  }
  cv::Mat image(kTop + kHeight + kBottom, kLeft + kWidth + kRight, CV_8UC3, kWhite);
  const double x0 = x.front(), x1 = x.back();
  auto px = [&](double v) { return kLeft + static_cast<int>(std::lround((v - x0) / (x1 - x0) * kWidth)); };
  auto py = [&](double v) { return kTop + static_cast<int>(std::lround((1.0 - v) * kHeight)); };

  for (int k = 0; k <= 4; ++k) {
    const double v = k / 4.0;
    cv::line(image, {kLeft, py(v)}, {kLeft + kWidth, py(v)}, kGrid, 1);
    const std::string label = format(v, 2);
    put(image, label, {kLeft - 8 - text_width(label, 0.45, 1), py(v) + 5}, 0.45, 1);
    const double xv = x0 + (x1 - x0) * k / 4.0;
    cv::line(image, {px(xv), kTop}, {px(xv), kTop + kHeight}, kGrid, 1);
    const std::string xl = format(xv, 3);
    put(image, xl, {px(xv) - text_width(xl, 0.45, 1) / 2, kTop + kHeight + 20}, 0.45, 1);
  }
  cv::rectangle(image, {kLeft, kTop}, {kLeft + kWidth, kTop + kHeight}, kBlack, 1);

  for (std::size_t c = 0; c < curves.size(); ++c) {
    const cv::Scalar& colour = kColours[c % 4];
    std::vector<cv::Point> points;
    for (std::size_t i = 0; i < x.size(); ++i) points.emplace_back(px(x[i]), py(curves[c].y[i]));
    cv::polylines(image, points, false, colour, 2, cv::LINE_AA);
    for (const auto& p : points) cv::circle(image, p, 3, colour, cv::FILLED, cv::LINE_AA);
    // Legend, top left inside the plot area.
    const int ly = kTop + 20 + 20 * static_cast<int>(c);
    cv::line(image, {kLeft + 12, ly - 5}, {kLeft + 36, ly - 5}, colour, 2, cv::LINE_AA);
    put(image, curves[c].label, {kLeft + 44, ly}, 0.45, 1);
  }

  put(image, title, {(image.cols - text_width(title, 0.6, 2)) / 2, 30}, 0.6, 2);
  put(image, x_caption, {kLeft + (kWidth - text_width(x_caption, 0.5, 1)) / 2, kTop + kHeight + 44}, 0.5, 1);
  // The y caption, written bottom to top.
  int baseline = 0;
  const cv::Size size = cv::getTextSize(y_caption, kFace, 0.5, 1, &baseline);
  cv::Mat text(size.height + baseline + 2, size.width + 2, CV_8UC3, kWhite);
  cv::putText(text, y_caption, {1, size.height + 1}, kFace, 0.5, kText, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(text, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int tx = 4, ty = kTop + (kHeight - turned.rows) / 2;
  if (turned.rows <= image.rows - ty && turned.cols <= kLeft)
    turned.copyTo(image(cv::Rect(tx, ty, turned.cols, turned.rows)));
  return image;
}

}  // namespace isc
