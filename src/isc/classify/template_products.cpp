#include "isc/classify/template_products.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "isc/core/exceptions.h"
#include "isc/core/parallel.h"

namespace isc {

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Rows of images multiplied at a time: a fixed size, so that each block's
/// product is the same whichever thread computes it.
constexpr Eigen::Index kBlockRows = 64;

RowMajor flattened(const std::vector<cv::Mat>& list, const cv::Size& size, const char* what) {
  RowMajor out(static_cast<Eigen::Index>(list.size()), static_cast<Eigen::Index>(size.area()));
  for (std::size_t i = 0; i < list.size(); ++i) {
    const cv::Mat& m = list[i];
    if (m.type() != CV_32FC1 || m.size() != size)
      throw InvalidInput(std::string("template products: ") + what + " " + std::to_string(i) +
                         " is not CV_32FC1 of the first image's size");
    for (int r = 0; r < m.rows; ++r)
      for (int c = 0; c < m.cols; ++c)
        out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(r) * m.cols + c) = m.at<float>(r, c);
  }
  return out;
}

}  // namespace

TemplateProducts::TemplateProducts(const std::vector<cv::Mat>& images, const std::vector<cv::Mat>& templates,
                                   int threads) {
  if (images.empty() || templates.empty() || images.front().empty())
    throw InvalidInput("template products: no images or no templates");
  const cv::Size size = images.front().size();
  // A set against itself (all pairs) is flattened once.
  const RowMajor a = flattened(images, size, "image");
  const RowMajor b_own = &images == &templates ? RowMajor() : flattened(templates, size, "template");
  const RowMajor& b = &images == &templates ? a : b_own;
  count_ = static_cast<double>(size.area());
  const auto sums = [](const RowMajor& m) {
    std::vector<Sums> out(static_cast<std::size_t>(m.rows()));
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      Sums& s = out[static_cast<std::size_t>(i)];
      s.sum = m.row(i).sum();
      s.squares = m.row(i).squaredNorm();
      s.constant = m.row(i).minCoeff() == m.row(i).maxCoeff();
      s.zero = s.constant && m(i, 0) == 0.0;
    }
    return out;
  };
  image_sums_ = sums(a);
  template_sums_ = sums(b);
  dot_.resize(a.rows(), b.rows());
  const Eigen::Index blocks = (a.rows() + kBlockRows - 1) / kBlockRows;
  parallel_for(static_cast<std::size_t>(blocks), threads, [&](std::size_t k) {
    const Eigen::Index from = static_cast<Eigen::Index>(k) * kBlockRows;
    const Eigen::Index rows = std::min(kBlockRows, a.rows() - from);
    dot_.middleRows(from, rows).noalias() = a.middleRows(from, rows) * b.transpose();
  });
}

double TemplateProducts::score(std::size_t i, std::size_t j, MatchMetric metric) const {
  const Sums& image = image_sums_.at(i);
  const Sums& templ = template_sums_.at(j);
  const double worst = worst_score(metric);
  // match_score's own refusals: placements a normed metric has no value for.
  if (metric == MatchMetric::CCoeffNormed && (image.constant || templ.constant)) return worst;
  if ((metric == MatchMetric::SqDiffNormed || metric == MatchMetric::CCorrNormed) && (image.zero || templ.zero))
    return worst;
  double num = dot_(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  const double n = count_;
  const double templ_mean = templ.sum / n;
  const double templ_variance = std::max(templ.squares / n - templ_mean * templ_mean, 0.0);
  switch (metric) {
    case MatchMetric::CCorr:
      break;
    case MatchMetric::CCoeff:
      num -= image.sum * templ_mean;
      break;
    case MatchMetric::SqDiff:
      num = std::max(image.squares - 2.0 * num + templ.squares, 0.0);
      break;
    case MatchMetric::CCoeffNormed:
    case MatchMetric::CCorrNormed:
    case MatchMetric::SqDiffNormed: {
      // matchTemplate: a template of no variance scores 1 under ccoeff_normed.
      if (metric == MatchMetric::CCoeffNormed && templ_variance < DBL_EPSILON) return 1.0;
      double window = image.squares, templ_norm = std::sqrt(templ.squares);
      if (metric == MatchMetric::CCoeffNormed) {
        num -= image.sum * templ_mean;
        window -= image.sum * image.sum / n;
        templ_norm = std::sqrt(templ_variance * n);
      }
      if (metric == MatchMetric::SqDiffNormed) num = std::max(image.squares - 2.0 * num + templ.squares, 0.0);
      const double diff = std::max(window, 0.0);
      const double den = diff <= std::min(0.5, 10 * FLT_EPSILON * image.squares) ? 0.0 : std::sqrt(diff) * templ_norm;
      if (std::abs(num) < den)
        num /= den;
      else if (std::abs(num) < den * 1.125)
        num = num > 0 ? 1.0 : -1.0;
      else
        num = metric != MatchMetric::SqDiffNormed ? 0.0 : 1.0;
      break;
    }
  }
  const double s = static_cast<float>(num);
  return std::isfinite(s) ? s : worst;
}

}  // namespace isc
