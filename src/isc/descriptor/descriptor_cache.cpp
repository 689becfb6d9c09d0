#include "isc/descriptor/descriptor_cache.h"

#include <nettle/hmac.h>
#include <nettle/memops.h>
#include <nettle/sha2.h>
#include <signal.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <vector>

#include "isc/core/atomic_file.h"
#include "isc/core/detail/binary_buffer.h"
#include "isc/core/exceptions.h"
#include "isc/descriptor/detail/cache_secret.h"
#include "isc/io/mesh_io.h"

namespace isc {

namespace fs = std::filesystem;

namespace {

// Entry layout (native byte order; the byte-order mark makes a file from a
// machine of the other order a miss, not garbage):
//   "isc-cache-7\n"                       12 bytes
//   uint32 0x01020304                     byte-order mark
//   uint32 length, then that many bytes   the entry's own key, so that an
//                                         entry copied or linked under
//                                         another key's name is a miss
//   uint64 vertices
//   uint32 length, then that many bytes   to_string(options)
//   uint32 length, then that many bytes   source
//   int32 rows, int32 cols                the matrix, CV_32FC1
//   float  rows·cols                      row-major
//   int32 count, then count int32         sample vertices
//   int32 count, then count float         the global Shape-DNA profile
//   int32 count, then count float         the global shell harmonics
//   uint32 count, then count texts        the intake's repair notes (each
//                                         uint32 length, then the bytes)
//   32 bytes                              HMAC-SHA-256 of every byte before
//                                         it, keyed with the folder's secret
// (Format 6 ended in an unkeyed FNV-1a checksum, which anyone could
// recompute over an edited entry; its entries are misses.)
constexpr char kMagic[] = "isc-cache-7\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
constexpr std::size_t kTagSize = SHA256_DIGEST_SIZE;
static_assert(detail::kCacheSecretBytes == 32, "DescriptorCache::secret() holds 32 bytes");
constexpr std::uint32_t kByteOrder = 0x01020304u;
// No descriptor comes near this (500 × 1200 floats is 2.4 MB); a larger
// file is not one of ours and is not read into memory.
constexpr std::uintmax_t kMaxEntryBytes = std::uintmax_t{1} << 30;

using detail::Reader;
using detail::Writer;

/// HMAC-SHA-256 of `size` bytes at `data`, keyed with `secret`.
std::array<std::uint8_t, kTagSize> entry_tag(const detail::CacheSecret& secret, const void* data, std::size_t size) {
  hmac_sha256_ctx context;
  hmac_sha256_set_key(&context, secret.size(), secret.data());
  hmac_sha256_update(&context, size, static_cast<const std::uint8_t*>(data));
  std::array<std::uint8_t, kTagSize> tag{};
  hmac_sha256_digest(&context, tag.size(), tag.data());
  return tag;
}

/// SHA-256 over a sequence of texts, each after its length (so that "ab"
/// then "c" differs from "a" then "bc").
class KeyHash {
 public:
  KeyHash() { sha256_init(&context_); }
  KeyHash& add(const void* data, std::size_t size) {
    const auto length = static_cast<std::uint64_t>(size);
    sha256_update(&context_, sizeof(length), reinterpret_cast<const std::uint8_t*>(&length));
    sha256_update(&context_, size, static_cast<const std::uint8_t*>(data));
    return *this;
  }
  KeyHash& add(const std::string& text) { return add(text.data(), text.size()); }
  /// The digest's first 16 bytes as 32 lowercase hex digits.
  std::string hex() {
    std::array<std::uint8_t, SHA256_DIGEST_SIZE> digest{};
    sha256_digest(&context_, digest.size(), digest.data());
    static const char* digits = "0123456789abcdef";
    std::string out;
    for (std::size_t i = 0; i < 16; ++i) {
      out += digits[digest[i] >> 4];
      out += digits[digest[i] & 0xF];
    }
    return out;
  }

 private:
  sha256_ctx context_;
};

}  // namespace

namespace {

/// The writer's process id in a temporary's name ".<stem>.tmp-<pid>-<n><ext>"
/// (atomic_file.h), or −1 when the name is no temporary of ours.
long temporary_owner(const std::string& name) {
  const std::size_t mark = name.find(".tmp-");
  if (name.empty() || name[0] != '.' || mark == std::string::npos) return -1;
  std::size_t end = mark + 5;
  long pid = 0;
  while (end < name.size() && std::isdigit(static_cast<unsigned char>(name[end])) && pid < (1L << 40))
    pid = pid * 10 + (name[end++] - '0');
  return end > mark + 5 && end < name.size() && name[end] == '-' ? pid : -1;
}

bool process_runs(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

void sweep_stale_temporaries(const std::string& folder) {
  std::error_code ec;
  const auto now = fs::file_time_type::clock::now();
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const long pid = temporary_owner(name);
    if (pid < 0 || process_runs(pid) || !it->is_regular_file(ec)) continue;
    const auto written = it->last_write_time(ec);
    if (!ec && now - written > std::chrono::minutes(kStaleTemporaryMinutes)) fs::remove(it->path(), ec);
    ec.clear();
  }
}

}  // namespace

struct DescriptorCache::Secret {
  std::mutex lock;
  std::optional<detail::CacheSecret> value;
};

DescriptorCache::DescriptorCache(std::string folder) : folder_(std::move(folder)), secret_(std::make_shared<Secret>()) {
  sweep_stale_temporaries(folder_);
  // An unsound secret is refused here, before any work.
  std::error_code ec;
  if (fs::is_directory(folder_, ec)) secret(false);
}

std::optional<detail::CacheSecret> DescriptorCache::secret(bool make) const {
  const std::lock_guard<std::mutex> guard(secret_->lock);
  if (!secret_->value) secret_->value = make ? detail::make_cache_secret(folder_) : detail::read_cache_secret(folder_);
  return secret_->value;
}

std::string DescriptorCache::entry_path(const std::string& key) const {
  return (fs::path(folder_) / (key + ".isc")).string();
}

std::string DescriptorCache::key(const std::string& mesh_path, std::size_t vertices, const DescriptorOptions& options,
                                 const std::string& intake) {
  // Through the mesh reader's own gate: a folder, a device (/dev/zero), a
  // file over the size limit or with an impossible header is refused here,
  // before any of it is hashed, exactly as without the cache.
  const std::string bytes = read_mesh_bytes(mesh_path);
  KeyHash h;
  // Bump when a change to the pipeline changes descriptors for the same
  // parameters, so old entries are not reused.
  // 2: far meshes resampled and described near the origin (working_origin);
  // 3: shell harmonics instead of the D2 histogram;
  // 4: SHA-256 instead of FNV-1a, whose collisions can be made at will;
  // 5: every mesh resampled in its centred frame (resample.cpp).
  h.add("isc-cache-5");
  h.add(bytes.data(), bytes.size());
  h.add(std::to_string(vertices));
  h.add(to_string(options));
  h.add(intake);
  return h.hex();
}

std::optional<Descriptor> DescriptorCache::load(const std::string& key, std::size_t vertices,
                                                const DescriptorOptions& options,
                                                std::vector<std::string>* repairs) const {
  const std::string path = entry_path(key);
  std::error_code ec;
  // A link in the folder is no entry of ours (it could point at any other
  // entry, or anywhere): removed, like a damaged one.
  if (fs::is_symlink(path, ec)) {
    fs::remove(path, ec);
    return std::nullopt;
  }
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  // Without the folder's secret no entry can be one of ours (read afresh
  // each time while there is none: another process may be making it).
  const std::optional<detail::CacheSecret> key_of_tags = secret(false);
  try {
    if (!key_of_tags) throw IoError("no secret");
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec || size > kMaxEntryBytes || size < kMagicSize + kTagSize) throw IoError("bad size");
    std::vector<char> bytes(static_cast<std::size_t>(size));
    std::ifstream in(path, std::ios::binary);
    if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())) ||
        in.peek() != std::ifstream::traits_type::eof())
      throw IoError("short read");
    const std::size_t body = bytes.size() - kTagSize;
    const auto tag = entry_tag(*key_of_tags, bytes.data(), body);
    if (memeql_sec(tag.data(), bytes.data() + body, kTagSize) == 0) throw IoError("forged or damaged");

    Reader r(bytes.data(), body);
    if (std::memcmp(r.take(kMagicSize), kMagic, kMagicSize) != 0) throw IoError("magic");
    if (r.get<std::uint32_t>() != kByteOrder) throw IoError("byte order");
    if (r.text() != key) throw IoError("another key's entry");
    const auto stored_vertices = r.get<std::uint64_t>();
    const std::string stored_options = r.text();
    r.text();  // source: not needed to use the entry
    const auto rows = r.get<std::int32_t>(), cols = r.get<std::int32_t>();
    if (rows <= 0 || cols <= 0 || static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols) > body)
      throw IoError("shape");
    Descriptor d;
    d.matrix.create(rows, cols, CV_32FC1);
    const std::size_t data_bytes = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) * sizeof(float);
    std::memcpy(d.matrix.data, r.take(data_bytes), data_bytes);
    const auto count = r.get<std::int32_t>();
    if (count < 0 || static_cast<std::uint64_t>(count) > body) throw IoError("samples");
    d.samples.resize(static_cast<std::size_t>(count));
    if (count > 0)
      std::memcpy(d.samples.data(), r.take(d.samples.size() * sizeof(int)), d.samples.size() * sizeof(int));
    d.global.shape_dna = r.floats();
    d.global.harmonics = r.floats();
    const auto notes = r.get<std::uint32_t>();
    if (notes > body) throw IoError("notes");
    std::vector<std::string> stored_repairs;
    for (std::uint32_t k = 0; k < notes; ++k) stored_repairs.push_back(r.text());
    if (!r.done()) throw IoError("trailing bytes");
    // A NaN or infinity is no descriptor describe() makes (its fields are
    // scaled to [0, 1]): treated as damage, like a bad checksum.
    if (!cv::checkRange(d.matrix)) throw IoError("non-finite value");
    if (stored_vertices == vertices && stored_options == to_string(options)) {
      if (repairs != nullptr) *repairs = std::move(stored_repairs);
      return d;
    }
  } catch (const Error&) {
    // Damaged: fall through, remove it and let the caller recompute.
  }
  fs::remove(path, ec);
  return std::nullopt;
}

void DescriptorCache::store(const std::string& key, const DescriptorRecord& record) const {
  const cv::Mat& m = record.descriptor.matrix;
  if (m.type() != CV_32FC1 || m.empty()) throw InvalidInput("descriptor cache: the matrix must be non-empty CV_32FC1");
  std::error_code made, ec;
  fs::create_directories(folder_, made);
  if (!fs::is_directory(folder_, ec))
    throw IoError(folder_ + ": cannot create cache folder" + (made ? " (" + made.message() + ")" : ""));

  static_assert(sizeof(int) == sizeof(std::int32_t), "sample vertices are stored as int32");
  Writer w;
  w.bytes(kMagic, kMagicSize);
  w.put(kByteOrder);
  w.text(key);
  w.put(static_cast<std::uint64_t>(record.vertices));
  w.text(to_string(record.options));
  w.text(record.source);
  w.put(static_cast<std::int32_t>(m.rows));
  w.put(static_cast<std::int32_t>(m.cols));
  for (int r = 0; r < m.rows; ++r) w.bytes(m.ptr<float>(r), sizeof(float) * static_cast<std::size_t>(m.cols));
  w.put(static_cast<std::int32_t>(record.descriptor.samples.size()));
  w.bytes(record.descriptor.samples.data(), record.descriptor.samples.size() * sizeof(int));
  w.floats(record.descriptor.global.shape_dna);
  w.floats(record.descriptor.global.harmonics);
  w.put(static_cast<std::uint32_t>(record.repairs.size()));
  for (const std::string& note : record.repairs) w.text(note);
  const auto tag = entry_tag(*secret(true), w.buffer().data(), w.buffer().size());
  w.bytes(tag.data(), tag.size());
  const std::string path = entry_path(key);
  write_atomically(
      path, [&](std::ostream& out) { out.write(w.buffer().data(), static_cast<std::streamsize>(w.buffer().size())); },
      true);
}

}  // namespace isc
