#include "isc/report/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <ostream>

#include "isc/core/atomic_file.h"
#include "isc/core/detail/opencv_error.h"
#include "isc/core/exceptions.h"

namespace isc {

namespace {

// Sizes in pixels, chosen so that the pictures read well at 100 % zoom.
constexpr int kFace = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kMargin = 12;       // around the whole picture
constexpr int kPlotHeight = 300;  // bar chart: the 0..1 axis
constexpr int kMinSlot = 64;      // bar chart: horizontal room per bar
constexpr int kMaxBarWidth = 56;
constexpr int kMaxHorizontalLabel = 150;  // wider bar names are written vertically
constexpr int kMinCell = 34;              // heat map: cell side
constexpr std::size_t kMaxName = 24;

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kText(25, 25, 25);
const cv::Scalar kGrid(220, 220, 220);
const cv::Scalar kBar(180, 119, 31);
const cv::Scalar kCellLine(200, 200, 200);
const cv::Scalar kMatrixFrame(120, 120, 120);
const cv::Vec3d kHeatStrong(107, 48, 8);

struct Font {
  double scale;
  int thickness;
};
constexpr Font kTitleFont{0.7, 2};
constexpr Font kNameFont{0.5, 1};
constexpr Font kSmallFont{0.45, 1};  // ticks, bar values, class names
constexpr Font kCountFont{0.42, 1};
constexpr Font kCaptionFont{0.5, 1};

struct Extent {
  int width;
  int ascent;   // above the baseline
  int descent;  // below it
  int height() const { return ascent + descent; }
};

Extent measure(const std::string& s, Font f) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, kFace, f.scale, f.thickness, &baseline);
  return {size.width, size.height, baseline};
}

int widest(const std::vector<std::string>& texts, Font f) {
  int w = 0;
  for (const auto& t : texts) w = std::max(w, measure(t, f).width);
  return w;
}

/// `org` is the left end of the baseline, as for cv::putText.
void put(cv::Mat& image, const std::string& s, cv::Point org, Font f, const cv::Scalar& colour) {
  cv::putText(image, s, org, kFace, f.scale, colour, f.thickness, cv::LINE_AA);
}

/// Centred on `center_x`, baseline at `baseline_y`.
void put_centered(cv::Mat& image, const std::string& s, int center_x, int baseline_y, Font f,
                  const cv::Scalar& colour) {
  put(image, s, {center_x - measure(s, f).width / 2, baseline_y}, f, colour);
}

/// Dark text on white, turned to read bottom to top.
cv::Mat vertical_text(const std::string& s, Font f) {
  const Extent e = measure(s, f);
  const int pad = 1;
  cv::Mat canvas(e.height() + 2 * pad, e.width + 2 * pad, CV_8UC3, kWhite);
  put(canvas, s, {pad, pad + e.ascent}, f, kText);
  cv::Mat turned;
  cv::rotate(canvas, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  return turned;
}

/// Darkens `image` by `patch` (dark on white) at `top_left`, clipped to the image.
void stamp(cv::Mat& image, const cv::Mat& patch, cv::Point top_left) {
  const cv::Rect target = cv::Rect(top_left, patch.size()) & cv::Rect(0, 0, image.cols, image.rows);
  if (target.empty()) return;
  cv::Mat dst = image(target);
  cv::min(dst, patch(cv::Rect(target.tl() - top_left, target.size())), dst);
}

std::string shorten(const std::string& name) {
  return name.size() <= kMaxName ? name : name.substr(0, kMaxName - 2) + "..";
}

std::vector<std::string> shorten_all(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  out.reserve(names.size());
  for (const auto& n : names) out.push_back(shorten(n));
  return out;
}

std::string percent(double fraction, int decimals) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f%%", decimals, 100.0 * fraction);
  return buffer;
}

}  // namespace

cv::Mat bar_chart(const std::vector<std::string>& labels, const std::vector<double>& values, const std::string& title) {
  if (values.empty()) throw InvalidInput("bar_chart: no values to draw");
  if (labels.size() != values.size())
    throw InvalidInput("bar_chart: " + std::to_string(labels.size()) + " labels but " + std::to_string(values.size()) +
                       " values");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]) || values[i] < 0.0 || values[i] > 1.0)
      throw InvalidInput("bar_chart: value " + std::to_string(values[i]) + " of '" + labels[i] +
                         "' is not a number in [0, 1]");
  }
  const int n = static_cast<int>(values.size());
  const std::vector<std::string> names = shorten_all(labels);

  const int name_width = widest(names, kNameFont);
  const bool vertical_names = name_width > kMaxHorizontalLabel;
  const int slot = vertical_names ? kMinSlot : std::max(kMinSlot, name_width + 16);
  const int bar_width = std::min(kMaxBarWidth, slot * 6 / 10);
  const Extent title_extent = measure(title, kTitleFont);
  const Extent value_extent = measure("100.0%", kSmallFont);
  const Extent name_extent = measure("Ag", kNameFont);
  const int tick_width = measure("100%", kSmallFont).width;

  const int left = kMargin + tick_width + 10;
  const int content_width = left + n * slot + 16;
  const int width = std::max(content_width, title_extent.width + 2 * kMargin);
  const int x0 = left + (width - content_width) / 2;
  const int x1 = x0 + n * slot;
  const int y0 = kMargin + title_extent.height() + 14 + value_extent.ascent + 10;
  const int y1 = y0 + kPlotHeight;
  const int below = vertical_names ? name_width + 2 + 16 : name_extent.height() + 18;
  const int height = y1 + below + kMargin / 2;

  cv::Mat image(height, width, CV_8UC3, kWhite);
  const auto y_of = [&](double v) { return y1 - static_cast<int>(std::lround(v * kPlotHeight)); };

  for (int k = 0; k <= 4; ++k) {
    const double v = 0.25 * k;
    const int y = y_of(v);
    if (k > 0 && k < 4) cv::line(image, {x0 + 1, y}, {x1 - 1, y}, kGrid, 1);
    cv::line(image, {x0 - 5, y}, {x0 - 1, y}, kBlack, 1);
    const std::string tick = percent(v, 0);
    const Extent e = measure(tick, kSmallFont);
    put(image, tick, {x0 - 8 - e.width, y + e.ascent / 2}, kSmallFont, kText);
  }

  std::vector<int> bar_heights(n);
  for (int i = 0; i < n; ++i) {
    int h = y1 - y_of(values[i]);
    if (values[i] > 0.0 && h == 0) h = 1;  // visible however small
    bar_heights[i] = h;
    const int left_edge = x0 + i * slot + (slot - bar_width) / 2;
    if (h > 0) cv::rectangle(image, {left_edge, y1 - h}, {left_edge + bar_width - 1, y1 - 1}, kBar, cv::FILLED);
  }
  cv::rectangle(image, {x0, y0}, {x1, y1}, kBlack, 1);

  for (int i = 0; i < n; ++i) {
    const int cx = x0 + i * slot + slot / 2;
    const std::string text = percent(values[i], 1);
    const Extent e = measure(text, kSmallFont);
    int baseline = y1 - bar_heights[i] - 6;
    // Not across the top of the box: a value near 1 is written above it, like 1.
    if (baseline - e.ascent - 2 <= y0 && baseline > y0 - 6) baseline = y0 - 6;
    // A white box so that gridlines do not run through the digits.
    const int text_left = cx - e.width / 2;
    cv::rectangle(image, {text_left - 2, baseline - e.ascent - 2}, {text_left + e.width + 1, baseline + 2}, kWhite,
                  cv::FILLED);
    put(image, text, {text_left, baseline}, kSmallFont, kText);
    if (vertical_names) {
      const cv::Mat turned = vertical_text(names[i], kNameFont);
      stamp(image, turned, {cx - turned.cols / 2, y1 + 8});
    } else {
      put_centered(image, names[i], cx, y1 + 8 + name_extent.ascent, kNameFont, kText);
    }
  }
  put_centered(image, title, width / 2, kMargin + title_extent.ascent, kTitleFont, kBlack);
  return image;
}

cv::Mat confusion_heatmap(const std::vector<std::string>& classes, const std::vector<std::vector<int>>& counts,
                          const std::string& title) {
  if (classes.empty()) throw InvalidInput("confusion_heatmap: no classes");
  if (counts.size() != classes.size())
    throw InvalidInput("confusion_heatmap: " + std::to_string(classes.size()) + " classes but " +
                       std::to_string(counts.size()) + " rows of counts");
  const int n = static_cast<int>(classes.size());
  int max_count = 0;
  for (int i = 0; i < n; ++i) {
    if (counts[i].size() != classes.size())
      throw InvalidInput("confusion_heatmap: row " + std::to_string(i) + " has " + std::to_string(counts[i].size()) +
                         " counts, expected " + std::to_string(n) + " (the matrix must be square)");
    for (int j = 0; j < n; ++j) {
      if (counts[i][j] < 0)
        throw InvalidInput("confusion_heatmap: negative count " + std::to_string(counts[i][j]) + " at (" +
                           std::to_string(i) + ", " + std::to_string(j) + ")");
      max_count = std::max(max_count, counts[i][j]);
    }
  }
  const std::vector<std::string> names = shorten_all(classes);

  const int cell = std::max(kMinCell, measure(std::to_string(max_count), kCountFont).width + 10);
  const int name_width = widest(names, kSmallFont);
  const Extent name_extent = measure("Ag", kSmallFont);
  const Extent count_extent = measure("0", kCountFont);
  const Extent title_extent = measure(title, kTitleFont);
  const Extent caption_extent = measure("predicted", kCaptionFont);
  const cv::Mat true_caption = vertical_text("true", kCaptionFont);
  const bool vertical_columns = name_width > cell - 6;

  const int left = kMargin + true_caption.cols + 10 + name_width + 8;
  const int content_width = std::max(left + n * cell + 16, left + n * cell / 2 + caption_extent.width / 2 + kMargin);
  const int width = std::max(content_width, title_extent.width + 2 * kMargin);
  const int shift = (width - content_width) / 2;
  const int x0 = left + shift;
  const int x1 = x0 + n * cell;
  const int y0 = kMargin + title_extent.height() + 16;
  const int y1 = y0 + n * cell;
  const int column_names_height = vertical_columns ? name_width + 2 : name_extent.height();
  const int caption_baseline = y1 + 6 + column_names_height + 12 + caption_extent.ascent;
  const int height = caption_baseline + caption_extent.descent + kMargin;

  cv::Mat image(height, width, CV_8UC3, kWhite);
  for (int i = 0; i < n; ++i) {
    long long row_total = 0;
    for (int c : counts[i]) row_total += c;
    for (int j = 0; j < n; ++j) {
      const double f = row_total > 0 ? static_cast<double>(counts[i][j]) / static_cast<double>(row_total) : 0.0;
      cv::Scalar fill;
      for (int c = 0; c < 3; ++c) fill[c] = std::round(255.0 + f * (kHeatStrong[c] - 255.0));
      const cv::Point corner(x0 + j * cell, y0 + i * cell);
      cv::rectangle(image, corner, corner + cv::Point(cell - 1, cell - 1), fill, cv::FILLED);
      if (counts[i][j] == 0) continue;
      const int baseline = corner.y + (cell + count_extent.ascent) / 2;
      put_centered(image, std::to_string(counts[i][j]), corner.x + cell / 2, baseline, kCountFont,
                   f > 0.5 ? kWhite : kText);
    }
  }
  for (int k = 1; k < n; ++k) {
    cv::line(image, {x0 + k * cell, y0}, {x0 + k * cell, y1}, kCellLine, 1);
    cv::line(image, {x0, y0 + k * cell}, {x1, y0 + k * cell}, kCellLine, 1);
  }
  cv::rectangle(image, {x0, y0}, {x1, y1}, kMatrixFrame, 1);

  for (int i = 0; i < n; ++i) {
    const int w = measure(names[i], kSmallFont).width;
    put(image, names[i], {x0 - 8 - w, y0 + i * cell + (cell + name_extent.ascent) / 2}, kSmallFont, kText);
    const int cx = x0 + i * cell + cell / 2;
    if (vertical_columns) {
      const cv::Mat turned = vertical_text(names[i], kSmallFont);
      stamp(image, turned, {cx - turned.cols / 2, y1 + 6});
    } else {
      put_centered(image, names[i], cx, y1 + 6 + name_extent.ascent, kSmallFont, kText);
    }
  }
  stamp(image, true_caption, {kMargin + shift, (y0 + y1 - true_caption.rows) / 2});
  put_centered(image, "predicted", (x0 + x1) / 2, caption_baseline, kCaptionFont, kText);
  put_centered(image, title, width / 2, kMargin + title_extent.ascent, kTitleFont, kBlack);
  return image;
}

}  // namespace isc
