#pragma once
// The descriptor pipeline for a mesh file: intake (read, check/repair,
// resample) and describe(), through a descriptor cache when one is given.

#include <functional>
#include <opencv2/core.hpp>
#include <string>

#include "isc/descriptor/descriptor.h"
#include "isc/descriptor/descriptor_cache.h"
#include "isc/mesh/intake.h"

namespace isc {

/// What describe_file gives.
struct FileDescriptor {
  /// What describe() gives for `options`: the matrix in their row order,
  /// CV_32FC1, and the sample vertices of the resampled mesh.
  Descriptor descriptor;
  /// The sampling-form descriptor it was made from (sampling_form): for the
  /// sampling and sorted orders the rows in farthest-point order, so its
  /// first P rows are a P-point farthest-point sampling's.
  cv::Mat sampling_rows;
  bool from_cache = false;  ///< taken from the cache rather than computed
};

/// Why the first `points` rows of FileDescriptor::sampling_rows cannot be
/// a `points`-point farthest-point sampling for `options`, as one line
/// naming the parameter: "points must be between 0 and the number of
/// samples (N)", or "points needs the sampling or sorted row order (the
/// canonical order reorders the samples)"; empty when they can (0 asks for
/// none).
std::string point_rows_unavailable(const DescriptorOptions& options, int points);

/// The per-point rows that classification by matching compares: the first
/// `points` rows of `sampling_rows` (CV_32FC1; 0 ≤ points ≤ rows, checked
/// by point_rows_unavailable), each value rounded to the nearest IEEE half
/// (binary16, ties to even: 11 significant bits, a relative error of at
/// most 2⁻¹¹ for values from 6.1e-5 to 65504, an absolute one of 3e-8
/// below; descriptor values lie in [0, angular bins]) and kept as
/// CV_32FC1. Queries, bank members and leave-one-out runs all compare these
/// rounded rows. The rounding moved no leave-one-out prediction on the
/// shared set and no best matching cost by more than 5.3e-5 of itself; it
/// makes a bank's point sets compress to about half (their low mantissa
/// bits are zero): the 20-class bank with 100 points per member takes
/// 7.5 MB instead of 10.6 MB (BENCHMARKS.md). An empty matrix for
/// points = 0.
cv::Mat matching_rows(const cv::Mat& sampling_rows, int points);

/// Describes the mesh in `path`: intake_mesh(path, intake, notes), then
/// describe() with sampling_form(options) on `threads` threads, then
/// from_sampling_form. With a cache, the sampling form is looked up first
/// (DescriptorCache::key of the file's bytes, intake.vertices, the sampling
/// form and intake_key_text) and stored after it is computed, so that both
/// row orders and every quantile count share one entry; a failed store is
/// passed to `store_failed` (its IoError's message) and is no error unless
/// `store_failed` throws (describe --cache without -o: the run's output). The
/// entry keeps the intake's repair notes, and a hit passes them to `notes`
/// again, so that a run says the same with the cache as without.
/// Results do not depend on the cache or the thread count. Throws what
/// intake and describe() throw, messages beginning with "<path>: ".
FileDescriptor describe_file(const std::string& path, const IntakeOptions& intake, const DescriptorOptions& options,
                             const DescriptorCache* cache = nullptr, int threads = 1, const RepairNotes& notes = {},
                             const std::function<void(const std::string&)>& store_failed = {});

/// describe_file for a mesh already in memory, as read_mesh gives it:
/// intake_mesh(raw, intake, notes), then describe() with
/// sampling_form(options) and from_sampling_form. The same result as
/// describe_file of a file holding `raw`, bit for bit; there is no cache
/// (its entries are keyed on a file's bytes). Messages carry no file name.
FileDescriptor describe_mesh(const TriMesh& raw, const IntakeOptions& intake, const DescriptorOptions& options,
                             int threads = 1, const RepairNotes& notes = {});

}  // namespace isc
