#pragma once
// A folder of computed descriptors, keyed by the mesh file's content, the
// resampling target and every descriptor parameter, so that reruns and
// leave-one-out runs do not describe a mesh twice.
//
// Entries are binary files "<key>.isc" (layout in descriptor_cache.cpp:
// their own key, the parameters, the matrix, the sample vertices, the
// repair notes and an HMAC-SHA-256 of all of it keyed with the folder's
// secret, detail/cache_secret.h), written under a temporary name and renamed
// into place: two runs may share a folder (the later rename wins; both wrote
// the same bytes), and a reader sees a whole entry or none. A truncated,
// damaged, forged or mismatching entry, one found under another key's name,
// one of another folder (another secret) or a link is a miss: it is removed
// and the caller recomputes it. The MAC stops a writer who cannot read the
// secret (mode 0600, its owner's only); the owner can always forge.

#include <array>
#include <memory>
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
  /// The folder and its secret are created on the first store(). Removes
  /// the temporaries a killed run left in it (".<key>.tmp-<pid>-<n>.isc"):
  /// those of a process that no longer runs on this machine and older than
  /// kStaleTemporaryMinutes (so that a run of another machine sharing the
  /// folder is left alone while it writes). Throws IoError (naming the
  /// secret, read_cache_secret) when the folder has a secret that is not a
  /// sound one of this user's: a cache others could forge is refused, not
  /// used or silently replaced.
  explicit DescriptorCache(std::string folder);
  const std::string& folder() const { return folder_; }

  /// 32 hex digits: the first half of a SHA-256 over the entry format, the
  /// file's bytes, the resampling target, to_string(options) and `intake`, a
  /// text naming every other setting of the mesh intake that decides whether
  /// the mesh is accepted (e.g. strict repair, a vertex limit), so that an
  /// entry made under looser settings is never used under stricter ones
  /// (and no mesh can be made to share another's key). The file is read as
  /// read_mesh reads it (read_mesh_bytes): a folder, a device, an oversized
  /// or plainly broken file is the reader's IoError naming it, before
  /// anything is hashed.
  static std::string key(const std::string& mesh_path, std::size_t vertices, const DescriptorOptions& options,
                         const std::string& intake = "");

  /// The entry for `key`, if there is a sound one made with exactly these
  /// parameters and the folder's secret; a damaged or forged one is deleted
  /// (nullopt), and so is any entry while the folder has no secret. `repairs`, when given,
  /// receives the entry's repair notes (DescriptorRecord::repairs).
  std::optional<Descriptor> load(const std::string& key, std::size_t vertices, const DescriptorOptions& options,
                                 std::vector<std::string>* repairs = nullptr) const;

  /// Stores the record under `key`, making the folder and its secret if
  /// missing. Throws IoError if they cannot be made or the file written.
  void store(const std::string& key, const DescriptorRecord& record) const;

  /// The entry's path (whether or not it exists).
  std::string entry_path(const std::string& key) const;

 private:
  struct Secret;
  /// The folder's secret once read or made (shared by copies; threads
  /// describing meshes at once use one cache).
  std::optional<std::array<unsigned char, 32>> secret(bool make) const;

  std::string folder_;
  std::shared_ptr<Secret> secret_;
};

}  // namespace isc
