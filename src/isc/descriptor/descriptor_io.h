#pragma once
// Descriptor files: OpenCV FileStorage (.yml.gz) with the matrix and every
// parameter that produced it (the picture of one: report/descriptor_png.h).

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "isc/descriptor/descriptor.h"

namespace isc {

/// What a descriptor file holds besides the matrix.
struct DescriptorRecord {
  Descriptor descriptor;
  DescriptorOptions options;
  std::size_t vertices = 0;  ///< resampling target the mesh was prepared with (0: kept as is)
  std::string source;        ///< mesh file it was computed from
  /// The repairs the intake made to the mesh, one note each (intake.h,
  /// RepairNotes): kept by the cache, which replays them on a hit. Not in
  /// descriptor files.
  std::vector<std::string> repairs;
};

/// Writes a FileStorage file (YAML; gzip-compressed when the name ends in
/// .gz) with nodes "descriptor" (the matrix), "samples", "source",
/// "vertices" and one node per DescriptorOptions field. Atomic; throws
/// IoError naming the path.
void write_descriptor(const std::string& path, const DescriptorRecord& record);

/// Reads what write_descriptor wrote. Throws IoError naming the path for a
/// missing, unreadable, truncated or malformed file.
DescriptorRecord read_descriptor(const std::string& path);

/// Throws IoError "<path>: ..." unless `vertices` (a file's resampling
/// target) is 0 or a target resample() accepts, and, when not 0, at least
/// `options.samples` (describe() needs a vertex per sample).
void check_vertices(const std::string& path, std::size_t vertices, const DescriptorOptions& options);

/// Writes every DescriptorOptions field as a top-level node of an open
/// FileStorage (shared by descriptor files and template banks); a parameter
/// with an optional node (signature, energies, frequencies) only where it
/// applies, so that files of the HKS alone are as they always were.
void write_descriptor_options(cv::FileStorage& fs, const DescriptorOptions& options);

/// Reads what write_descriptor_options wrote from `root`; an optional node
/// that is missing reads as the default (no signature node: hks). Throws
/// IoError naming `path` for a missing or invalid entry.
DescriptorOptions read_descriptor_options(const cv::FileNode& root, const std::string& path);

}  // namespace isc
