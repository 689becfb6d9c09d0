#pragma once
// Labelled mesh lists: a CSV manifest with the header `file,class`, one mesh
// per line, paths relative to the manifest's folder.

#include <cstdint>
#include <string>
#include <vector>

namespace isc {

struct ManifestEntry {
  std::string file;   ///< path as resolved against the manifest's folder
  std::string label;  ///< class name
  int line = 0;       ///< 1-based line in the manifest
};

/// The longest manifest read_manifest takes (256 MiB: millions of rows).
constexpr std::uint64_t kMaxManifestBytes = std::uint64_t{256} << 20;

/// Reads a manifest. The header must name the columns `file` and `class` (in
/// any order; other columns are ignored); fields may be double-quoted ("a,b"
/// with "" for a quote); blank lines are skipped; CRLF is accepted. Throws
/// IoError "<manifest>:<line>: <problem>" for an unreadable file, a missing
/// header column, a row with too few fields, an empty file or class name, a
/// mesh file that does not exist, a file listed twice (by any name: paths are
/// compared with links resolved), or no rows at all; and what read_input_file
/// refuses (a folder, a device, more than kMaxManifestBytes).
std::vector<ManifestEntry> read_manifest(const std::string& path);

/// The distinct class names in order of first appearance.
std::vector<std::string> manifest_classes(const std::vector<ManifestEntry>& entries);

}  // namespace isc
