#include "isc/classify/detail/bank_binary.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "isc/core/detail/binary_buffer.h"
#include "isc/core/detail/hash.h"
#include "isc/core/detail/opencv_error.h"
#include "isc/core/exceptions.h"
#include "isc/io/storage.h"

namespace isc::detail {

namespace {

constexpr std::uint32_t kByteOrder = 0x01020304u;
constexpr char kHeaderPrefix[] = "%YAML:1.0\n---\nformat: isc-bank-b3\n";
/// The header holds parameters and class names only.
constexpr std::uint64_t kMaxHeaderBytes = std::uint64_t{1} << 20;

void put_matrix(Writer& w, const cv::Mat& m) {
  w.put(static_cast<std::int32_t>(m.rows));
  w.put(static_cast<std::int32_t>(m.cols));
  std::vector<int> stored;  // columns whose values are written
  for (int c = 0; c < m.cols; ++c) {
    std::int32_t same = -1;
    for (int s : stored) {
      bool equal = true;
      for (int r = 0; r < m.rows && equal; ++r) equal = std::memcmp(&m.at<float>(r, c), &m.at<float>(r, s), 4) == 0;
      if (equal) {
        same = s;
        break;
      }
    }
    w.put(same);
    if (same < 0) stored.push_back(c);
  }
  const std::size_t n = stored.size() * static_cast<std::size_t>(m.rows);
  std::vector<char> planes(4 * n);
  std::size_t k = 0;
  for (int c : stored)
    for (int r = 0; r < m.rows; ++r, ++k) {
      char bytes[4];
      std::memcpy(bytes, &m.at<float>(r, c), 4);
      for (int b = 0; b < 4; ++b) planes[static_cast<std::size_t>(b) * n + k] = bytes[b];
    }
  w.bytes(planes.data(), planes.size());
}

/// `budget`: bytes the matrices may still take once expanded. Repeated
/// columns cost 4 bytes each in the file, so a small forged file could ask
/// for a huge matrix; isc's own banks expand to some 1.5 times their
/// payload (at most 40 times, for a bank of all-zero columns).
cv::Mat get_matrix(Reader& r, std::size_t payload, std::uint64_t& budget) {
  const auto rows = r.get<std::int32_t>(), cols = r.get<std::int32_t>();
  // Each column costs at least its 4-byte reference, each stored value 4
  // bytes: a shape the payload cannot hold is refused before allocating.
  if (rows <= 0 || cols <= 0 || static_cast<std::uint64_t>(cols) * 4 > payload ||
      static_cast<std::uint64_t>(rows) * 4 > payload)
    throw IoError("a matrix of " + std::to_string(rows) + " x " + std::to_string(cols));
  const std::uint64_t expanded = static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols) * 4;
  if (expanded > budget)
    throw IoError("a matrix of " + std::to_string(rows) + " x " + std::to_string(cols) +
                  " expands beyond what the file's size allows");
  budget -= expanded;
  std::vector<std::int32_t> same(static_cast<std::size_t>(cols));
  std::vector<int> stored;
  for (int c = 0; c < cols; ++c) {
    same[static_cast<std::size_t>(c)] = r.get<std::int32_t>();
    const std::int32_t s = same[static_cast<std::size_t>(c)];
    if (s < -1 || s >= c || (s >= 0 && same[static_cast<std::size_t>(s)] != -1))
      throw IoError("a matrix column refers to column " + std::to_string(s));
    if (s < 0) stored.push_back(c);
  }
  const std::size_t n = stored.size() * static_cast<std::size_t>(rows);
  if (n > payload / 4) throw IoError("a matrix larger than the file");
  const char* planes = r.take(4 * n);
  cv::Mat m(rows, cols, CV_32FC1);
  std::size_t k = 0;
  for (int c : stored)
    for (int row = 0; row < rows; ++row, ++k) {
      char bytes[4];
      for (std::size_t b = 0; b < 4; ++b) bytes[b] = planes[b * n + k];
      std::memcpy(&m.at<float>(row, c), bytes, 4);
    }
  for (int c = 0; c < cols; ++c)
    if (const int s = same[static_cast<std::size_t>(c)]; s >= 0) m.col(s).copyTo(m.col(c));
  return m;
}

std::string header_text(const TemplateBank& bank) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs << "format"
     << "isc-bank-b3";
  write_bank_header(fs, bank);
  write_bank_settings(fs, bank.settings);
  return fs.releaseAndGetString();
}

void read_header(const std::string& text, const std::string& path, TemplateBank& bank) {
  check_storage_text(text, path, kHeaderPrefix, "an isc template bank (its header)", kMaxHeaderBytes);
  with_storage_errors(path, "bank header", [&] {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw IoError(path + ": the bank's header does not parse");
    read_bank_header(fs.root(), path, bank);
    read_bank_settings(fs.root(), path, bank.settings);
  });
}

/// zlib's deflate codes at best 258 repeated bytes in 2 bits: a stream
/// inflates to at most 1032 times its size (zlib's FAQ, "the limit is
/// 1032:1"). A payload size beyond that is a lie, refused before anything of
/// its size is allocated.
constexpr std::uint64_t kZlibMaxRatio = 1032;

/// Inflates the zlib stream `packed` (all of it, nothing after) into exactly
/// `size` bytes, into a buffer that grows (doubling) as the stream delivers,
/// never past `size`: a header's claim costs memory only as the stream makes
/// it good. Throws IoError "<path>: damaged or truncated bank file (...)".
std::string inflate_payload(const char* packed, std::size_t packed_size, std::uint64_t size, const std::string& path) {
  const auto damaged = [&](const std::string& why) {
    return IoError(path + ": damaged or truncated bank file (its compressed data " + why + ")");
  };
  z_stream z{};
  if (inflateInit(&z) != Z_OK) throw IoError(path + ": zlib could not start inflating the bank");
  struct End {
    z_stream& z;
    ~End() { inflateEnd(&z); }
  } end{z};
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed));
  z.avail_in = static_cast<uInt>(packed_size);
  const std::uint64_t first = std::max<std::uint64_t>(std::uint64_t{1} << 20, 4 * std::uint64_t{packed_size});
  std::string payload(static_cast<std::size_t>(std::min(size, first)), '\0');
  char past = 0;  // where a stream longer than `size` writes its next byte
  for (;;) {
    const auto done = static_cast<std::size_t>(z.total_out);
    if (done == payload.size() && done < size)
      payload.resize(static_cast<std::size_t>(std::min<std::uint64_t>(size, 2 * std::uint64_t{done})));
    const bool full = done == payload.size();
    z.next_out = reinterpret_cast<Bytef*>(full ? &past : payload.data() + done);
    z.avail_out = full ? 1u : static_cast<uInt>(std::min<std::size_t>(payload.size() - done, std::size_t{1} << 30));
    const int status = inflate(&z, Z_NO_FLUSH);
    if (z.total_out > size) throw damaged("has another size");
    if (status == Z_STREAM_END) break;
    // No progress with room to write: the input ran out before the stream's end.
    if (status == Z_BUF_ERROR) throw damaged("ends early");
    if (status != Z_OK) throw damaged(z.msg != nullptr ? std::string(z.msg) : std::string(zError(status)));
  }
  if (z.total_out != size) throw damaged("has another size");
  if (z.avail_in != 0) throw damaged("is followed by other bytes");
  return payload;
}

std::string payload_of(const TemplateBank& bank) {
  Writer w;
  w.text(header_text(bank));
  auto put_list = [&w](const std::vector<Template>& list, bool with_global) {
    w.put(static_cast<std::uint32_t>(list.size()));
    for (const auto& t : list) {
      w.put(static_cast<std::int32_t>(t.label));
      w.text(t.source);
      put_matrix(w, t.matrix);
      if (with_global) {
        w.floats(t.global.shape_dna);
        w.floats(t.global.harmonics);
      }
    }
  };
  put_list(bank.templates, false);
  put_list(bank.point_sets, true);
  w.put(static_cast<std::uint8_t>(bank.has_global()));
  if (bank.has_global()) {
    for (const auto& s : bank.scales) w.bytes(s.data(), sizeof(double) * s.size());
    w.put(bank.unknown_above);
  }
  return std::string(w.buffer().begin(), w.buffer().end());
}

}  // namespace

TemplateBank parse_binary_bank_payload(const char* data, std::size_t size, const std::string& path) {
  TemplateBank bank;
  std::uint64_t budget = std::min<std::uint64_t>(kMaxStorageBytes, 64 * static_cast<std::uint64_t>(size) + (1u << 20));
  try {
    Reader r(data, size);
    read_header(r.text(), path, bank);
    auto get_list = [&](std::vector<Template>& into, bool with_global, const char* what) {
      const auto count = r.get<std::uint32_t>();
      if (count > size / 16) throw IoError(std::string("more ") + what + " than the file holds");
      for (std::uint32_t i = 0; i < count; ++i) {
        Template t;
        t.label = r.get<std::int32_t>();
        t.source = r.text();
        t.matrix = get_matrix(r, size, budget);
        if (with_global) {
          t.global.shape_dna = r.floats();
          t.global.harmonics = r.floats();
        }
        into.push_back(std::move(t));
      }
    };
    get_list(bank.templates, false, "templates");
    if (bank.templates.empty()) throw IoError("no templates");
    get_list(bank.point_sets, true, "point sets");
    if ((bank.settings.points > 0) != !bank.point_sets.empty()) throw IoError("'points' without point sets");
    const auto has_scales = r.get<std::uint8_t>();
    if (has_scales > 1) throw IoError("a bad scales flag");
    if (has_scales == 1) {
      for (std::size_t t = 0; t < bank.point_sets.size(); ++t) {
        ChannelDistances row{};
        for (double& v : row) {
          v = r.get<double>();
          if (!std::isfinite(v) || v < 0) throw IoError("'scales' holds a negative or non-finite value");
        }
        bank.scales.push_back(row);
      }
      bank.unknown_above = r.get<double>();
      if (!(bank.unknown_above >= 0.0)) throw IoError("'unknown_above' is negative or not a number");
    }
    if (!r.done()) throw IoError("trailing bytes");
  } catch (const Error& e) {
    const std::string what = e.what();
    // The header's errors already name the file.
    if (what.compare(0, path.size() + 1, path + ":") == 0) throw;
    throw IoError(path + ": malformed bank file (" + what + ")");
  }
  return bank;
}

std::string encode_binary_bank(const TemplateBank& bank) {
  const std::string payload = payload_of(bank);
  uLongf packed_size = compressBound(static_cast<uLong>(payload.size()));
  std::string packed(packed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size, reinterpret_cast<const Bytef*>(payload.data()),
                static_cast<uLong>(payload.size()), Z_BEST_COMPRESSION) != Z_OK)
    throw IoError("bank: zlib could not compress the bank");
  packed.resize(packed_size);
  Writer w;
  w.bytes(kBinaryBankMagic, kBinaryBankMagicSize);
  w.put(kByteOrder);
  w.put(static_cast<std::uint64_t>(payload.size()));
  w.put(Fnv1a64().add(payload.data(), payload.size()).value());
  w.bytes(packed.data(), packed.size());
  return std::string(w.buffer().begin(), w.buffer().end());
}

TemplateBank decode_binary_bank(const std::string& bytes, const std::string& path) {
  constexpr std::size_t head = kBinaryBankMagicSize + 4 + 8 + 8;
  if (bytes.size() < head || std::memcmp(bytes.data(), kBinaryBankMagic, kBinaryBankMagicSize) != 0)
    throw IoError(path + ": not an isc template bank (truncated?)");
  std::uint32_t order = 0;
  std::uint64_t size = 0, checksum = 0;
  std::memcpy(&order, bytes.data() + kBinaryBankMagicSize, 4);
  std::memcpy(&size, bytes.data() + kBinaryBankMagicSize + 4, 8);
  std::memcpy(&checksum, bytes.data() + kBinaryBankMagicSize + 12, 8);
  if (order != kByteOrder) throw IoError(path + ": a bank written on a machine of the other byte order");
  if (size > kMaxStorageBytes)
    throw IoError(path + ": decompresses to " + std::to_string(size) + " bytes, more than the " +
                  std::to_string(kMaxStorageBytes) + " an isc file may hold");
  const std::uint64_t packed = bytes.size() - head;
  if (size > kZlibMaxRatio * packed)
    throw IoError(path + ": damaged or truncated bank file (its header says the payload inflates to " +
                  std::to_string(size) + " bytes, more than its " + std::to_string(packed) +
                  " compressed bytes can hold)");
  const std::string payload = inflate_payload(bytes.data() + head, static_cast<std::size_t>(packed), size, path);
  if (Fnv1a64().add(payload.data(), payload.size()).value() != checksum)
    throw IoError(path + ": checksum mismatch (the file was modified or damaged)");
  return parse_binary_bank_payload(payload.data(), payload.size(), path);
}

}  // namespace isc::detail
