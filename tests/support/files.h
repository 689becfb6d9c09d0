#pragma once
// Files for tests: the data folder's meshes, meshes written into the build tree's scratch folder, and
// a small tmpfs that stands in for a full disk.

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "isc/core/mesh.h"
#include "isc/io/mesh_io.h"

namespace isc::test {

/// The path of a file in the build tree's data folder (ISC_DATA_DIR):
/// data("cgal/man.off").
inline std::string data(const std::string& relative) { return std::string(ISC_DATA_DIR) + "/" + relative; }

/// A fresh, empty folder ISC_TEST_TMP_DIR/<prefix><the running test's
/// name>: a folder per test, since ctest runs the tests of a suite at once
/// and one's SetUp must not clear another's files.
inline std::filesystem::path fresh_test_folder(const std::string& prefix) {
  const std::filesystem::path dir =
      std::filesystem::path(ISC_TEST_TMP_DIR) /
      (prefix + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Reads a data mesh with the library's reader; false if it is missing.
inline bool load_off(const std::string& path, TriMesh& mesh) {
  if (!std::ifstream(path)) return false;
  mesh = read_mesh(path);
  return true;
}

/// `mesh` written as ISC_TEST_TMP_DIR/<folder>/<name> (the folder made if
/// missing); returns the file's path.
inline std::string write_test_mesh(const std::string& folder, const std::string& name, const TriMesh& mesh) {
  const std::filesystem::path dir = std::filesystem::path(ISC_TEST_TMP_DIR) / folder;
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  write_mesh(path, mesh);
  return path;
}

/// A 4 KiB tmpfs mounted at `at` (created if missing) while the object
/// lives, for tests of writes to a full disk. Mounting needs root: when it
/// cannot be done, mounted() is false and why_not() says why, for the test
/// to skip with.
class SmallTmpfs {
 public:
  explicit SmallTmpfs(const std::filesystem::path& at) : at_(at) {
    if (::geteuid() != 0) {
      why_not_ = "needs root to mount a small tmpfs";
      return;
    }
    std::filesystem::create_directories(at_);
    if (::mount("tmpfs", at_.c_str(), "tmpfs", 0, "size=4k") != 0)
      why_not_ = std::string("cannot mount a tmpfs here: ") + std::strerror(errno);
  }
  ~SmallTmpfs() {
    if (mounted()) ::umount2(at_.c_str(), MNT_DETACH);
  }
  SmallTmpfs(const SmallTmpfs&) = delete;
  SmallTmpfs& operator=(const SmallTmpfs&) = delete;

  bool mounted() const { return why_not_.empty(); }
  const std::string& why_not() const { return why_not_; }

 private:
  std::filesystem::path at_;
  std::string why_not_;
};

}  // namespace isc::test
