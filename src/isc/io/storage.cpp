#include "isc/io/storage.h"

#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "isc/core/atomic_file.h"
#include "isc/core/detail/opencv_error.h"
#include "isc/core/exceptions.h"

namespace isc {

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

void check_readable(const std::string& path, const std::string& what) {
  if (!std::ifstream(path)) throw IoError(path + ": cannot open " + what);
}

void read_storage(const std::string& path, const std::string& what, const std::string* text,
                  const std::function<void(cv::FileStorage&)>& read) {
  cv::FileStorage fs =
      text != nullptr
          ? cv::FileStorage(*text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML)
          : cv::FileStorage(path, cv::FileStorage::READ);
  if (!fs.isOpened()) throw IoError(path + ": cannot open " + what);
  read(fs);
}

bool gz_name(const std::string& path) { return path.size() >= 3 && path.compare(path.size() - 3, 3, ".gz") == 0; }

std::string inflate_gzip_file(const std::string& path) {
  const auto pass = [&](std::string* into) {
    gzFile in = gzopen(path.c_str(), "rb");
    if (in == nullptr) throw IoError(path + ": cannot open bank file");
    gzbuffer(in, 1 << 17);
    std::vector<char> chunk(std::size_t{1} << 18);
    std::uint64_t total = 0;
    int n = 0;
    while ((n = gzread(in, chunk.data(), static_cast<unsigned>(chunk.size()))) > 0) {
      total += static_cast<std::uint64_t>(n);
      if (total > kMaxStorageBytes) {
        gzclose(in);
        throw IoError(path + ": decompresses to more than the " + std::to_string(kMaxStorageBytes) +
                      " bytes an isc file may hold");
      }
      if (into != nullptr) into->append(chunk.data(), static_cast<std::size_t>(n));
    }
    // A stream cut short reads as far as it goes, then as the end (status
    // Z_BUF_ERROR, "unexpected end of file"), not as an error of gzread.
    int status = Z_OK;
    std::string why = gzerror(in, &status);
    if (why.rfind(path + ": ", 0) == 0) why.erase(0, path.size() + 2);  // zlib names the file itself
    gzclose(in);
    if (n < 0 || status != Z_OK) throw IoError(path + ": damaged or truncated gzip stream (" + why + ")");
    return total;
  };
  std::string text;
  text.reserve(static_cast<std::size_t>(pass(nullptr)));
  pass(&text);
  return text;
}

}  // namespace isc
