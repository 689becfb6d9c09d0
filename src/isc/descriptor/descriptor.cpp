#include "isc/descriptor/descriptor.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/core.hpp>

#include "isc/core/cancel.h"
#include "isc/core/exceptions.h"
#include "isc/core/parallel.h"
#include "isc/descriptor/global_descriptor.h"
#include "isc/geodesic/sampling.h"
#include "isc/spectral/sihks.h"
#include "isc/spectral/spectrum.h"
#include "isc/spectral/wks.h"

namespace isc {

namespace {

std::vector<double> absolute_radii(const TriMesh& mesh, const DescriptorOptions& options) {
  if (options.absolute_radii) return options.radii;
  const double scale = std::sqrt(surface_area(mesh));
  std::vector<double> radii = options.radii;
  for (double& r : radii) r *= scale;
  return radii;
}

/// Landmark N's key and the sampling start: the first field (the first
/// signature's mean field for FieldMode::Mean), a quantity intrinsic to the
/// shape.
int argmax_lowest_index(const Eigen::VectorXd& key) {
  int best = 0;
  for (int v = 1; v < key.size(); ++v)
    if (key[v] > key[best]) best = v;
  return best;
}

/// One signature's columns (#V by signature_columns(kind)), each scaled to
/// [0, 1] over the vertices.
Eigen::MatrixXd unit_signature(const Spectrum& s, SignatureKind kind, const DescriptorOptions& options) {
  switch (kind) {
    case SignatureKind::Hks:
      return unit_range_columns(heat_kernel_signature(s, options.hks));
    case SignatureKind::Wks: {
      WksOptions wks;
      wks.energies = options.energies;
      return unit_range_columns(wave_kernel_signature(s, wks));
    }
    case SignatureKind::Sihks: {
      SihksOptions sihks;
      sihks.frequencies = options.frequencies;
      return unit_range_columns(scale_invariant_hks(s, sihks));
    }
  }
  throw InvalidInput("descriptor: unknown signature");
}

/// The spectrum the fields are made from: the options' operator and
/// eigenpairs (capped at #V − 1).
Spectrum descriptor_spectrum(const TriMesh& mesh, const DescriptorOptions& options) {
  const Laplacian L = laplacian(mesh, options.laplacian);
  SpectrumOptions spectrum_options;
  spectrum_options.k = std::min<int>(options.eigenpairs, static_cast<int>(mesh.V.rows()) - 1);
  return spectrum(L, spectrum_options);
}

Eigen::MatrixXd fields_from_spectrum(const Spectrum& s, const DescriptorOptions& options) {
  std::vector<Eigen::MatrixXd> parts;
  Eigen::Index stacked = 0;
  for (SignatureKind kind : options.signature) {
    parts.push_back(unit_signature(s, kind, options));
    stacked += parts.back().cols();
  }
  const Eigen::Index n = s.vectors.rows();
  switch (options.field) {
    case FieldMode::Mean: {
      Eigen::MatrixXd fields(n, static_cast<Eigen::Index>(parts.size()));
      for (std::size_t i = 0; i < parts.size(); ++i)
        fields.col(static_cast<Eigen::Index>(i)) = parts[i].rowwise().mean();
      return fields;
    }
    case FieldMode::Single: {
      Eigen::Index index = options.time_index;
      for (const Eigen::MatrixXd& part : parts) {
        if (index < part.cols()) return part.col(index);
        index -= part.cols();
      }
      throw InvalidInput("descriptor: time index " + std::to_string(options.time_index) + " out of range (" +
                         std::to_string(stacked) + " signature columns)");
    }
    case FieldMode::AllTimes: {
      Eigen::MatrixXd fields(n, stacked);
      Eigen::Index at = 0;
      for (const Eigen::MatrixXd& part : parts) {
        fields.middleCols(at, part.cols()) = part;
        at += part.cols();
      }
      return fields;
    }
  }
  throw InvalidInput("descriptor: unknown field mode");
}

}  // namespace

void check_describe_cost(long long vertices, const DescriptorOptions& options) {
  const long long eigenpairs = std::min<long long>(options.eigenpairs, std::max(vertices - 1, 1LL));
  const long long work = vertices * (options.samples + eigenpairs);
  if (work > kMaxDescribeWork) {
    // The largest count these options may describe.
    const long long most = kMaxDescribeWork / (options.samples + std::min<long long>(options.eigenpairs, vertices));
    throw InvalidInput("descriptor: " + std::to_string(vertices) + " vertices are too many to describe with " +
                       std::to_string(options.samples) + " samples and " + std::to_string(eigenpairs) +
                       " eigenpairs (work vertices x (samples + eigenpairs) " + std::to_string(work) + ", limit " +
                       std::to_string(kMaxDescribeWork) + ": about " + std::to_string(most) +
                       " vertices; beyond it minutes and gigabytes): resample with vertices=" +
                       std::to_string(std::min<long long>(most, 2000)) + " or fewer samples and eigenpairs");
  }
  const long long values = vertices * options.signature_columns();
  if (values > kMaxSignatureValues)
    throw InvalidInput("descriptor: " + std::to_string(vertices) + " vertices x " +
                       std::to_string(options.signature_columns()) + " signature columns are " +
                       std::to_string(values) + " per-vertex values, more than the " +
                       std::to_string(kMaxSignatureValues) +
                       " the fields may hold: resample to fewer vertices (vertices) or ask for fewer times");
}

Eigen::MatrixXd descriptor_fields(const TriMesh& mesh, const DescriptorOptions& options) {
  options.validate();
  check_describe_cost(mesh.V.rows(), options);
  return fields_from_spectrum(descriptor_spectrum(mesh, options), options);
}

std::vector<float> ring_spectra(const Eigen::MatrixXd& bin_means, int rings, int angular_bins) {
  if (bin_means.rows() != rings * angular_bins)
    throw InvalidInput("ring spectra: expected " + std::to_string(rings * angular_bins) + " bins");
  std::vector<float> row;
  row.reserve(static_cast<std::size_t>(bin_means.size()));
  cv::Mat bins(1, angular_bins, CV_64F), spectrum;
  for (Eigen::Index t = 0; t < bin_means.cols(); ++t)
    for (int i = 0; i < rings; ++i) {
      for (int a = 0; a < angular_bins; ++a) bins.at<double>(0, a) = bin_means(i * angular_bins + a, t);
      cv::dft(bins, spectrum, cv::DFT_COMPLEX_OUTPUT);
      for (int a = 0; a < angular_bins; ++a) {
        const cv::Vec2d z = spectrum.at<cv::Vec2d>(0, a);
        row.push_back(static_cast<float>(std::hypot(z[0], z[1])));
      }
    }
  return row;
}

DescriptorOptions sampling_form(const DescriptorOptions& options) {
  DescriptorOptions base = options;
  if (base.order == RowOrder::ColumnSorted) {
    base.order = RowOrder::Sampling;
    base.quantiles = 0;
  }
  return base;
}

cv::Mat from_sampling_form(const cv::Mat& matrix, const DescriptorOptions& options) {
  if (options.order != RowOrder::ColumnSorted) return matrix;
  cv::Mat sorted;
  cv::sort(matrix, sorted, cv::SORT_EVERY_COLUMN | cv::SORT_ASCENDING);
  return options.quantiles != 0 ? column_quantiles(sorted, options.quantiles) : sorted;
}

cv::Mat column_quantiles(const cv::Mat& sorted, int q) {
  if (q < 2) throw InvalidInput("quantiles: need at least 2");
  if (sorted.type() != CV_32FC1 || sorted.rows < 1) throw InvalidInput("quantiles: expected a CV_32FC1 matrix");
  cv::Mat out(q, sorted.cols, CV_32FC1);
  for (int i = 0; i < q; ++i) {
    const double position = static_cast<double>(i) * (sorted.rows - 1) / (q - 1);
    const int lo = static_cast<int>(std::floor(position));
    const int hi = std::min(lo + 1, sorted.rows - 1);
    const double w = position - lo;
    for (int c = 0; c < sorted.cols; ++c)
      out.at<float>(i, c) = static_cast<float>((1.0 - w) * sorted.at<float>(lo, c) + w * sorted.at<float>(hi, c));
  }
  return out;
}

PolarChart descriptor_chart(const TriMesh& mesh, int vertex, const DescriptorOptions& options) {
  if (vertex < 0 || vertex >= mesh.V.rows())
    throw InvalidInput("chart vertex " + std::to_string(vertex) + " out of range (" + std::to_string(mesh.V.rows()) +
                       " vertices)");
  // Where describe() builds the charts (working_origin): the same chart.
  TriMesh near = mesh;
  near.V.rowwise() -= working_origin(mesh.V);
  const Eigen::MatrixXd fields = descriptor_fields(near, options);
  const GeodesicSolver geodesics(near, options.geodesic);
  const PolarChartBuilder builder(near);
  return builder.chart(vertex, geodesics.distances(vertex), fields.col(0), absolute_radii(near, options),
                       options.angular_bins);
}

namespace {
Descriptor describe_near_origin(const TriMesh& mesh, const DescriptorOptions& options, int threads);
}  // namespace

Descriptor describe(const TriMesh& mesh, const DescriptorOptions& options, int threads) {
  // Edge vectors and areas are differences of coordinates: a mesh far from
  // the origin is described where they keep their digits (working_origin;
  // every mesh near the origin is described as it is).
  const Eigen::RowVector3d origin = working_origin(mesh.V);
  if (origin.isZero()) return describe_near_origin(mesh, options, threads);
  TriMesh near = mesh;
  near.V.rowwise() -= origin;
  return describe_near_origin(near, options, threads);
}

namespace {

Descriptor describe_near_origin(const TriMesh& mesh, const DescriptorOptions& options, int threads) {
  options.validate();
  const auto n = static_cast<int>(mesh.V.rows());
  check_describe_cost(n, options);
  if (n < options.samples)
    throw InvalidInput("descriptor: the mesh has " + std::to_string(n) + " vertices, fewer than the " +
                       std::to_string(options.samples) + " samples asked for");
  const Spectrum eigen = descriptor_spectrum(mesh, options);
  check_cancelled();
  const Eigen::MatrixXd fields = fields_from_spectrum(eigen, options);
  const Eigen::VectorXd key = fields.col(0);
  const std::vector<double> radii = absolute_radii(mesh, options);

  const GeodesicSolver geodesics(mesh, options.geodesic);
  FarthestPointOptions sampling;
  sampling.count = options.samples;
  sampling.start = argmax_lowest_index(key);
  sampling.keep = radii.back();  // the charts read no farther
  const FarthestPointSamples samples = farthest_point_samples(geodesics, sampling);
  check_cancelled();

  const PolarChartBuilder builder(mesh);
  const int cols = static_cast<int>(radii.size()) * options.angular_bins * static_cast<int>(fields.cols());
  cv::Mat matrix(options.samples, cols, CV_32FC1);
  // Rows are independent: each thread fills rows j ≡ t (mod workers), so the
  // result does not depend on the thread count.
  auto fill_rows = [&](int first, int step) {
    for (int j = first; j < options.samples; j += step) {
      check_cancelled();
      const PolarChart chart =
          builder.chart(samples.vertices[j], samples.distances.col(j), key, radii, options.angular_bins);
      const std::vector<float> row =
          ring_spectra(chart.bin_means(fields), static_cast<int>(radii.size()), options.angular_bins);
      std::copy(row.begin(), row.end(), matrix.ptr<float>(j));
    }
  };
  run_threads(threads, fill_rows, static_cast<std::size_t>(options.samples));

  Descriptor d;
  d.samples = samples.vertices;
  d.global.shape_dna = shape_dna(eigen.values);
  check_cancelled();
  d.global.harmonics = shell_harmonics(mesh);
  switch (options.order) {
    case RowOrder::Sampling:
      d.matrix = matrix;
      break;
    case RowOrder::Canonical: {
      std::vector<int> order(static_cast<std::size_t>(options.samples));
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(),
                       [&](int a, int b) { return key[samples.vertices[a]] > key[samples.vertices[b]]; });
      d.matrix.create(matrix.rows, matrix.cols, CV_32FC1);
      for (int r = 0; r < options.samples; ++r) {
        matrix.row(order[r]).copyTo(d.matrix.row(r));
        d.samples[r] = samples.vertices[order[r]];
      }
      break;
    }
    case RowOrder::ColumnSorted:
      d.matrix = from_sampling_form(matrix, options);
      break;
  }
  return d;
}

}  // namespace

}  // namespace isc
