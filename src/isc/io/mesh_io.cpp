#include "isc/io/mesh_io.h"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <ostream>

#include "isc/core/atomic_file.h"
#include "isc/core/exceptions.h"
#include "isc/core/input_file.h"
#include "isc/io/detail/mesh_io_detail.h"

namespace isc {

namespace {

namespace detail = mesh_io_detail;

/// Refuses, from the first bytes, a file that cannot be of its format, before
/// a huge one is read whole: NUL bytes in text (OFF, OBJ, a PLY header), a
/// binary STL with no triangles or fewer bytes than its count needs.
void check_head(const std::string& path, MeshFormat format, std::string_view head, std::uint64_t size) {
  switch (format) {
    case MeshFormat::Off:
    case MeshFormat::Obj:
      return detail::reject_nul(path, head);
    case MeshFormat::Ply: {
      if (head.substr(0, 4) != "ply\n" && head.substr(0, 5) != "ply\r\n")  // as the reader says it
        detail::fail(path, "not a PLY file (it does not start with a 'ply' line)");
      const auto end = head.find("end_header");
      return detail::reject_nul(path, head.substr(0, end));
    }
    case MeshFormat::Stl:
      break;
  }
  // Ascii STL never holds NUL bytes; what does is binary, its size fixed by
  // the triangle count (the reader's own checks, made early).
  if (head.size() < 84 || head.find('\0') == std::string_view::npos || size == 0) return;
  std::uint32_t triangles = 0;
  for (int i = 3; i >= 0; --i)
    triangles = (triangles << 8) | static_cast<unsigned char>(head[80 + static_cast<std::size_t>(i)]);
  if (triangles == 0) detail::fail(path, "no faces (binary STL with 0 triangles)");
  const std::uint64_t whole = (size - 84) / 50;
  if (triangles > whole)
    detail::fail(path, "truncated: expected " + detail::count_of(triangles, "triangle", "triangles") +
                           ", file ends after " + std::to_string(whole));
}

/// The whole file in memory: the readers then parse without stream overhead
/// and can check header counts against the file size.
std::string read_file(const std::string& path, MeshFormat format) {
  std::string data = read_input_file(path, kMaxMeshFileBytes, [&](std::string_view head, std::uint64_t size) {
    check_head(path, format, head, size);
  });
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

std::string read_mesh_bytes(const std::string& path) { return read_file(path, mesh_format_from_path(path)); }

TriMesh read_mesh(const std::string& path) {
  const MeshFormat format = mesh_format_from_path(path);
  const std::string data = read_file(path, format);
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
