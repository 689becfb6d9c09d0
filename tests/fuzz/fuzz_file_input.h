#pragma once
// For fuzz targets whose reader takes a path: the input is written to a file
// in a per-process folder that also holds a few small meshes (a.off, b.off,
// c.ply) so that manifest lines naming them get past the existence check.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace isc::fuzz {

inline const std::filesystem::path& folder() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("isc-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    for (const char* name : {"a.off", "b.off", "c.ply"})
      std::ofstream(d / name) << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    return d;
  }();
  return dir;
}

/// Writes the input to <folder>/<name> and returns that path.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = (folder() / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace isc::fuzz
