#include "isc/descriptor/descriptor_io.h"

#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <type_traits>
#include <utility>
#include <vector>

#include "isc/core/atomic_file.h"
#include "isc/core/detail/hash.h"
#include "isc/core/detail/opencv_error.h"
#include "isc/core/exceptions.h"
#include "isc/mesh/resample.h"

namespace isc {

namespace {

template <typename T>
T read_node(const cv::FileNode& node, const std::string& path, const char* name) {
  if (node.empty() || node.isNone()) throw IoError(path + ": missing entry '" + std::string(name) + "'");
  T value{};
  node >> value;
  return value;
}

std::vector<double> read_doubles(const cv::FileNode& node, const std::string& path, const char* name) {
  if (!node.isSeq()) throw IoError(path + ": missing list '" + std::string(name) + "'");
  std::vector<double> values;
  for (const auto& item : node) {
    if (!item.isReal() && !item.isInt()) throw IoError(path + ": '" + name + "' holds a non-number");
    values.push_back(static_cast<double>(item));
  }
  return values;
}

/// Checksum of what a descriptor file carries besides its parameters.
std::string descriptor_checksum(const DescriptorRecord& r) {
  Fnv1a64 h;
  h.add(to_string(r.options));
  h.add(std::to_string(r.vertices));
  h.add(r.source);
  const auto& samples = r.descriptor.samples;
  h.add(samples.data(), samples.size() * sizeof(int));
  const cv::Mat& m = r.descriptor.matrix;
  h.add(std::to_string(m.rows) + "x" + std::to_string(m.cols) + ":" + std::to_string(m.type()));
  if (m.type() == CV_32FC1)
    for (int row = 0; row < m.rows; ++row) h.add(m.ptr<float>(row), sizeof(float) * static_cast<std::size_t>(m.cols));
  return h.hex();
}

}  // namespace

cv::Mat read_matrix(const cv::FileNode& node, const std::string& path, const std::string& what) {
  if (node.empty() || node.isNone()) return {};
  const auto bad = [&](const std::string& why) { return IoError(path + ": " + what + " " + why); };
  if (!node.isMap()) throw bad("is not a matrix");
  const cv::FileNode rows = node["rows"], cols = node["cols"], dt = node["dt"], data = node["data"];
  if (!rows.isInt() || !cols.isInt() || !dt.isString() || !data.isSeq()) throw bad("lacks rows, cols, dt or data");
  const long long r = static_cast<int>(rows), c = static_cast<int>(cols);
  const std::string type = dt.string();
  const long long channels = !type.empty() && type[0] >= '1' && type[0] <= '9' ? type[0] - '0' : 1;
  if (r < 0 || c < 0) throw bad("has a negative size");
  if (r * c * channels != static_cast<long long>(data.size()))
    throw bad("claims " + std::to_string(r) + " x " + std::to_string(c) + " values but holds " +
              std::to_string(data.size()) + " (truncated or damaged)");
  cv::Mat m;
  node >> m;
  return m;
}

void check_vertices(const std::string& path, std::size_t vertices, const DescriptorOptions& options) {
  if (vertices != 0 && (vertices < 4 || vertices > kMaxResampleVertices))
    throw IoError(path + ": 'vertices' is " + std::to_string(vertices) + ", not 0 or between 4 and " +
                  std::to_string(kMaxResampleVertices));
  if (vertices != 0 && static_cast<std::size_t>(options.samples) > vertices)
    throw IoError(path + ": " + std::to_string(options.samples) + " samples on meshes of " + std::to_string(vertices) +
                  " vertices");
}

namespace {

// A parameter's nodes (DescriptorParameter::key): numbers as numbers, a flag
// as 0 or 1, an enum by its name, the HKS times as preset, count and list,
// the signatures as their names joined by '+'.
void write_value(cv::FileStorage& fs, const std::string& key, int value) { fs << key << value; }
void write_value(cv::FileStorage& fs, const std::string& key, bool value) { fs << key << static_cast<int>(value); }
void write_value(cv::FileStorage& fs, const std::string& key, const std::vector<double>& values) {
  fs << key << values;
}
void write_value(cv::FileStorage& fs, const std::string& key, const HksOptions& hks) {
  fs << key + "_preset" << to_string(hks.preset);
  fs << key + "_count" << hks.count;
  fs << key + "_times" << hks.times;
}
void write_value(cv::FileStorage& fs, const std::string& key, const std::vector<SignatureKind>& kinds) {
  fs << key << parameter_text(kinds);
}
template <typename E, typename = std::enable_if_t<has_enum_table<E>>>
void write_value(cv::FileStorage& fs, const std::string& key, E value) {
  fs << key << to_string(value);
}

void read_value(const cv::FileNode& root, const std::string& key, const std::string& path, int& value) {
  value = read_node<int>(root[key], path, key.c_str());
}
void read_value(const cv::FileNode& root, const std::string& key, const std::string& path, bool& value) {
  value = read_node<int>(root[key], path, key.c_str()) != 0;
}
void read_value(const cv::FileNode& root, const std::string& key, const std::string& path,
                std::vector<double>& values) {
  values = read_doubles(root[key], path, key.c_str());
}
void read_value(const cv::FileNode& root, const std::string& key, const std::string& path, HksOptions& hks) {
  const std::string preset = key + "_preset", count = key + "_count", times = key + "_times";
  hks.preset = from_string<HksPreset>(read_node<std::string>(root[preset], path, preset.c_str()));
  hks.count = read_node<int>(root[count], path, count.c_str());
  if (hks.preset == HksPreset::Explicit) hks.times = read_doubles(root[times], path, times.c_str());
}
void read_value(const cv::FileNode& root, const std::string& key, const std::string& path,
                std::vector<SignatureKind>& kinds) {
  kinds = signatures_from_string(read_node<std::string>(root[key], path, key.c_str()));
}
template <typename E, typename = std::enable_if_t<has_enum_table<E>>>
void read_value(const cv::FileNode& root, const std::string& key, const std::string& path, E& value) {
  value = from_string<E>(read_node<std::string>(root[key], path, key.c_str()));
}

}  // namespace

void write_descriptor_options(cv::FileStorage& fs, const DescriptorOptions& o) {
  for_each_parameter([&](const auto& p) {
    if (!p.optional_node || p.applies == nullptr || p.applies(o)) write_value(fs, p.key, o.*p.member);
  });
}

DescriptorOptions read_descriptor_options(const cv::FileNode& root, const std::string& path) {
  DescriptorOptions o;
  try {
    for_each_parameter([&](const auto& p) {
      const cv::FileNode node = root[p.key];
      if (!p.optional_node || !(node.empty() || node.isNone())) read_value(root, p.key, path, o.*p.member);
    });
    o.validate();
  } catch (const InvalidInput& e) {
    throw IoError(path + ": malformed parameters (" + e.what() + ")");
  }
  return o;
}

namespace {

bool ends_with(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

/// `text` as one gzip member: zlib's deflate at level 3 with a gzip header,
/// the stream OpenCV's FileStorage makes (gzopen "wb3"), byte for byte.
std::string gzip(const std::string& text, const std::string& path) {
  z_stream z{};
  if (deflateInit2(&z, 3, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw IoError(path + ": cannot start gzip compression");
  std::string out(deflateBound(&z, static_cast<uLong>(text.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (status != Z_STREAM_END) throw IoError(path + ": gzip compression failed");
  return out;
}

}  // namespace

void write_storage(const std::string& path, const std::string& what,
                   const std::function<void(cv::FileStorage&)>& fill) {
  std::string text;
  try {
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    fill(fs);
    text = fs.releaseAndGetString();
  } catch (const cv::Exception& e) {
    throw IoError(path + ": cannot write " + what + " (" + detail::opencv_error_text(e) + ")");
  }
  const std::string bytes = ends_with(path, ".gz") ? gzip(text, path) : std::move(text);
  write_atomically(
      path, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); },
      /*binary=*/true);
}

void write_descriptor(const std::string& path, const DescriptorRecord& record) {
  write_storage(path, "descriptor", [&](cv::FileStorage& fs) {
    fs << "format"
       << "isc-descriptor-1";
    fs << "source" << record.source;
    fs << "vertices" << static_cast<int>(record.vertices);
    write_descriptor_options(fs, record.options);
    fs << "samples" << record.descriptor.samples;
    fs << "descriptor" << record.descriptor.matrix;
    fs << "checksum" << descriptor_checksum(record);
  });
}

namespace {

/// Bounds the nesting and line length of YAML text fed to it in chunks.
/// OpenCV's parser
/// recurses once per level of nesting, so text nested some ten thousand deep
/// overflows the stack (a crash, not an exception). It also takes seconds
/// over one line of hundreds of megabytes (a gzip bomb of blanks under the
/// size limit), which kMaxStorageLine refuses after the first MiB. Counted, outside quoted
/// strings: flow depth ('[' and '{' not yet closed) and, outside brackets,
/// the indentation of each line, leading "- " of one-line sequences
/// included. Quotes open a string only where a token starts, as in YAML; the
/// parser reads line by line, so a string ends at a newline at the latest.
/// Comments are not recognised (isc writes none): brackets in one count,
/// which can only refuse more, never less.
class NestingScan {
 public:
  /// Scans n more bytes; false (and problem() says why) once a limit is passed.
  bool feed(const char* p, std::size_t n) {
    for (const char* end = p + n; p != end; ++p) {
      const char c = *p;
      if (c == '\n') {
        line_ = 0;
        quote_ = 0;
        escape_ = false;
        leading_ = flow_ == 0;
        column_ = 0;
        prev_ = c;
        continue;
      }
      if (++line_ > kMaxStorageLine) {
        problem_ = "a line longer than " + std::to_string(kMaxStorageLine) + " bytes";
        return false;
      }
      if (quote_ != 0) {
        if (escape_)
          escape_ = false;
        else if (quote_ == '"' && c == '\\')
          escape_ = true;
        else if (c == quote_)
          quote_ = 0;
        prev_ = c;
        continue;
      }
      if (leading_) {
        if (c == ' ' || c == '\t' || c == '\r') {  // a line of blanks nests nothing
          ++column_;
          prev_ = c;
          continue;
        }
        if (column_ > kMaxStorageIndent) {  // at the first dash or content
          problem_ = "indented more than " + std::to_string(kMaxStorageIndent) + " columns deep";
          return false;
        }
        if (c == '-') {  // "- - x": a sequence in a sequence, one column further each
          ++column_;
          prev_ = ' ';  // a token starts after it, as after a space
          continue;
        }
        leading_ = false;
      }
      if ((c == '"' || c == '\'') && token_start(prev_)) {
        quote_ = c;
      } else if (c == '[' || c == '{') {
        if (++flow_ > kMaxStorageNesting) {
          problem_ = "nested more than " + std::to_string(kMaxStorageNesting) + " deep";
          return false;
        }
      } else if ((c == ']' || c == '}') && flow_ > 0) {
        --flow_;
      }
      prev_ = c;
    }
    return true;
  }
  const std::string& problem() const { return problem_; }

 private:
  static bool token_start(char prev) {
    // After a closing quote too: '' inside a single-quoted string is a quote.
    return prev == ' ' || prev == '\t' || prev == '\r' || prev == '\n' || prev == '[' || prev == '{' || prev == ',' ||
           prev == ':' || prev == '"' || prev == '\'';
  }
  std::uint64_t flow_ = 0, column_ = 0, line_ = 0;
  bool leading_ = true, escape_ = false;
  char quote_ = 0, prev_ = '\n';
  std::string problem_;
};

}  // namespace

// The prefix check comes first because OpenCV's parser can loop forever on
// some mangled headers (found by fuzzing). The size limit, kMaxStorageBytes,
// is not lower for real banks: a member costs about 126 KB of text (the
// shipped 20-class bank: 240 members, 30 MB), 248 KB with --points 50 (the
// 3-class bank: 36 members, 8.9 MB), so 2 000 meshes in mode all with
// --points 50 make some 500 MB.
void check_storage(const std::string& path, const std::string& prefix, const std::string& what, std::uint64_t limit) {
  const bool gz = path.size() >= 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
  std::string head(prefix.size(), '\0');
  NestingScan scan;
  const auto too_deep = [&] { return IoError(path + ": not " + what + " (" + scan.problem() + ")"); };
  std::vector<char> buffer(std::size_t{1} << 18);
  if (!gz) {  // read as it is, like FileStorage does (gzopen would inflate a gzip stream by any name)
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path + ": cannot open file");
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    if (in.gcount() != static_cast<std::streamsize>(prefix.size()) || head != prefix)
      throw IoError(path + ": not " + what);
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > limit)
      throw IoError(path + ": holds " + std::to_string(size) + " bytes, more than the " + std::to_string(limit) +
                    " an isc file may hold");
    std::uint64_t total = prefix.size();
    while (in) {
      in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      const auto n = static_cast<std::size_t>(in.gcount());
      total += n;
      if (total > limit)  // grew since file_size, or not a regular file
        throw IoError(path + ": holds more than the " + std::to_string(limit) + " bytes an isc file may hold");
      if (!scan.feed(buffer.data(), n)) throw too_deep();
    }
    return;
  }
  gzFile in = gzopen(path.c_str(), "rb");
  if (in == nullptr) throw IoError(path + ": cannot open file");
  gzbuffer(in, 1 << 17);
  const int got = gzread(in, head.data(), static_cast<unsigned>(head.size()));
  if (got != static_cast<int>(prefix.size()) || head != prefix) {
    gzclose(in);
    throw IoError(path + ": not " + what);
  }
  std::uint64_t total = prefix.size();
  int n = 0;
  while ((n = gzread(in, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0) {
    total += static_cast<std::uint64_t>(n);
    if (total > limit) {
      gzclose(in);
      throw IoError(path + ": decompresses to more than the " + std::to_string(limit) + " bytes an isc file may hold");
    }
    if (!scan.feed(buffer.data(), static_cast<std::size_t>(n))) {
      gzclose(in);
      throw too_deep();
    }
  }
  gzclose(in);
}

void check_storage_text(const std::string& text, const std::string& path, const std::string& prefix,
                        const std::string& what, std::uint64_t limit) {
  if (text.compare(0, prefix.size(), prefix) != 0) throw IoError(path + ": not " + what);
  if (text.size() > limit)
    throw IoError(path + ": holds " + std::to_string(text.size()) + " bytes of text, more than the " +
                  std::to_string(limit) + " an isc file may hold");
  NestingScan scan;
  if (!scan.feed(text.data(), text.size())) throw IoError(path + ": not " + what + " (" + scan.problem() + ")");
}

DescriptorRecord read_descriptor(const std::string& path) {
  DescriptorRecord r;
  std::string checksum;
  // Checked first: OpenCV logs its own line on stderr for a file it cannot open.
  if (!std::ifstream(path)) throw IoError(path + ": cannot open descriptor file");
  check_storage(path, "%YAML:1.0\n---\nformat: isc-descriptor-1\n", "an isc descriptor file");
  detail::with_storage_errors(path, "descriptor file", [&] {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) throw IoError(path + ": cannot open descriptor file");
    if (read_node<std::string>(fs["format"], path, "format") != "isc-descriptor-1")
      throw IoError(path + ": not an isc descriptor file");
    r.source = read_node<std::string>(fs["source"], path, "source");
    r.vertices = static_cast<std::size_t>(read_node<int>(fs["vertices"], path, "vertices"));
    r.options = read_descriptor_options(fs.root(), path);
    fs["samples"] >> r.descriptor.samples;
    r.descriptor.matrix = read_matrix(fs["descriptor"], path, "descriptor matrix");
    const cv::FileNode sum = fs["checksum"];
    if (!sum.isString()) throw IoError(path + ": missing 'checksum' (truncated or an old format)");
    checksum = sum.string();
  });
  check_vertices(path, r.vertices, r.options);
  const cv::Mat& m = r.descriptor.matrix;
  if (m.empty() || m.type() != CV_32FC1 || m.rows != r.options.rows() || m.cols != r.options.columns())
    throw IoError(path + ": descriptor matrix is missing, not float or not the " + std::to_string(r.options.rows()) +
                  " x " + std::to_string(r.options.columns()) + " its options make");
  if (!cv::checkRange(m)) throw IoError(path + ": descriptor matrix holds a non-finite value");
  if (r.descriptor.samples.size() != static_cast<std::size_t>(r.options.samples))
    throw IoError(path + ": descriptor file has " + std::to_string(r.descriptor.samples.size()) +
                  " sample vertices for " + std::to_string(r.options.samples) + " samples");
  if (checksum != descriptor_checksum(r))
    throw IoError(path + ": checksum mismatch (the file was modified or damaged)");
  return r;
}

}  // namespace isc
