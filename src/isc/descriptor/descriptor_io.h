#pragma once
// Descriptor files: OpenCV FileStorage (.yml.gz) with the matrix and every
// parameter that produced it (the picture of one: report/descriptor_png.h).

#include <cstdint>
#include <functional>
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

/// Reads a matrix node as cv::FileStorage writes one (rows, cols, dt, data).
/// Before anything is allocated, checks that rows × cols × channels is the
/// number of values the node holds, so a file cannot make the reader
/// allocate more than its own size warrants. An absent node gives an empty
/// matrix (the caller checks). Throws IoError "<path>: <what> ..." otherwise.
cv::Mat read_matrix(const cv::FileNode& node, const std::string& path, const std::string& what);

/// Largest text a descriptor or bank file may hold, after decompression
/// (1 GiB): OpenCV's FileStorage reads a whole file into memory, so a small
/// .gz that inflates to gigabytes (a "gzip bomb") must be refused before it
/// is parsed. Room enough for banks of some 2 000 meshes in mode all with
/// --points 50 (member sizes in descriptor_io.cpp).
constexpr std::uint64_t kMaxStorageBytes = std::uint64_t{1} << 30;

/// Deepest nesting an isc file may have: brackets ('[', '{') open at once,
/// and columns of indentation (leading "- " included) outside brackets. isc
/// writes 1 and 9; OpenCV's parser recurses per level, so deep nesting
/// would overflow its stack.
constexpr std::uint64_t kMaxStorageNesting = 64;
constexpr std::uint64_t kMaxStorageIndent = 256;
/// Longest line an isc file may have (1 MiB). OpenCV wraps long lists and
/// caps a string at 4096 characters, so isc's lines stay under some 8 KiB.
constexpr std::uint64_t kMaxStorageLine = std::uint64_t{1} << 20;

/// Checks a descriptor or bank file before OpenCV's FileStorage parses it,
/// in one streaming pass (little memory, whatever the size): throws IoError
/// "<path>: not <what>" unless its text (after gzip decompression for a name
/// ending in ".gz") begins with `prefix`, IoError naming `path` if that text
/// is longer than `limit` bytes, and IoError "<path>: not <what> (nested
/// more than N deep)" (or "indented more than N columns deep", "a line
/// longer than N bytes") past kMaxStorageNesting, kMaxStorageIndent or
/// kMaxStorageLine; nesting counts outside quoted strings. isc's
/// files begin with "%YAML:1.0\n---\nformat: <kind>\n", so anything else
/// never reaches the parser. A damaged gzip stream past the prefix is left
/// to the parser, which names it.
void check_storage(const std::string& path, const std::string& prefix, const std::string& what,
                   std::uint64_t limit = kMaxStorageBytes);

/// check_storage for YAML text already in memory (e.g. the header of a
/// binary bank): IoError "<path>: not <what>" unless `text` begins with
/// `prefix`, and past the same size, nesting, indentation and line limits.
void check_storage_text(const std::string& text, const std::string& path, const std::string& prefix,
                        const std::string& what, std::uint64_t limit = kMaxStorageBytes);

/// Throws IoError "<path>: ..." unless `vertices` (a file's resampling
/// target) is 0 or a target resample() accepts, and, when not 0, at least
/// `options.samples` (describe() needs a vertex per sample).
void check_vertices(const std::string& path, std::size_t vertices, const DescriptorOptions& options);

/// Writes an OpenCV FileStorage (YAML) document to `path`: `fill` puts the
/// nodes into a storage kept in memory, whose text is then written through
/// write_atomically, gzip-compressed when `path` ends in ".gz" (as OpenCV
/// would). Every write is checked, so a full disk or a missing folder is an
/// IoError naming `path` (and `what`, e.g. "bank"), with nothing left
/// behind and nothing logged by OpenCV.
void write_storage(const std::string& path, const std::string& what, const std::function<void(cv::FileStorage&)>& fill);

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
