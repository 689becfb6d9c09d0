// The line chart (report/curve_plot.h): an image of the stated size, every
// point's dot where its x and y put it, in its curve's colour, the colours
// repeating after four, identical bytes for identical input, and the
// refusals its header lists.

#include "isc/report/curve_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "isc/core/exceptions.h"
#include "isc/report/png.h"

namespace isc {
// Named, not anonymous: the stage's test files are compiled as one unity
// source (tests/CMakeLists.txt), and other files define some of these names.
namespace curve_plot_test {

namespace fs = std::filesystem;

// What curve_plot.h states.
constexpr int kCols = 608, kRows = 424;
constexpr int kLeft = 64, kTop = 48, kWidth = 520, kHeight = 320;
const cv::Vec3b kColours[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214}};
const cv::Vec3b kWhite(255, 255, 255);

int column(double x, double x0, double x1) {
  return kLeft + static_cast<int>(std::lround((x - x0) / (x1 - x0) * kWidth));
}
int row(double y) { return kTop + static_cast<int>(std::lround((1.0 - y) * kHeight)); }

/// Rows of column `x` whose pixel is exactly `colour`.
std::vector<int> rows_of(const cv::Mat& image, int x, const cv::Vec3b& colour) {
  std::vector<int> found;
  for (int y = 0; y < image.rows; ++y)
    if (image.at<cv::Vec3b>(y, x) == colour) found.push_back(y);
  return found;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every point of `y` (over `x`) has its dot centred at its pixel in
/// `colour`, and the pixels of that colour in the point's column lie within
/// the dot and the line's width of it.
void expect_curve_at(const cv::Mat& image, const std::vector<double>& x, const std::vector<double>& y,
                     const cv::Vec3b& colour, const std::string& what) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int cx = column(x[i], x.front(), x.back()), cy = row(y[i]);
    EXPECT_EQ(image.at<cv::Vec3b>(cy, cx), colour) << what << " point " << i << " at (" << cx << ", " << cy << ")";
    const std::vector<int> found = rows_of(image, cx, colour);
    ASSERT_FALSE(found.empty()) << what << " point " << i;
    EXPECT_GE(found.front(), cy - 4) << what << " point " << i;
    EXPECT_LE(found.back(), cy + 4) << what << " point " << i;
  }
}

TEST(LineChart, HasTheStatedSizeAndPutsEachPointWhereItsValuesSay) {
  // Gentle slopes (at most 96 rows over 130 columns) and values below the
  // legend, so that each column meets only the dot's neighbourhood.
  const std::vector<double> x = {0.0, 0.0625, 0.125, 0.1875, 0.25};  // like evaluate-matches' thresholds
  const std::vector<double> rising = {0.0, 0.1, 0.3, 0.55, 0.6};
  const std::vector<double> falling = {0.6, 0.45, 0.2, 0.15, 0.05};
  const cv::Mat image = line_chart(x, {{"rising", rising}, {"falling", falling}}, "title", "x", "y");
  ASSERT_EQ(image.type(), CV_8UC3);
  ASSERT_EQ(image.cols, kCols);
  ASSERT_EQ(image.rows, kRows);
  EXPECT_EQ(image.at<cv::Vec3b>(0, 0), kWhite);
  EXPECT_EQ(image.at<cv::Vec3b>(kRows - 1, kCols - 1), kWhite);
  expect_curve_at(image, x, rising, kColours[0], "rising");
  expect_curve_at(image, x, falling, kColours[1], "falling");
  // Between two points the line runs through the middle of the two.
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const int cx = (column(x[i], x.front(), x.back()) + column(x[i + 1], x.front(), x.back())) / 2;
    const std::vector<int> found = rows_of(image, cx, kColours[0]);
    ASSERT_FALSE(found.empty()) << "no line between points " << i << " and " << i + 1;
    const double middle = 0.5 * (found.front() + found.back());
    EXPECT_NEAR(middle, 0.5 * (row(rising[i]) + row(rising[i + 1])), 1.5) << i;
  }
  // The x range is the data's: the last point is at the right edge of the
  // plot area, y = 0 on its bottom edge.
  EXPECT_EQ(image.at<cv::Vec3b>(row(0.0), kLeft), kColours[0]);
  EXPECT_EQ(image.at<cv::Vec3b>(row(0.05), kLeft + kWidth), kColours[1]);
}

TEST(LineChart, ValuesAtTheEndsOfTheAxisLandOnTheBox) {
  const std::vector<double> x = {10.0, 20.0, 30.0};
  const cv::Mat image = line_chart(x, {{"", {1.0, 0.0, 1.0}}}, "", "", "");
  ASSERT_EQ(image.size(), cv::Size(kCols, kRows));
  EXPECT_EQ(image.at<cv::Vec3b>(kTop, kLeft), kColours[0]);
  EXPECT_EQ(image.at<cv::Vec3b>(kTop + kHeight, kLeft + kWidth / 2), kColours[0]);
  EXPECT_EQ(image.at<cv::Vec3b>(kTop, kLeft + kWidth), kColours[0]);
}

TEST(LineChart, ColoursRepeatAfterFour) {
  const std::vector<double> x = {0.0, 1.0};
  std::vector<Curve> curves;
  for (int c = 0; c < 5; ++c) curves.push_back({"curve " + std::to_string(c), {0.05 + 0.08 * c, 0.05 + 0.08 * c}});
  const cv::Mat image = line_chart(x, curves, "five", "x", "y");
  ASSERT_EQ(image.size(), cv::Size(kCols, kRows));
  // Curves 0 and 4 share a colour, so only the dots' centres tell them apart.
  for (int c = 0; c < 5; ++c)
    for (std::size_t i = 0; i < x.size(); ++i)
      EXPECT_EQ(image.at<cv::Vec3b>(row(curves[static_cast<std::size_t>(c)].y[i]), column(x[i], 0.0, 1.0)),
                kColours[c % 4])
          << "curve " << c << " point " << i;
}

TEST(LineChart, SameInputSameBytesAndThePngReadsBackAsDrawn) {
  const fs::path dir = fs::path(ISC_TEST_TMP_DIR) / "curve_plot_png";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<double> x = {0.05, 0.5, 1.0};
  const std::vector<Curve> curves = {{"a", {1.0, 0.5, 0.25}}};
  const cv::Mat image = line_chart(x, curves, "precision-recall", "recall", "precision");
  write_png((dir / "a.png").string(), image);
  write_png((dir / "b.png").string(), line_chart(x, curves, "precision-recall", "recall", "precision"));
  EXPECT_EQ(bytes_of(dir / "a.png"), bytes_of(dir / "b.png"));
  const cv::Mat back = read_png((dir / "a.png").string());
  ASSERT_EQ(back.type(), CV_8UC3);
  ASSERT_EQ(back.size(), cv::Size(kCols, kRows));
  EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0.0);
}

TEST(LineChart, RefusesWhatItsHeaderLists) {
  const std::vector<double> x = {0.0, 1.0};
  const double nan = std::nan("");
  EXPECT_THROW(line_chart({0.0}, {{"a", {0.5}}}, "", "", ""), InvalidInput);            // one x
  EXPECT_THROW(line_chart({1.0, 0.0}, {{"a", {0.5, 0.5}}}, "", "", ""), InvalidInput);  // decreasing
  EXPECT_THROW(line_chart({0.0, 0.0}, {{"a", {0.5, 0.5}}}, "", "", ""), InvalidInput);  // not increasing
  EXPECT_THROW(line_chart({0.0, nan}, {{"a", {0.5, 0.5}}}, "", "", ""), InvalidInput);  // not finite
  EXPECT_THROW(line_chart(x, {}, "", "", ""), InvalidInput);                            // no curves
  EXPECT_THROW(line_chart(x, {{"a", {0.5}}}, "", "", ""), InvalidInput);                // another length
  EXPECT_THROW(line_chart(x, {{"a", {0.5, 1.01}}}, "", "", ""), InvalidInput);          // above 1
  EXPECT_THROW(line_chart(x, {{"a", {-0.01, 0.5}}}, "", "", ""), InvalidInput);         // below 0
  EXPECT_THROW(line_chart(x, {{"a", {0.5, nan}}}, "", "", ""), InvalidInput);           // NaN
  EXPECT_NO_THROW(line_chart(x, {{"a", {0.0, 1.0}}}, "", "", ""));                      // the ends are in
}

}  // namespace curve_plot_test
}  // namespace isc
