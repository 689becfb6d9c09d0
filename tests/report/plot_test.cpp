#include "isc/report/plot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "isc/core/exceptions.h"
#include "isc/report/png.h"

namespace isc {
namespace {

namespace fs = std::filesystem;

const cv::Vec3b kBar(180, 119, 31);  // documented in plot.h
const cv::Vec3b kBlack(0, 0, 0);
const cv::Vec3b kWhite(255, 255, 255);

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(ISC_TEST_TMP_DIR) / ("plot_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int y = 0; y < a.rows; ++y)
    if (!std::equal(a.ptr<uchar>(y), a.ptr<uchar>(y) + a.cols * a.elemSize(), b.ptr<uchar>(y))) return false;
  return true;
}

std::vector<std::string> metric_names() {
  return {"sqdiff", "sqdiff_normed", "ccorr", "ccorr_normed", "ccoeff", "ccoeff_normed"};
}

std::vector<std::string> class_names(int n) {
  // Up to 10 characters, as in the shape benchmarks.
  const std::vector<std::string> base = {"airplane", "ant",   "armadillo", "bearing", "bird", "bust",      "chair",
                                         "cup",      "fish",  "fourleg",   "glasses", "hand", "human",     "mech",
                                         "octopus",  "plier", "table",     "teddy",   "vase", "centaur_xy"};
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) names.push_back(base[static_cast<std::size_t>(i) % base.size()]);
  return names;
}

/// A plausible confusion matrix: mostly diagonal, a few confusions, some zeros.
std::vector<std::vector<int>> confusions(int n) {
  std::vector<std::vector<int>> counts(n, std::vector<int>(n, 0));
  for (int i = 0; i < n; ++i) {
    counts[i][i] = 10 + (i * 7) % 11;
    counts[i][(i + 1) % n] += i % 3;
    counts[i][(i * 5 + 2) % n] += (i % 4 == 0) ? 3 : 0;
  }
  return counts;
}

/// Columns [first, last] holding bar-coloured pixels, left to right.
std::vector<std::pair<int, int>> bar_runs(const cv::Mat& image) {
  std::vector<std::pair<int, int>> runs;
  bool inside = false;
  for (int x = 0; x < image.cols; ++x) {
    bool any = false;
    for (int y = 0; y < image.rows && !any; ++y) any = image.at<cv::Vec3b>(y, x) == kBar;
    if (any && !inside) runs.push_back({x, x});
    if (any) runs.back().second = x;
    inside = any;
  }
  return runs;
}

int saturation(const cv::Vec3b& p) { return *std::max_element(p.val, p.val + 3) - *std::min_element(p.val, p.val + 3); }

// --- bar_chart ---------------------------------------------------------------

TEST(BarChart, IsAWhiteColourImageThatGrowsWithTheNumberOfLabels) {
  const cv::Mat three = bar_chart({"a", "b", "c"}, {0.1, 0.2, 0.3}, "error rate");
  const cv::Mat six = bar_chart({"a", "b", "c", "d", "e", "f"}, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, "error rate");
  EXPECT_EQ(three.type(), CV_8UC3);
  EXPECT_GT(six.cols, three.cols);
  EXPECT_EQ(six.rows, three.rows);
  EXPECT_EQ(three.at<cv::Vec3b>(0, 0), kWhite);
  EXPECT_EQ(three.at<cv::Vec3b>(three.rows - 1, three.cols - 1), kWhite);
}

TEST(BarChart, FullBarReachesTheTopAxisAndEmptyBarHasNoPixels) {
  const cv::Mat image = bar_chart({"full", "empty", "half"}, {1.0, 0.0, 0.5}, "error rate");
  const auto runs = bar_runs(image);
  ASSERT_EQ(runs.size(), 2u) << "the zero bar must not be drawn";
  const int x_full = (runs[0].first + runs[0].second) / 2;
  const int x_half = (runs[1].first + runs[1].second) / 2;
  const int x_empty = (x_full + x_half) / 2;  // equal slots: the middle one lies halfway

  std::vector<int> full_rows, half_rows;
  for (int y = 0; y < image.rows; ++y) {
    if (image.at<cv::Vec3b>(y, x_full) == kBar) full_rows.push_back(y);
    if (image.at<cv::Vec3b>(y, x_half) == kBar) half_rows.push_back(y);
    EXPECT_NE(image.at<cv::Vec3b>(y, x_empty), kBar) << "row " << y;
  }
  ASSERT_FALSE(full_rows.empty());
  ASSERT_FALSE(half_rows.empty());
  const int top = full_rows.front() - 1, bottom = full_rows.back() + 1;
  EXPECT_EQ(static_cast<int>(full_rows.size()), bottom - top - 1) << "the full bar has a gap";
  // The line just above the full bar is the top of the axis box: it runs
  // across the whole plot, through the empty slot too.
  EXPECT_EQ(image.at<cv::Vec3b>(top, x_full), kBlack);
  EXPECT_EQ(image.at<cv::Vec3b>(top, x_empty), kBlack);
  EXPECT_EQ(image.at<cv::Vec3b>(top, x_half), kBlack);
  EXPECT_EQ(image.at<cv::Vec3b>(bottom, x_empty), kBlack);
  // The half bar stands on the same baseline and reaches halfway.
  EXPECT_EQ(half_rows.back(), bottom - 1);
  EXPECT_NEAR(half_rows.front(), (top + bottom) / 2.0, 1.0);
  EXPECT_NE(image.at<cv::Vec3b>(half_rows.front() - 1, x_half), kBlack);
}

TEST(BarChart, BarHeightIsProportionalToTheValue) {
  const cv::Mat image = bar_chart({"a", "b", "c", "d"}, {1.0, 0.25, 0.6, 0.05}, "t");
  const auto runs = bar_runs(image);
  ASSERT_EQ(runs.size(), 4u);
  std::vector<int> heights;
  for (const auto& r : runs) {
    int h = 0;
    for (int y = 0; y < image.rows; ++y) h += image.at<cv::Vec3b>(y, (r.first + r.second) / 2) == kBar;
    heights.push_back(h);
  }
  const double full = heights[0] + 1;  // the top pixel row of the full bar is the axis line
  EXPECT_NEAR(heights[1] / full, 0.25, 0.01);
  EXPECT_NEAR(heights[2] / full, 0.6, 0.01);
  EXPECT_NEAR(heights[3] / full, 0.05, 0.01);
}

TEST(BarChart, SameInputGivesIdenticalBytes) {
  const std::vector<double> v = {0.15, 0.02, 0.4, 0.333, 1.0, 0.0};
  const cv::Mat a = bar_chart(metric_names(), v, "error rate per metric");
  const cv::Mat b = bar_chart(metric_names(), v, "error rate per metric");
  EXPECT_TRUE(identical(a, b));
  const fs::path dir = scratch("same_bytes");
  write_png((dir / "a.png").string(), a);
  write_png((dir / "b.png").string(), b);
  const auto bytes = [](const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_FALSE(bytes(dir / "a.png").empty());
  EXPECT_EQ(bytes(dir / "a.png"), bytes(dir / "b.png"));
}

TEST(BarChart, LongTitleWidensTheImage) {
  const cv::Mat plain = bar_chart({"a"}, {0.5}, "t");
  const cv::Mat titled = bar_chart({"a"}, {0.5}, "a rather long title for a chart with only one bar");
  EXPECT_GT(titled.cols, plain.cols);
  EXPECT_EQ(titled.at<cv::Vec3b>(titled.rows / 2, titled.cols - 1), kWhite);
}

TEST(BarChart, RejectsBadInput) {
  EXPECT_THROW(bar_chart({}, {}, "t"), InvalidInput);
  EXPECT_THROW(bar_chart({"a"}, {0.5, 0.2}, "t"), InvalidInput);
  EXPECT_THROW(bar_chart({"a", "b"}, {0.5}, "t"), InvalidInput);
  EXPECT_THROW(bar_chart({"a"}, {std::numeric_limits<double>::quiet_NaN()}, "t"), InvalidInput);
  EXPECT_THROW(bar_chart({"a"}, {std::numeric_limits<double>::infinity()}, "t"), InvalidInput);
  EXPECT_THROW(bar_chart({"a"}, {-0.01}, "t"), InvalidInput);
  EXPECT_THROW(bar_chart({"a"}, {1.01}, "t"), InvalidInput);
  try {
    bar_chart({"ok", "ccoeff"}, {0.5, 2.0}, "t");
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("ccoeff"), std::string::npos) << e.what();
  }
}

// --- confusion_heatmap -------------------------------------------------------

TEST(ConfusionHeatmap, GrowsWithTheNumberOfClasses) {
  const cv::Mat small = confusion_heatmap(class_names(3), confusions(3), "confusions");
  const cv::Mat large = confusion_heatmap(class_names(6), confusions(6), "confusions");
  EXPECT_EQ(small.type(), CV_8UC3);
  EXPECT_GT(large.cols, small.cols);
  EXPECT_GT(large.rows, small.rows);
}

TEST(ConfusionHeatmap, LargestFractionIsStrongestAndZeroCellIsWhite) {
  // Row fractions: (0, 1) and (0.25, 0.75).
  const cv::Mat image = confusion_heatmap({"cat", "dog"}, {{0, 4}, {1, 3}}, "confusions");
  cv::Mat sat(image.size(), CV_32S);
  int strongest = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      sat.at<int>(y, x) = saturation(image.at<cv::Vec3b>(y, x));
      strongest = std::max(strongest, sat.at<int>(y, x));
    }
  ASSERT_GT(strongest, 50);
  // B: pixels of the strongest colour; C: every clearly coloured pixel.
  cv::Rect b, c;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      if (sat.at<int>(y, x) == strongest) b |= cv::Rect(x, y, 1, 1);
      if (sat.at<int>(y, x) >= 10) c |= cv::Rect(x, y, 1, 1);
    }
  // The strongest cell is the top right one of the coloured cells, and square.
  EXPECT_EQ(b.br().x, c.br().x);
  EXPECT_EQ(b.y, c.y);
  EXPECT_NEAR(b.width, b.height, 1);
  EXPECT_NEAR(c.width, 2 * b.width, 2);
  EXPECT_NEAR(c.height, 2 * b.height, 2);
  // Top left cell (count 0): white throughout, no digit drawn.
  for (int y = b.y; y < b.br().y; ++y)
    for (int x = c.x; x < b.x - 1; ++x) ASSERT_EQ(image.at<cv::Vec3b>(y, x), kWhite) << x << "," << y;
  // Bottom row: 0.25 is lighter than 0.75, both lighter than 1.
  const int below = b.br().y + 3;
  const int s25 = sat.at<int>(below, c.x + 2), s75 = sat.at<int>(below, b.x + 2);
  EXPECT_GT(s25, 0);
  EXPECT_LT(s25, s75);
  EXPECT_LT(s75, strongest);
  // Blue-ish: the strong colour is darker than white in every channel.
  const cv::Vec3b strong = image.at<cv::Vec3b>(b.y + 2, b.x + 2);
  EXPECT_EQ(saturation(strong), strongest);
  EXPECT_GT(strong[0], strong[2]);
}

TEST(ConfusionHeatmap, ColoursFollowRowFractionsNotCounts) {
  const cv::Mat a = confusion_heatmap({"cat", "dog"}, {{1, 3}, {2, 2}}, "t");
  const cv::Mat b = confusion_heatmap({"cat", "dog"}, {{10, 30}, {7, 7}}, "t");
  ASSERT_EQ(a.size(), b.size());
  // Same fractions, different digits: the pixels that differ are few (digits only).
  int differing = 0;
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) differing += a.at<cv::Vec3b>(y, x) != b.at<cv::Vec3b>(y, x);
  EXPECT_GT(differing, 0);
  EXPECT_LT(differing, a.rows * a.cols / 20);
}

TEST(ConfusionHeatmap, SameInputGivesIdenticalBytes) {
  const cv::Mat a = confusion_heatmap(class_names(20), confusions(20), "confusions");
  const cv::Mat b = confusion_heatmap(class_names(20), confusions(20), "confusions");
  EXPECT_TRUE(identical(a, b));
}

TEST(ConfusionHeatmap, RejectsBadInput) {
  EXPECT_THROW(confusion_heatmap({}, {}, "t"), InvalidInput);
  EXPECT_THROW(confusion_heatmap({"a", "b"}, {{1, 0}}, "t"), InvalidInput);             // rows
  EXPECT_THROW(confusion_heatmap({"a", "b"}, {{1, 0}, {0, 1, 2}}, "t"), InvalidInput);  // not square
  EXPECT_THROW(confusion_heatmap({"a", "b"}, {{1}, {0}}, "t"), InvalidInput);
  EXPECT_THROW(confusion_heatmap({"a", "b"}, {{1, 0}, {-1, 1}}, "t"), InvalidInput);
}

TEST(ConfusionHeatmap, EmptyRowIsWhite) {
  const cv::Mat image = confusion_heatmap({"a", "b"}, {{0, 0}, {0, 5}}, "t");
  int coloured = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) coloured += saturation(image.at<cv::Vec3b>(y, x)) >= 10;
  EXPECT_GT(coloured, 0);  // the single full cell
  // Only one cell coloured: its pixels fit in a square about one cell large.
  cv::Rect box;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      if (saturation(image.at<cv::Vec3b>(y, x)) >= 10) box |= cv::Rect(x, y, 1, 1);
  EXPECT_NEAR(box.width, box.height, 1);
  EXPECT_GE(coloured, box.area() / 2);
}

// --- write_png ---------------------------------------------------------------

TEST(WritePng, WritesAReadableFileAndNoTemporary) {
  const fs::path dir = scratch("write");
  const cv::Mat bars = bar_chart(metric_names(), {0.15, 0.02, 0.4, 0.333, 1.0, 0.0}, "error rate per metric");
  const cv::Mat heat = confusion_heatmap(class_names(20), confusions(20), "confusions, 20 classes");
  write_png((dir / "bars.png").string(), bars);
  write_png((dir / "heatmap.png").string(), heat);
  const cv::Mat back = read_png((dir / "bars.png").string());
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.size(), bars.size());
  EXPECT_TRUE(identical(back, bars));  // PNG is lossless
  EXPECT_TRUE(identical(read_png((dir / "heatmap.png").string()), heat));
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
  EXPECT_EQ(files, 2u);
}

TEST(WritePng, IsPngWhateverTheExtension) {
  const fs::path dir = scratch("extension");
  const cv::Mat image = bar_chart({"a"}, {0.5}, "t");
  write_png((dir / "chart.out").string(), image);
  EXPECT_TRUE(identical(read_png((dir / "chart.out").string()), image));
}

// --- read_png ----------------------------------------------------------------

// A 2 x 1 RGB PNG written by hand (zlib and CRC from Python's standard
// library): a red pixel, then a blue one.
const unsigned char kRedBluePng[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
    0x00, 0x02, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00, 0x00, 0x7b, 0x40, 0xe8, 0xdd, 0x00, 0x00, 0x00,
    0x0d, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0x00, 0x04, 0xff, 0x01, 0x07, 0x00, 0x01, 0xff,
    0xe2, 0x23, 0x9e, 0x59, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

TEST(ReadPng, DecodesAFileItDidNotWriteInBgrOrder) {
  const fs::path path = scratch("read") / "red_blue.png";
  write_bytes(path, std::string(reinterpret_cast<const char*>(kRedBluePng), sizeof(kRedBluePng)));
  const cv::Mat image = read_png(path.string());
  ASSERT_EQ(image.type(), CV_8UC3);
  ASSERT_EQ(image.size(), cv::Size(2, 1));
  EXPECT_EQ(image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));  // red
  EXPECT_EQ(image.at<cv::Vec3b>(0, 1), cv::Vec3b(255, 0, 0));  // blue
}

TEST(ReadPng, KeepsGreyAndAlpha) {
  const fs::path dir = scratch("read_channels");
  cv::Mat grey(3, 5, CV_8UC1), bgra(4, 2, CV_8UC4);
  cv::randu(grey, 0, 256);
  cv::randu(bgra, 0, 256);
  bgra.forEach<cv::Vec4b>([](cv::Vec4b& p, const int*) { p[3] = 255; });  // PNG stores unpremultiplied colour
  write_png((dir / "grey.png").string(), grey);
  write_png((dir / "bgra.png").string(), bgra);
  const cv::Mat grey_back = read_png((dir / "grey.png").string());
  const cv::Mat bgra_back = read_png((dir / "bgra.png").string());
  EXPECT_EQ(grey_back.type(), CV_8UC1);
  EXPECT_TRUE(identical(grey_back, grey));
  EXPECT_EQ(bgra_back.type(), CV_8UC4);
  EXPECT_TRUE(identical(bgra_back, bgra));
}

TEST(ReadPng, RefusesAMissingOrBrokenFileNamingIt) {
  const fs::path dir = scratch("read_bad");
  const std::string missing = (dir / "missing.png").string();
  try {
    read_png(missing);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open image file");
  }
  const std::string cut = (dir / "cut.png").string();
  write_bytes(cut, std::string(reinterpret_cast<const char*>(kRedBluePng), 40));
  const std::string text = (dir / "text.png").string();
  write_bytes(text, "not a png at all");
  for (const std::string& path : {cut, text}) {
    try {
      read_png(path);
      FAIL() << "no exception for " << path;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": not a readable PNG file", 0), 0u) << e.what();
    }
  }
}

TEST(WritePng, MissingFolderIsAnIoErrorNamingThePath) {
  const std::string path = (fs::path(ISC_TEST_TMP_DIR) / "plot_no" / "such" / "dir" / "a.png").string();
  try {
    write_png(path, bar_chart({"a"}, {0.5}, "t"));
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
  }
  EXPECT_THROW(write_png(path, cv::Mat()), InvalidInput);
}

}  // namespace
}  // namespace isc
