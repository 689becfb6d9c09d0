#pragma once
// The ISC-HKS descriptor of a mesh: a matrix with one row per geodesic
// farthest-point sample (or per quantile, see DescriptorOptions::quantiles)
// and, per field (a diffusion time, a signature's mean, ...), R·A columns — the
// |DFT| over the A angular bins of each of the R rings of the sample's
// polar chart (chart.h), so rows do not depend on which border point became
// landmark N. Stored as a CV_32FC1 cv::Mat: samples × (R·A·T).

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "isc/core/mesh.h"
#include "isc/descriptor/chart.h"
#include "isc/descriptor/descriptor_options.h"
#include "isc/descriptor/global_descriptor.h"

namespace isc {

struct Descriptor {
  cv::Mat matrix;            ///< samples × (R·A·T), CV_32FC1
  std::vector<int> samples;  ///< the sample vertices: of each row, or for ColumnSorted in sampling order
  /// The shape's Shape-DNA profile (of the descriptor's spectrum) and its
  /// surface's shell harmonics (global_descriptor.h).
  GlobalDescriptor global;
};

/// The most work describe() takes on, in vertices × (samples + eigenpairs):
/// the samples' distance fields (#V doubles each, one heat solve each) and
/// the spectrum's Lanczos basis (1.5 #V doubles per eigenpair) both grow
/// with it. The defaults (500 samples, 300 eigenpairs) allow 50,000
/// vertices; measured with them on icospheres (one core), 10,242 vertices
/// take 6.3 s and 190 MB, 40,962 41 s and 700 MB, 655,362 (refused) over
/// ten minutes and gigabytes.
constexpr long long kMaxDescribeWork = 40'000'000;

/// The most per-vertex signature values (#V × signature_columns()) the
/// fields are made from: the default 2000 vertices at the most HKS times
/// (kMaxHksTimes), 160 MB of doubles.
constexpr long long kMaxSignatureValues = 20'000'000;

/// Throws InvalidInput, on one line that says what to ask for instead, when
/// describing a mesh of `vertices` vertices with `options` would take more
/// than kMaxDescribeWork or kMaxSignatureValues. describe() checks it
/// before any work; describe_file() before resampling to a known count.
void check_describe_cost(long long vertices, const DescriptorOptions& options);

/// Describes a (resampled, repaired) mesh. Deterministic: same mesh and
/// options give the same bytes, whatever `threads` (the charts are built on
/// that many threads; 0: one per core). Throws InvalidInput for bad options,
/// fewer vertices than samples, a cost check_describe_cost() refuses, or
/// radii larger than the shape; SolverError
/// when the spectrum fails.
Descriptor describe(const TriMesh& mesh, const DescriptorOptions& options = {}, int threads = 1);

/// The options of the descriptor that `options`' row order is made from
/// without describing again: for RowOrder::ColumnSorted the sampling order
/// without quantiles (from_sampling_form sorts it), else `options` itself.
/// Lets one stored descriptor serve both orders and every quantile count.
DescriptorOptions sampling_form(const DescriptorOptions& options);

/// The row-order step: what describe(mesh, options) returns, from the matrix
/// describe(mesh, sampling_form(options)) returned. For ColumnSorted each
/// column sorted ascending, then with options.quantiles read at that many
/// ranks (column_quantiles); for the other orders `matrix` as it is.
cv::Mat from_sampling_form(const cv::Mat& matrix, const DescriptorOptions& options);

/// Each column of a column-sorted matrix (rows ascending) read at q evenly
/// spaced ranks, linearly interpolated: row i is rank i·(rows − 1)/(q − 1).
/// Throws InvalidInput unless 2 ≤ q.
cv::Mat column_quantiles(const cv::Mat& sorted, int q);

/// The per-vertex fields the charts average (#V by T), as describe() uses
/// them: each of the options' signatures (the HKS at the options' times, the
/// WKS, the SI-HKS) from one spectrum, each column scaled to [0, 1], reduced
/// by the options' FieldMode (Mean: one field per signature).
Eigen::MatrixXd descriptor_fields(const TriMesh& mesh, const DescriptorOptions& options);

/// The polar chart describe() builds around one vertex (for looking at it).
PolarChart descriptor_chart(const TriMesh& mesh, int vertex, const DescriptorOptions& options);

/// |DFT| over the angular bins of each ring: (R·A) by T bin means → one row of
/// R·A·T magnitudes, laid out field-major, then ring, then frequency.
std::vector<float> ring_spectra(const Eigen::MatrixXd& bin_means, int rings, int angular_bins);

}  // namespace isc
