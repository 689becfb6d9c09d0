#include "isc/mesh_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <ostream>

#include "isc/atomic_file.h"
#include "isc/exceptions.h"
#include "isc/mesh_io_detail.h"

namespace isc {

namespace {

namespace detail = mesh_io_detail;

/// The whole file in memory: the readers then parse without stream overhead
/// and can check header counts against the file size.
std::string read_file(const std::string& path) {
  // O_NONBLOCK: opening a named pipe nobody writes to would otherwise wait
  // forever; without a writer it then reads as empty. Reads block again.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) detail::fail(path, std::string("cannot open file (") + std::strerror(errno) + ")");
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(::fdopen(fd, "rb"), &std::fclose);
  if (!file) {
    ::close(fd);
    detail::fail(path, std::string("cannot open file (") + std::strerror(errno) + ")");
  }
  std::string data;
  struct stat info {};
  if (::fstat(::fileno(file.get()), &info) == 0) {
    if (S_ISDIR(info.st_mode)) detail::fail(path, std::string("cannot read file (") + std::strerror(EISDIR) + ")");
    if (S_ISREG(info.st_mode)) {
      data.resize(static_cast<std::size_t>(info.st_size));
      data.resize(std::fread(data.data(), 1, data.size(), file.get()));
    }
  }
  // Whatever is left: all of a pipe, or a file that grew meanwhile.
  char chunk[1 << 16];
  for (std::size_t got; (got = std::fread(chunk, 1, sizeof chunk, file.get())) > 0;) data.append(chunk, got);
  if (std::ferror(file.get())) detail::fail(path, std::string("cannot read file (") + std::strerror(errno) + ")");
  if (data.empty()) detail::fail(path, "empty file");
  return data;
}

/// Collects output in large blocks: one stream write per megabyte rather
/// than one per number.
class OutBuffer {
 public:
  explicit OutBuffer(std::ostream& out) : out_(out) { buffer_.reserve(kBlock + 256); }

  OutBuffer& text(std::string_view s) {
    buffer_.append(s);
    return spill();
  }
  /// Shortest text that reads back as the same double.
  OutBuffer& number(double v) {
    char tmp[32];
    buffer_.append(tmp, std::to_chars(tmp, tmp + sizeof tmp, v).ptr);
    return spill();
  }
  OutBuffer& number(long long v) {
    char tmp[24];
    buffer_.append(tmp, std::to_chars(tmp, tmp + sizeof tmp, v).ptr);
    return spill();
  }
  /// The low n bytes of `bits`, least significant first.
  OutBuffer& little_endian(std::uint64_t bits, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i, bits >>= 8) buffer_ += static_cast<char>(bits & 0xFF);
    return spill();
  }
  OutBuffer& float64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    return little_endian(bits, 8);
  }
  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }

 private:
  static constexpr std::size_t kBlock = 1 << 20;
  OutBuffer& spill() {
    if (buffer_.size() >= kBlock) flush();
    return *this;
  }

  std::ostream& out_;
  std::string buffer_;
};

void write_ply(std::ostream& stream, const TriMesh& mesh, const VertexColors* colors) {
  OutBuffer out(stream);
  out.text("ply\nformat binary_little_endian 1.0\ncomment written by isc\nelement vertex ")
      .number(static_cast<long long>(mesh.V.rows()))
      .text("\nproperty double x\nproperty double y\nproperty double z\n");
  if (colors) out.text("property uchar red\nproperty uchar green\nproperty uchar blue\n");
  out.text("element face ")
      .number(static_cast<long long>(mesh.F.rows()))
      .text("\nproperty list uchar int vertex_indices\nend_header\n");
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    out.float64(mesh.V(v, 0)).float64(mesh.V(v, 1)).float64(mesh.V(v, 2));
    if (colors)
      for (int c = 0; c < 3; ++c) out.little_endian((*colors)(v, c), 1);
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    out.little_endian(3, 1);
    for (int c = 0; c < 3; ++c) out.little_endian(static_cast<std::uint32_t>(mesh.F(f, c)), 4);
  }
  out.flush();
}

void write_off(std::ostream& stream, const TriMesh& mesh, const VertexColors* colors) {
  OutBuffer out(stream);
  out.text(colors ? "COFF\n" : "OFF\n")
      .number(static_cast<long long>(mesh.V.rows()))
      .text(" ")
      .number(static_cast<long long>(mesh.F.rows()))
      .text(" 0\n");
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    out.number(mesh.V(v, 0)).text(" ").number(mesh.V(v, 1)).text(" ").number(mesh.V(v, 2));
    if (colors)
      for (int c = 0; c < 3; ++c) out.text(" ").number(static_cast<long long>((*colors)(v, c)));
    out.text(colors ? " 255\n" : "\n");
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    out.text("3");
    for (int c = 0; c < 3; ++c) out.text(" ").number(static_cast<long long>(mesh.F(f, c)));
    out.text("\n");
  }
  out.flush();
}

void write_obj(std::ostream& stream, const TriMesh& mesh) {
  OutBuffer out(stream);
  out.text("# written by isc\n");
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    out.text("v ").number(mesh.V(v, 0)).text(" ").number(mesh.V(v, 1)).text(" ").number(mesh.V(v, 2)).text("\n");
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    out.text("f");
    for (int c = 0; c < 3; ++c) out.text(" ").number(static_cast<long long>(mesh.F(f, c)) + 1);
    out.text("\n");
  }
  out.flush();
}

}  // namespace

MeshFormat mesh_format_from_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".stl") return MeshFormat::Stl;
  if (ext.empty()) detail::fail(path, "unknown mesh format: no file extension (expected .off, .ply, .obj or .stl)");
  detail::fail(path, "unknown mesh format " + detail::quote(std::filesystem::path(path).extension().string()) +
                         " (expected .off, .ply, .obj or .stl)");
}

TriMesh read_mesh(const std::string& path) {
  const MeshFormat format = mesh_format_from_path(path);
  const std::string data = read_file(path);
  switch (format) {
    case MeshFormat::Off:
      return detail::read_off(path, data);
    case MeshFormat::Ply:
      return detail::read_ply(path, data);
    case MeshFormat::Obj:
      return detail::read_obj(path, data);
    case MeshFormat::Stl:
      break;
  }
  return detail::read_stl(path, data);
}

void write_mesh(const std::string& path, const TriMesh& mesh, const VertexColors* colors) {
  const MeshFormat format = mesh_format_from_path(path);
  if (format == MeshFormat::Stl) detail::fail(path, "writing STL is not supported (use .ply, .off or .obj)");
  if (colors && colors->rows() != mesh.V.rows())
    throw InvalidInput(path + ": " + std::to_string(colors->rows()) + " vertex colours for " +
                       std::to_string(mesh.V.rows()) + " vertices");
  // A file we could not read back is no use to anyone.
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      if (mesh.F(f, c) < 0 || mesh.F(f, c) >= mesh.V.rows())
        throw InvalidInput(path + ": face " + std::to_string(f) + " has index " + std::to_string(mesh.F(f, c)) +
                           " out of range (" + std::to_string(mesh.V.rows()) + " vertices)");
  switch (format) {
    case MeshFormat::Ply:
      return write_atomically(
          path, [&](std::ostream& out) { write_ply(out, mesh, colors); }, true);
    case MeshFormat::Off:
      return write_atomically(path, [&](std::ostream& out) { write_off(out, mesh, colors); });
    case MeshFormat::Obj:
    case MeshFormat::Stl:
      break;
  }
  write_atomically(path, [&](std::ostream& out) { write_obj(out, mesh); });
}

}  // namespace isc
