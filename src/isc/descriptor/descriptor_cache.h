#pragma once
// A folder of computed descriptors, keyed by the mesh file's content, the
// resampling target and every descriptor parameter, so that reruns and
// leave-one-out runs do not describe a mesh twice.
//
// Entries are binary files "<key>.isc" (layout in descriptor_cache.cpp:
// their own key, the parameters, the matrix, the sample vertices and an
// FNV-1a checksum of all of it; an entry found under another key's name, or
// a link, is a miss), written under a temporary name and renamed into place: two runs
// may share a folder (the later rename wins; both wrote the same bytes), and
// a reader sees a whole entry or none. A truncated, damaged or mismatching
// entry is a miss: it is removed and the caller recomputes it.

#include <optional>
#include <string>
#include <vector>

#include "isc/descriptor/descriptor.h"
#include "isc/descriptor/descriptor_io.h"

namespace isc {

/// How old a temporary file in the cache folder must be before a new
/// DescriptorCache sweeps it away, when the process that made it is gone.
constexpr int kStaleTemporaryMinutes = 10;

class DescriptorCache {
 public:
  /// The folder is created on the first store(). Removes the temporaries a
  /// killed run left in it (".<key>.tmp-<pid>-<n>.isc"): those of a process
  /// that no longer runs on this machine and older than
  /// kStaleTemporaryMinutes (so that a run of another machine sharing the
  /// folder is left alone while it writes).
  explicit DescriptorCache(std::string folder);
  const std::string& folder() const { return folder_; }

  /// 16 hex digits: FNV-1a over the entry format, the file's bytes, the
  /// resampling target, to_string(options) and `intake`, a text naming
  /// every other setting of the mesh intake that decides whether the mesh is
  /// accepted (e.g. strict repair, a vertex limit), so that an entry made
  /// under looser settings is never used under stricter ones. The file is
  /// read as read_mesh reads it (read_mesh_bytes): a folder, a device, an
  /// oversized or plainly broken file is the reader's IoError naming it,
  /// before anything is hashed.
  static std::string key(const std::string& mesh_path, std::size_t vertices, const DescriptorOptions& options,
                         const std::string& intake = "");

  /// The entry for `key`, if there is a sound one made with exactly these
  /// parameters; a damaged one is deleted (nullopt). `repairs`, when given,
  /// receives the entry's repair notes (DescriptorRecord::repairs).
  std::optional<Descriptor> load(const std::string& key, std::size_t vertices, const DescriptorOptions& options,
                                 std::vector<std::string>* repairs = nullptr) const;

  /// Stores the record under `key`. Throws IoError if the folder cannot be
  /// created or the file written.
  void store(const std::string& key, const DescriptorRecord& record) const;

  /// The entry's path (whether or not it exists).
  std::string entry_path(const std::string& key) const;

 private:
  std::string folder_;
};

}  // namespace isc
