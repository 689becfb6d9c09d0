#include "isc/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "isc/exceptions.h"

namespace isc {

namespace {
std::atomic<unsigned> g_counter{0};

std::string make_temp_name(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const std::string tmp = "." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                          std::to_string(g_counter++) + target.extension().string();
  return (target.parent_path() / tmp).string();
}
}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temp_(make_temp_name(path_)) {}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  if (committed_) return;
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temp_.c_str());
    throw IoError(path_ + ": cannot write file (" + why + ")");
  }
  committed_ = true;
}

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                      bool binary) {
  AtomicFile file(path);
  {
    std::ofstream out(file.temp_path(), binary ? std::ios::out | std::ios::binary : std::ios::out);
    if (!out) throw IoError(path + ": cannot create file (" + std::strerror(errno) + ")");
    write(out);
    out.flush();
    if (!out) throw IoError(path + ": write failed");
  }
  file.commit();
}

}  // namespace isc
