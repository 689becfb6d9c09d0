#include "isc/descriptor_cache.h"

#include <filesystem>
#include <fstream>
#include <vector>

#include "isc/exceptions.h"
#include "isc/hash.h"

namespace isc {

namespace fs = std::filesystem;

DescriptorCache::DescriptorCache(std::string folder) : folder_(std::move(folder)) {}

std::string DescriptorCache::entry_path(const std::string& key) const {
  return (fs::path(folder_) / (key + ".yml.gz")).string();
}

std::string DescriptorCache::key(const std::string& mesh_path, std::size_t vertices,
                                 const DescriptorOptions& options) {
  std::ifstream in(mesh_path, std::ios::binary);
  if (!in) throw IoError(mesh_path + ": cannot open file");
  Fnv1a64 h;
  // Bump when a change to the pipeline changes descriptors for the same
  // parameters, so old entries are not reused.
  h.add("isc-cache-1");
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    h.add(buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw IoError(mesh_path + ": read error");
  h.add(std::to_string(vertices));
  h.add(to_string(options));
  return h.hex();
}

std::optional<Descriptor> DescriptorCache::load(const std::string& key, std::size_t vertices,
                                                const DescriptorOptions& options) const {
  const std::string path = entry_path(key);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  try {
    DescriptorRecord r = read_descriptor(path);
    if (r.vertices == vertices && to_string(r.options) == to_string(options)) return std::move(r.descriptor);
  } catch (const Error&) {
    // Damaged: fall through, remove it and let the caller recompute.
  }
  fs::remove(path, ec);
  return std::nullopt;
}

void DescriptorCache::store(const std::string& key, const DescriptorRecord& record) const {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (!fs::is_directory(folder_, ec)) throw IoError(folder_ + ": cannot create cache folder");
  write_descriptor(entry_path(key), record);
}

}  // namespace isc
