#pragma once
// Output files appear whole or not at all: everything isc writes goes to a
// temporary file in the target's folder and is renamed into place once it is
// complete, so an interrupted or failed run leaves no half-written output.

#include <functional>
#include <ostream>
#include <string>

namespace isc {

/// A temporary file beside `path` that becomes `path` on commit().
/// Destroying it uncommitted removes the temporary file. Use it with writers
/// that need a file name (cv::imwrite, cv::FileStorage).
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Where to write: "<folder>/.<name>.tmp-<pid>-<n><ext>" (same extension as
  /// the target, so format sniffing by extension still works).
  const std::string& temp_path() const { return temp_; }
  const std::string& path() const { return path_; }
  /// Renames the temporary file to path(). Throws IoError if it is missing or
  /// the rename fails.
  void commit();

 private:
  std::string path_;
  std::string temp_;
  bool committed_ = false;
};

/// Opens a temporary file beside `path`, lets `write` fill the stream, checks
/// the stream, and renames it into place. Throws IoError naming `path` if the
/// file cannot be created or written; any exception from `write` is rethrown
/// after the temporary file is removed.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                      bool binary = false);

}  // namespace isc
