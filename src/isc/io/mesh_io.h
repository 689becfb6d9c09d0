#pragma once
// Reading and writing triangle meshes: OFF, PLY, OBJ, STL.

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "isc/core/mesh.h"

namespace isc {

enum class MeshFormat { Off, Ply, Obj, Stl };

/// Per-vertex colours, #V by 3 (red, green, blue), 0..255.
using VertexColors = Eigen::Matrix<unsigned char, Eigen::Dynamic, 3>;

/// The format named by the file's extension (.off .ply .obj .stl, any case).
/// Throws IoError "<path>: unknown mesh format '<ext>' (expected .off, .ply, .obj or .stl)".
MeshFormat mesh_format_from_path(const std::string& path);

/// Reads a mesh file, picking the reader by extension.
///
/// - OFF: "OFF" header (also COFF/NOFF/NCOFF variants, counts on the header
///   line or the next), comments after '#'.
/// - PLY: ascii, binary_little_endian and binary_big_endian; element
///   "vertex" with x, y, z of any scalar type among other properties, element
///   "face" with a list property vertex_indices (or vertex_index); other
///   elements are skipped.
/// - OBJ: "v" and "f" records (f a, a/b, a//c, a/b/c; negative indices count
///   back from the last vertex); other records ignored.
/// - STL: ascii and binary; corners at exactly the same position are merged
///   into one vertex.
///
/// Polygons with more than three corners are triangulated by ear clipping in
/// the polygon's best-fit (Newell) plane. Coordinates are kept as read; NaN or
/// infinite values are not rejected here (mesh_check reports them).
///
/// Throws IoError "<path>: <problem>" on: a missing or unreadable file, a
/// folder or device, a file over kMaxMeshFileBytes, an empty file, a bad or
/// unsupported header (NUL bytes in text are caught in the first 64 KiB,
/// before the rest is read), a truncated body, a malformed
/// number, a face index out of range, a face with fewer than 3 corners, or a
/// count in a header larger than the file can hold (so a lying header cannot
/// make the reader allocate more than the file's size warrants).
TriMesh read_mesh(const std::string& path);

/// The file's bytes as read_mesh reads them, before any parsing: every
/// refusal made before or while reading (the extension, a folder or device,
/// the size limit, a header that cannot be right, an empty file) is made
/// here too, with the same IoError. For what must see the file exactly as
/// the reader will (the descriptor cache's key).
std::string read_mesh_bytes(const std::string& path);

/// The largest mesh file read_mesh takes: 8 GiB, beyond the 10 M vertices
/// isc documents as its maximum in any of the formats.
constexpr std::uint64_t kMaxMeshFileBytes = std::uint64_t{8} << 30;

/// Writes a mesh, picking the format by extension (.ply, .off, .obj).
/// PLY is written as binary_little_endian with float64 coordinates and, when
/// `colors` is given, uchar red/green/blue vertex properties (MeshLab shows
/// them). OFF gets COFF colours; OBJ ignores colours.
/// Coordinates are written so that they read back bit-identical (text
/// formats use the shortest round-trip decimal form).
/// The file is written atomically (see atomic_file.h). Throws IoError naming
/// the path on failure or for .stl and unknown extensions, InvalidInput if
/// colors has a row count other than #V or a face index is out of range.
void write_mesh(const std::string& path, const TriMesh& mesh, const VertexColors* colors = nullptr);

}  // namespace isc
