#include "isc/io/mesh_io.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "isc/core/exceptions.h"
#include "support/shapes.h"

namespace fs = std::filesystem;

namespace isc {
namespace {

// ---------------------------------------------------------------------------
// Helpers

std::string tmp_path(const std::string& name) { return std::string(ISC_TEST_TMP_DIR) + "/mesh_io_" + name; }

/// Writes `content` (any bytes) to a scratch file and returns its path.
std::string write_file(const std::string& name, const std::string& content) {
  const std::string path = tmp_path(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  EXPECT_TRUE(out.good()) << path;
  return path;
}

/// A string literal with embedded NUL bytes, whole.
template <std::size_t N>
std::string literal(const char (&s)[N]) {
  return std::string(s, N - 1);
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Reads `path` expecting an IoError whose one-line message starts with the
/// path and contains `expected`; returns the message.
std::string expect_read_error(const std::string& path, const std::string& expected) {
  try {
    const TriMesh mesh = read_mesh(path);
    ADD_FAILURE() << path << ": read " << mesh.num_vertices() << " vertices, expected an error containing '" << expected
                  << "'";
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << "message does not start with the path: " << what;
    EXPECT_NE(what.find(expected), std::string::npos) << "message: " << what << "\nexpected: " << expected;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "message is not one line: " << what;
    return what;
  }
  return {};
}

std::string error_for(const std::string& name, const std::string& content, const std::string& expected) {
  return expect_read_error(write_file(name, content), expected);
}

/// Little- or big-endian bytes for hand-made binary PLY and STL files.
class Bytes {
 public:
  explicit Bytes(bool big_endian = false) : big_(big_endian) {}
  template <class T>
  Bytes& put(T value) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    const bool host_big = [] {
      const std::uint16_t one = 1;
      unsigned char first;
      std::memcpy(&first, &one, 1);
      return first == 0;
    }();
    if (host_big != big_) std::reverse(raw, raw + sizeof(T));
    data_.append(reinterpret_cast<const char*>(raw), sizeof(T));
    return *this;
  }
  Bytes& text(const std::string& s) {
    data_ += s;
    return *this;
  }
  const std::string& str() const { return data_; }

 private:
  bool big_;
  std::string data_;
};

void expect_same_mesh(const TriMesh& a, const TriMesh& b) {
  ASSERT_EQ(a.V.rows(), b.V.rows());
  ASSERT_EQ(a.F.rows(), b.F.rows());
  EXPECT_TRUE(a.F == b.F);
  for (Eigen::Index i = 0; i < a.V.rows(); ++i)
    for (int c = 0; c < 3; ++c) {
      if (std::isnan(a.V(i, c))) {
        EXPECT_TRUE(std::isnan(b.V(i, c))) << "vertex " << i;
      } else {
        EXPECT_EQ(a.V(i, c), b.V(i, c)) << "vertex " << i << " coordinate " << c;
      }
    }
}

Eigen::Vector3d vertex(const TriMesh& m, int v) { return m.V.row(v).transpose(); }

Eigen::Vector3d triangle_vector_area(const TriMesh& m, Eigen::Index f) {
  const Eigen::Vector3d a = vertex(m, m.F(f, 0)), b = vertex(m, m.F(f, 1)), c = vertex(m, m.F(f, 2));
  return 0.5 * (b - a).cross(c - a);
}

double total_area(const TriMesh& m) {
  double area = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) area += triangle_vector_area(m, f).norm();
  return area;
}

void expect_indices_in_range(const TriMesh& m) {
  EXPECT_TRUE((m.F.array() >= 0).all());
  EXPECT_TRUE((m.F.array() < static_cast<int>(m.V.rows())).all());
}

/// A mesh with arbitrary full-precision coordinates.
TriMesh test_mesh() { return test::rigid_motion(test::icosphere(2), 7, 3.7); }

VertexColors test_colors(Eigen::Index n) {
  VertexColors colors(n, 3);
  for (Eigen::Index i = 0; i < n; ++i)
    colors.row(i) << static_cast<unsigned char>(i % 256), static_cast<unsigned char>((7 * i) % 256),
        static_cast<unsigned char>(255 - i % 256);
  return colors;
}

// ---------------------------------------------------------------------------
// Format by extension

TEST(MeshFormat, ByExtensionInAnyCase) {
  EXPECT_EQ(mesh_format_from_path("a/b/c.off"), MeshFormat::Off);
  EXPECT_EQ(mesh_format_from_path("C.OFF"), MeshFormat::Off);
  EXPECT_EQ(mesh_format_from_path("x.Ply"), MeshFormat::Ply);
  EXPECT_EQ(mesh_format_from_path("dir.stl/y.obj"), MeshFormat::Obj);
  EXPECT_EQ(mesh_format_from_path("z.StL"), MeshFormat::Stl);
}

TEST(MeshFormat, UnknownExtensionIsNamed) {
  try {
    mesh_format_from_path("dir/x.xyz");
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), "dir/x.xyz: unknown mesh format '.xyz' (expected .off, .ply, .obj or .stl)");
  }
  EXPECT_THROW(mesh_format_from_path("noext"), IoError);
  EXPECT_THROW(mesh_format_from_path("archive.off.gz"), IoError);
}

// ---------------------------------------------------------------------------
// Round trips

TEST(RoundTrip, PlyIsBitExactIncludingSpecialValues) {
  TriMesh mesh = test_mesh();
  mesh.V(0, 0) = std::numeric_limits<double>::quiet_NaN();
  mesh.V(1, 1) = std::numeric_limits<double>::infinity();
  mesh.V(2, 2) = -0.0;
  mesh.V(3, 0) = std::numeric_limits<double>::denorm_min();
  const std::string path = tmp_path("roundtrip.ply");
  write_mesh(path, mesh);
  const std::string bytes = read_bytes(path);
  EXPECT_EQ(bytes.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_EQ(bytes.find("property uchar red"), std::string::npos);

  const TriMesh back = read_mesh(path);
  ASSERT_EQ(back.V.rows(), mesh.V.rows());
  EXPECT_EQ(std::memcmp(back.V.data(), mesh.V.data(), sizeof(double) * static_cast<std::size_t>(mesh.V.size())), 0);
  EXPECT_TRUE(back.F == mesh.F);
}

TEST(RoundTrip, PlyWithColorsHasUcharRgbAndExactSize) {
  const TriMesh mesh = test_mesh();
  const VertexColors colors = test_colors(mesh.V.rows());
  const std::string path = tmp_path("colors.ply");
  write_mesh(path, mesh, &colors);
  const std::string bytes = read_bytes(path);
  const std::string header_end = "end_header\n";
  const std::size_t body = bytes.find(header_end) + header_end.size();
  EXPECT_NE(bytes.find("property uchar red\nproperty uchar green\nproperty uchar blue\n"), std::string::npos);
  EXPECT_NE(bytes.find("property list uchar int vertex_indices\n"), std::string::npos);
  EXPECT_EQ(bytes.size() - body, static_cast<std::size_t>(27 * mesh.V.rows() + 13 * mesh.F.rows()));
  // The first vertex's colour follows its three doubles.
  EXPECT_EQ(static_cast<unsigned char>(bytes[body + 24 + 27 + 1]), colors(1, 1));
  expect_same_mesh(mesh, read_mesh(path));
}

TEST(RoundTrip, OffIsExact) {
  const TriMesh mesh = test_mesh();
  const std::string path = tmp_path("roundtrip.off");
  write_mesh(path, mesh);
  EXPECT_EQ(read_bytes(path).rfind("OFF\n", 0), 0u);
  expect_same_mesh(mesh, read_mesh(path));
}

TEST(RoundTrip, OffWithColorsIsCoffAndExact) {
  const TriMesh mesh = test::rigid_motion(test::torus(12, 8), 3);
  const VertexColors colors = test_colors(mesh.V.rows());
  const std::string path = tmp_path("colors.off");
  write_mesh(path, mesh, &colors);
  const std::string text = read_bytes(path);
  EXPECT_EQ(text.rfind("COFF\n96 192 0\n", 0), 0u) << text.substr(0, 40);
  expect_same_mesh(mesh, read_mesh(path));
}

TEST(RoundTrip, ObjIsExactAndIgnoresColors) {
  const TriMesh mesh = test_mesh();
  const VertexColors colors = test_colors(mesh.V.rows());
  const std::string path = tmp_path("roundtrip.obj");
  write_mesh(path, mesh, &colors);
  expect_same_mesh(mesh, read_mesh(path));
}

TEST(RoundTrip, UppercaseExtensionWorks) {
  const TriMesh mesh = test::grid(3);
  const std::string path = tmp_path("upper.PLY");
  write_mesh(path, mesh);
  expect_same_mesh(mesh, read_mesh(path));
}

// ---------------------------------------------------------------------------
// Writer errors

TEST(WriteMesh, ColorRowCountMismatchIsInvalidInputAndWritesNothing) {
  const TriMesh mesh = test::icosphere(1);
  const VertexColors colors = test_colors(mesh.V.rows() - 1);
  const std::string path = tmp_path("mismatch.ply");
  fs::remove(path);
  EXPECT_THROW(write_mesh(path, mesh, &colors), InvalidInput);
  EXPECT_FALSE(fs::exists(path));
}

TEST(WriteMesh, FaceIndexOutOfRangeIsInvalidInput) {
  TriMesh mesh = test::icosphere(0);
  mesh.F(5, 1) = 12;
  EXPECT_THROW(write_mesh(tmp_path("badindex.off"), mesh), InvalidInput);
}

TEST(WriteMesh, MissingFolderThrowsIoErrorAndLeavesNoFile) {
  const std::string folder = tmp_path("no_such_folder");
  fs::remove_all(folder);
  for (const char* name : {"/x.ply", "/x.off", "/x.obj"}) {
    const std::string path = folder + name;
    try {
      write_mesh(path, test::icosphere(0));
      ADD_FAILURE() << "no exception for " << path;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path));
  }
  EXPECT_FALSE(fs::exists(folder));
}

TEST(WriteMesh, StlAndUnknownExtensionsAreRejected) {
  EXPECT_THROW(write_mesh(tmp_path("out.stl"), test::icosphere(0)), IoError);
  EXPECT_THROW(write_mesh(tmp_path("out.xyz"), test::icosphere(0)), IoError);
  EXPECT_FALSE(fs::exists(tmp_path("out.stl")));
  EXPECT_FALSE(fs::exists(tmp_path("out.xyz")));
}

// ---------------------------------------------------------------------------
// OFF

TEST(ReadOff, AByteOrderMarkAndALowerCaseKeywordAreRead) {
  const std::string tri = "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  for (const std::string& head : {std::string("\xEF\xBB\xBFOFF\n"), std::string("off\n"), std::string("coff\n")}) {
    const TriMesh m = read_mesh(write_file("variant.off", head + tri));
    EXPECT_EQ(m.V.rows(), 3) << head;
    EXPECT_EQ(m.F.rows(), 1) << head;
  }
  const TriMesh obj = read_mesh(write_file("bom.obj", "\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_EQ(obj.F.rows(), 1);
  error_for("mixed.off", "Off\n" + tri, "bad header: expected OFF, COFF, NOFF or NCOFF, found 'Off'");
}

TEST(ReadOff, SeveralVerticesOnALineAreExplained) {
  // Read as one vertex with six extra values: the file then looks truncated,
  // and the message says why.
  error_for("one_line.off", "OFF\n3 1 0\n0 0 0 1 0 0 0 1 0\n3 0 1 2\n",
            "(a vertex line holds 9 numbers: OFF takes one vertex per line and skips the rest of it)");
  // Colours after a vertex (three or four values) explain nothing when the
  // file is whole, and it reads.
  EXPECT_EQ(read_mesh(write_file("colours.off", "COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2\n"))
                .F.rows(),
            1);
}

TEST(ReadOff, CountsOnHeaderLineCommentsAndCrLf) {
  const std::string path = write_file("header_line.off",
                                      "# leading comment\r\n"
                                      "OFF 4 2 6 # counts on the header line\r\n"
                                      "\r\n"
                                      "0 0 0   # a vertex\r\n"
                                      "+1 0 0\r\n"
                                      "# a comment line between vertices\r\n"
                                      "1 1e0 0\r\n"
                                      "0 1.0 -0\r\n"
                                      "3 0 1 2\r\n"
                                      "3 0 2 3 # last face");
  const TriMesh m = read_mesh(path);
  ASSERT_EQ(m.V.rows(), 4);
  ASSERT_EQ(m.F.rows(), 2);
  EXPECT_EQ(vertex(m, 2), Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
}

TEST(ReadOff, CoffAndNoffSkipPerVertexAndPerFaceExtras) {
  const std::string coff = write_file("extras.off",
                                      "COFF\n3 1 0\n"
                                      "0 0 0 255 0 0 255\n"
                                      "1 0 0 0 255 0 255\n"
                                      "0 1 0 0 0 255 255\n"
                                      "3 0 1 2 0.5 0.5 0.5 1\n");
  const TriMesh a = read_mesh(coff);
  EXPECT_EQ(a.V.rows(), 3);
  EXPECT_EQ(vertex(a, 1), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(a.F.row(0), Eigen::RowVector3i(0, 1, 2));

  const std::string noff = write_file("extras_n.off",
                                      "NCOFF\n3 1 0\n"
                                      "0 0 0 0 0 1 1 1 1 1\n"
                                      "1 0 0 0 0 1 1 1 1 1\n"
                                      "0 1 0 0 0 1 1 1 1 1\n"
                                      "3 0 1 2\n");
  EXPECT_EQ(vertex(read_mesh(noff), 2), Eigen::Vector3d(0, 1, 0));
  const std::string noff2 =
      write_file("extras_n2.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
  EXPECT_EQ(read_mesh(noff2).F.rows(), 1);
}

TEST(ReadOff, NanAndInfTokensAndOutOfRangeNumbers) {
  const std::string path = write_file("special.off",
                                      "OFF\n4 1 0\n"
                                      "nan inf -inf\n"
                                      "NaN INF -Infinity\n"
                                      "1e999 -1e999 1e-999\n"
                                      "0 0 0\n"
                                      "3 0 1 2\n");
  const TriMesh m = read_mesh(path);
  EXPECT_TRUE(std::isnan(m.V(0, 0)));
  EXPECT_EQ(m.V(0, 1), std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.V(0, 2), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(m.V(1, 0)));
  EXPECT_EQ(m.V(1, 2), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.V(2, 0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.V(2, 1), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.V(2, 2), 0.0);
}

TEST(ReadOff, QuadsBecomeTwoTrianglesEach) {
  const std::string path = write_file("quads.off",
                                      "OFF\n6 2 0\n"
                                      "0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n"
                                      "4 0 1 4 3\n4 1 2 5 4\n");
  const TriMesh m = read_mesh(path);
  ASSERT_EQ(m.F.rows(), 4);
  EXPECT_DOUBLE_EQ(total_area(m), 2.0);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) EXPECT_GT(triangle_vector_area(m, f).z(), 0) << "face " << f;
  // A convex polygon is split as the fan from its first corner.
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 4));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 4, 3));
}

// ---------------------------------------------------------------------------
// PLY

TEST(ReadPly, AsciiWithExtraPropertiesElementsAndLists) {
  const std::string path = write_file("extras_ascii.ply",
                                      "ply\r\n"
                                      "format ascii 1.0\r\n"
                                      "comment made by hand\r\n"
                                      "obj_info nothing\r\n"
                                      "element material 2\r\n"
                                      "property list uchar float weights\r\n"
                                      "property int id\r\n"
                                      "element vertex 4\r\n"
                                      "property list uint8 int32 neighbours\r\n"
                                      "property float32 nx\r\n"
                                      "property double x\r\n"
                                      "property uchar red\r\n"
                                      "property float y\r\n"
                                      "property short z\r\n"
                                      "element face 1\r\n"
                                      "property uchar flags\r\n"
                                      "property list ushort uint vertex_index\r\n"
                                      "property list uchar float texcoord\r\n"
                                      "element edge 1\r\n"
                                      "property int vertex1\r\n"
                                      "property int vertex2\r\n"
                                      "end_header\r\n"
                                      "3 0.1 0.2 0.3 7\r\n"
                                      "0 8\r\n"
                                      "2 1 3 0.5 0 255 0 0\r\n"
                                      "0 0.5 1 255 0 0\r\n"
                                      "1 7 0.5 1 255 1 0\r\n"
                                      "0 0.5 1.5 255 1 -2\r\n"
                                      "9 4 0 1 2 3 2 0 0\r\n"
                                      "0 1\r\n");
  const TriMesh m = read_mesh(path);
  ASSERT_EQ(m.V.rows(), 4);
  ASSERT_EQ(m.F.rows(), 2);
  EXPECT_EQ(vertex(m, 0), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(vertex(m, 2), Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(vertex(m, 3), Eigen::Vector3d(1.5, 1, -2));
  expect_indices_in_range(m);
}

/// A binary PLY with every scalar type, lists in the vertex element and an
/// element before and after the faces.
std::string binary_ply(bool big) {
  Bytes b(big);
  b.text(std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
         " 1.0\n"
         "comment every scalar type\n"
         "element header_stuff 1\n"
         "property list int short stuff\n"
         "element vertex 4\n"
         "property char a\n"
         "property float x\n"
         "property uchar b\n"
         "property double y\n"
         "property short c\n"
         "property ushort d\n"
         "property int16 z\n"
         "property int e\n"
         "property uint f\n"
         "property list uint8 float64 g\n"
         "property float64 h\n"
         "property int8 i\n"
         "property uint16 j\n"
         "property uint32 k\n"
         "element face 2\n"
         "property list uint16 uint32 vertex_indices\n"
         "property float32 quality\n"
         "element edge 2\n"
         "property list uchar int vertices\n"
         "end_header\n");
  b.put<std::int32_t>(2).put<std::int16_t>(-1).put<std::int16_t>(5);
  const float xs[4] = {0.0f, 1.5f, 1.5f, -0.25f};
  const double ys[4] = {0.0, 0.1, 2.0 / 3.0, 1e300};
  const std::int16_t zs[4] = {0, -7, 300, -32768};
  for (int v = 0; v < 4; ++v) {
    b.put<std::int8_t>(-1).put(xs[v]).put<std::uint8_t>(200).put(ys[v]).put<std::int16_t>(-2);
    b.put<std::uint16_t>(65535).put(zs[v]).put<std::int32_t>(-3).put<std::uint32_t>(4000000000u);
    b.put<std::uint8_t>(static_cast<std::uint8_t>(v));  // a list of v doubles
    for (int k = 0; k < v; ++k) b.put<double>(k);
    b.put<double>(9).put<std::int8_t>(1).put<std::uint16_t>(2).put<std::uint32_t>(3);
  }
  b.put<std::uint16_t>(3).put<std::uint32_t>(0).put<std::uint32_t>(1).put<std::uint32_t>(2).put<float>(1);
  b.put<std::uint16_t>(4).put<std::uint32_t>(0).put<std::uint32_t>(2).put<std::uint32_t>(3).put<std::uint32_t>(1);
  b.put<float>(2);
  b.put<std::uint8_t>(2).put<std::int32_t>(0).put<std::int32_t>(1);
  b.put<std::uint8_t>(2).put<std::int32_t>(1).put<std::int32_t>(2);
  return b.str();
}

void check_binary_ply(const TriMesh& m) {
  ASSERT_EQ(m.V.rows(), 4);
  ASSERT_EQ(m.F.rows(), 3);  // a triangle and a quad
  EXPECT_EQ(m.V(1, 0), 1.5);
  EXPECT_EQ(m.V(1, 1), 0.1);  // double, bit-exact
  EXPECT_EQ(m.V(2, 1), 2.0 / 3.0);
  EXPECT_EQ(m.V(3, 1), 1e300);
  EXPECT_EQ(m.V(3, 0), -0.25);
  EXPECT_EQ(m.V(1, 2), -7);
  EXPECT_EQ(m.V(2, 2), 300);
  EXPECT_EQ(m.V(3, 2), -32768);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  expect_indices_in_range(m);
}

TEST(ReadPly, BinaryLittleEndianWithEveryScalarType) {
  check_binary_ply(read_mesh(write_file("every_type_le.ply", binary_ply(false))));
}

TEST(ReadPly, BinaryBigEndianWithEveryScalarType) {
  check_binary_ply(read_mesh(write_file("every_type_be.ply", binary_ply(true))));
}

TEST(ReadPly, QuadAndPentagonFacesAreTriangulated) {
  const std::string path = write_file("poly.ply",
                                      "ply\nformat ascii 1.0\nelement vertex 5\n"
                                      "property float x\nproperty float y\nproperty float z\n"
                                      "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                                      "0 0 0\n4 0 0\n4 4 0\n2 1 0\n0 4 0\n"
                                      "5 0 1 2 3 4\n4 0 1 2 4\n");
  const TriMesh m = read_mesh(path);
  ASSERT_EQ(m.F.rows(), 5);
  double pentagon = 0;
  for (Eigen::Index f = 0; f < 3; ++f) pentagon += triangle_vector_area(m, f).z();
  EXPECT_DOUBLE_EQ(pentagon, 10.0);
}

TEST(ReadPly, FacesBeforeVerticesKeepFileOrder) {
  // Polygons whose positions come later are triangulated at the end, but
  // their triangles stay where the polygon was.
  const std::string path = write_file("faces_first.ply",
                                      "ply\nformat ascii 1.0\n"
                                      "element face 2\nproperty list uchar int vertex_indices\n"
                                      "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                      "end_header\n"
                                      "4 0 1 2 3\n3 1 2 3\n"
                                      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n");
  const TriMesh m = read_mesh(path);
  ASSERT_EQ(m.F.rows(), 3);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(1, 2, 3));
  const TriMesh quad{m.V, m.F.topRows(2)};
  EXPECT_DOUBLE_EQ(total_area(quad), 1.0);
}

// ---------------------------------------------------------------------------
// OBJ

TEST(ReadObj, SlashesNegativeIndicesAndIgnoredRecords) {
  const std::string path = write_file("records.obj",
                                      "# comment\n"
                                      "mtllib scene.mtl\n"
                                      "o thing\n"
                                      "g group\n"
                                      "v 0 0 0\n"
                                      "v 1 0 0 1.0\n"
                                      "v 1 1 0 0.5 0.5 0.5\n"
                                      "v 0 1 0\n"
                                      "vt 0 0\nvt 1 0\nvt 1 1\n"
                                      "vn 0 0 1\n"
                                      "usemtl red\n"
                                      "s off\n"
                                      "f 1 2 3\n"
                                      "f 1/1 3/3 4/2\n"
                                      "f 1//1 2//1 3//1 # comment after a face\n"
                                      "f 1/1/1 2/2/1 3/3/1\n"
                                      "f -4 -2 -1\n"
                                      "v 2 0 0\n"
                                      "f -1/-1/-1 -3 -4/1\n"
                                      "l 1 2\n"
                                      "p 1\n");
  const TriMesh m = read_mesh(path);
  ASSERT_EQ(m.V.rows(), 5);
  ASSERT_EQ(m.F.rows(), 6);
  EXPECT_EQ(vertex(m, 2), Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(3), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(4), Eigen::RowVector3i(0, 2, 3));  // relative to the 4 vertices so far
  EXPECT_EQ(m.F.row(5), Eigen::RowVector3i(4, 2, 1));  // relative to 5
}

TEST(ReadObj, PolygonsAreTriangulated) {
  const std::string path = write_file("quad.obj", "v 0 0 0\nv 2 0 0\nv 2 3 0\nv 0 3 0\nf 1 2 3 4\n");
  const TriMesh m = read_mesh(path);
  ASSERT_EQ(m.F.rows(), 2);
  EXPECT_DOUBLE_EQ(total_area(m), 6.0);
}

TEST(ReadObj, ForwardReferencesAreResolvedAtTheEnd) {
  const TriMesh m = read_mesh(write_file("forward.obj", "f 1 2 3 4\nf 2 3 4\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"));
  ASSERT_EQ(m.F.rows(), 3);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(1, 2, 3));
  error_for("forward_bad.obj", "f 1 2 3\nf 1 2 7\nv 0 0 0\nv 1 0 0\nv 0 1 0\n",
            "line 2: face 1 has index 7 out of range (3 vertices)");
}

// ---------------------------------------------------------------------------
// Triangulation of polygons (through OFF)

/// Reads one polygon, given by 2-D points placed in a tilted plane in 3-D.
TriMesh read_polygon(const std::string& name, const std::vector<Eigen::Vector2d>& points) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
                             Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << points.size() << " 1 0\n";
  for (const auto& p : points)
    off << (R * Eigen::Vector3d(p.x(), p.y(), 0) + Eigen::Vector3d(5, -2, 1)).transpose() << "\n";
  off << points.size();
  for (std::size_t i = 0; i < points.size(); ++i) off << " " << i;
  off << "\n";
  return read_mesh(write_file(name, off.str()));
}

double shoelace(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& q = p[i];
    const auto& r = p[(i + 1) % p.size()];
    a += q.x() * r.y() - r.x() * q.y();
  }
  return 0.5 * a;
}

/// The triangles cover the polygon exactly: their areas add up to its area
/// and all of them face the same way as the polygon.
void expect_exact_cover(const TriMesh& m, const std::vector<Eigen::Vector2d>& points) {
  ASSERT_EQ(m.F.rows(), static_cast<Eigen::Index>(points.size()) - 2);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) sum += triangle_vector_area(m, f);
  const Eigen::Vector3d normal = sum.normalized();
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    EXPECT_GT(triangle_vector_area(m, f).dot(normal), 1e-9) << "triangle " << f << " is flipped or empty";
  EXPECT_NEAR(total_area(m), std::abs(shoelace(points)), 1e-9);
}

TEST(Triangulation, NonConvexPentagonKeepsAreaFromEveryStartingCorner) {
  std::vector<Eigen::Vector2d> arrow = {{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}};
  for (int reversed = 0; reversed < 2; ++reversed) {
    for (std::size_t shift = 0; shift < arrow.size(); ++shift) {
      SCOPED_TRACE("shift " + std::to_string(shift) + (reversed ? " reversed" : ""));
      std::vector<Eigen::Vector2d> p(arrow.begin() + static_cast<long>(shift), arrow.end());
      p.insert(p.end(), arrow.begin(), arrow.begin() + static_cast<long>(shift));
      const TriMesh m = read_polygon("pentagon.off", p);
      expect_exact_cover(m, p);
      EXPECT_NEAR(total_area(m), 10.0, 1e-9);
    }
    std::reverse(arrow.begin(), arrow.end());
  }
}

TEST(Triangulation, StarAndCombPolygonsKeepArea) {
  std::vector<Eigen::Vector2d> star;
  for (int i = 0; i < 14; ++i) {
    const double r = i % 2 ? 1.0 : 0.35, a = M_PI * i / 7;
    star.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  expect_exact_cover(read_polygon("star.off", star), star);

  std::vector<Eigen::Vector2d> comb = {{0, 0}, {8, 0}};
  for (int t = 4; t >= 1; --t) {  // a zigzag top edge, walked right to left
    comb.emplace_back(2 * t, 3);
    comb.emplace_back(2 * t - 1, 1);
  }
  comb.emplace_back(0, 3);
  expect_exact_cover(read_polygon("comb.off", comb), comb);
}

TEST(Triangulation, DegeneratePolygonFallsBackToFan) {
  // All corners on one line: no plane, no ears; a fan keeps the file readable.
  const std::string path = write_file("collinear.off", "OFF\n5 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n4 0 0\n5 0 1 2 3 4\n");
  const TriMesh m = read_mesh(path);
  EXPECT_EQ(m.F.rows(), 3);
  expect_indices_in_range(m);
  // Repeated corners are degenerate too.
  const TriMesh r = read_mesh(write_file("repeated.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n5 0 1 1 2 2\n"));
  EXPECT_EQ(r.F.rows(), 3);
  EXPECT_NEAR(total_area(r), 0.5, 1e-12);
}

/// The largest number of triangles any vertex of `m` is a corner of.
int max_valence(const TriMesh& m) {
  std::vector<int> count(static_cast<std::size_t>(m.V.rows()), 0);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) ++count[static_cast<std::size_t>(m.F(f, c))];
  return count.empty() ? 0 : *std::max_element(count.begin(), count.end());
}

std::vector<Eigen::Vector2d> regular_polygon(int n) {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n));
  return p;
}

TEST(Triangulation, SmallConvexPolygonIsTheFanFromCornerZero) {
  // Up to 12 corners the split is the one files have always had.
  const auto p = regular_polygon(12);
  const TriMesh m = read_polygon("dodecagon.off", p);
  expect_exact_cover(m, p);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    EXPECT_EQ(m.F.row(f), Eigen::RowVector3i(0, static_cast<int>(f) + 1, static_cast<int>(f) + 2)) << "face " << f;
}

TEST(Triangulation, LargeConvexPolygonHasNoHighValenceCorner) {
  // A fan would give corner 0 all 998 triangles, and one such vertex makes
  // the edge collapse in resample() quadratic.
  const auto p = regular_polygon(1000);
  const TriMesh m = read_polygon("circle1000.off", p);
  expect_exact_cover(m, p);
  EXPECT_LE(max_valence(m), 2 * 10 + 2);  // about 2·log2(1000) at most
}

TEST(Triangulation, LargeDegeneratePolygonFallsBackWithoutHighValenceCorner) {
  // No plane (all corners on a line): the fallback split, not a fan, too.
  std::ostringstream off;
  const int n = 1000;
  off << "OFF\n" << n << " 1 0\n";
  for (int i = 0; i < n; ++i) off << i << " 0 0\n";
  off << n;
  for (int i = 0; i < n; ++i) off << " " << i;
  off << "\n";
  const TriMesh m = read_mesh(write_file("collinear1000.off", off.str()));
  EXPECT_EQ(m.F.rows(), n - 2);
  expect_indices_in_range(m);
  EXPECT_LE(max_valence(m), 2 * 10 + 2);
}

TEST(Triangulation, HugeCombPolygonIsCoveredWithinTheWorkBudget) {
  // A 20000-corner comb: ear clipping is quadratic or worse here, the work
  // budget keeps it bounded (its time is seen in the suite's, not asserted).
  std::ostringstream off;
  const int teeth = 10000;
  off << "OFF\n" << 2 * teeth << " 1 0\n";
  for (int i = 0; i < teeth; ++i) off << i << " 0 0\n";
  for (int i = teeth - 1; i >= 0; --i) off << i + 0.5 << " " << 1 + (i % 2) << " 0\n";
  off << 2 * teeth;
  for (int i = 0; i < 2 * teeth; ++i) off << " " << i;
  off << "\n";
  const std::string path = write_file("huge_polygon.off", off.str());
  const TriMesh m = read_mesh(path);
  EXPECT_EQ(m.F.rows(), 2 * teeth - 2);
  expect_indices_in_range(m);
}

// ---------------------------------------------------------------------------
// STL

TEST(ReadStl, AsciiMergesEqualCornersInFirstAppearanceOrder) {
  const std::string path = write_file("square.stl",
                                      "solid square made by hand\n"
                                      "  facet normal 0 0 1\n"
                                      "    outer loop\n"
                                      "      vertex 0 0 0\n"
                                      "      vertex 1 0 0\n"
                                      "      vertex 1 1 0\n"
                                      "    endloop\n"
                                      "  endfacet\n"
                                      "  FACET NORMAL 0 0 1\n"
                                      "    OUTER LOOP\n"
                                      "      VERTEX -0 0 0\n"  // -0 is the same position as 0
                                      "      VERTEX 1 1 0\n"
                                      "      VERTEX 0 1.0 0\n"
                                      "    ENDLOOP\n"
                                      "  ENDFACET\n"
                                      "endsolid square\n");
  const TriMesh m = read_mesh(path);
  ASSERT_EQ(m.V.rows(), 4);
  ASSERT_EQ(m.F.rows(), 2);
  EXPECT_EQ(vertex(m, 0), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(vertex(m, 1), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(vertex(m, 2), Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(vertex(m, 3), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
}

/// A binary STL of `mesh` (float32 corners), with `header` as its first bytes.
std::string binary_stl(const TriMesh& mesh, const std::string& header) {
  Bytes b;
  std::string h = header;
  h.resize(80, ' ');
  b.text(h).put<std::uint32_t>(static_cast<std::uint32_t>(mesh.F.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    b.put<float>(0).put<float>(0).put<float>(0);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) b.put(static_cast<float>(mesh.V(mesh.F(f, c), k)));
    b.put<std::uint16_t>(0);
  }
  return b.str();
}

TEST(ReadStl, BinaryStartingWithSolidIsDetectedBySizeAndMerged) {
  const TriMesh mesh = test::icosphere(2);  // coordinates become floats in STL
  const TriMesh back = read_mesh(write_file("sphere.stl", binary_stl(mesh, "solid but actually binary")));
  ASSERT_EQ(back.V.rows(), mesh.V.rows()) << "shared corners were not merged";
  EXPECT_EQ(back.F.rows(), mesh.F.rows());
  // Vertices are renumbered by first appearance: compare through the faces.
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(vertex(back, back.F(f, c)).isApprox(vertex(mesh, mesh.F(f, c)), 1e-6));
  // First appearance order: face 0's corners are vertices 0, 1, 2.
  EXPECT_EQ(back.F.row(0), Eigen::RowVector3i(0, 1, 2));
}

TEST(ReadStl, BinaryWithPlainHeader) {
  const TriMesh mesh = test::torus(10, 6);
  const TriMesh back = read_mesh(write_file("torus.stl", binary_stl(mesh, "exported by something")));
  EXPECT_EQ(back.V.rows(), mesh.V.rows());
  EXPECT_EQ(back.F.rows(), mesh.F.rows());
}

// ---------------------------------------------------------------------------
// Real data

std::string data_file(const std::string& relative) { return std::string(ISC_DATA_DIR) + "/" + relative; }

TEST(ReadData, CgalManOff) {
  const std::string path = data_file("cgal/man.off");
  if (!fs::exists(path)) GTEST_SKIP() << path << " not found (install libcgal-demo and re-run cmake)";
  const TriMesh m = read_mesh(path);
  EXPECT_EQ(m.V.rows(), 17495);
  EXPECT_EQ(m.F.rows(), 34986);
  expect_indices_in_range(m);
  EXPECT_TRUE(m.V.allFinite());
}

TEST(ReadData, LargestSharedMeshHasItsHeaderCounts) {
  fs::path largest;
  std::uintmax_t size = 0;
  for (const char* set : {"shrec07-dev/meshes", "tosca-dev/meshes"}) {
    const fs::path dir = data_file(set);
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().extension() == ".off" && entry.file_size() > size) {
        size = entry.file_size();
        largest = entry.path();
      }
  }
  if (largest.empty()) GTEST_SKIP() << "no shrec07-dev or tosca-dev meshes in " << ISC_DATA_DIR;
  std::ifstream in(largest);
  std::string keyword;
  long long nv = 0, nf = 0;
  in >> keyword >> nv >> nf;
  const TriMesh m = read_mesh(largest.string());
  EXPECT_EQ(m.V.rows(), nv);
  EXPECT_EQ(m.F.rows(), nf);
  expect_indices_in_range(m);
}

// ---------------------------------------------------------------------------
// Errors: one test per problem, checking the message

TEST(ReadErrors, MissingFile) {
  const std::string path = tmp_path("does_not_exist.off");
  fs::remove(path);
  expect_read_error(path, "cannot open file (No such file or directory)");
}

TEST(ReadErrors, DirectoryInsteadOfFile) {
  const std::string path = tmp_path("folder.off");
  fs::create_directories(path);
  expect_read_error(path, "cannot read file");
}

TEST(ReadErrors, UnknownExtension) {
  expect_read_error(write_file("mesh.xyz", "OFF\n"), "unknown mesh format '.xyz' (expected .off, .ply, .obj or .stl)");
}

TEST(ReadErrors, EmptyFile) {
  for (const char* ext : {".off", ".ply", ".obj", ".stl"}) error_for(std::string("empty") + ext, "", "empty file");
  error_for("blank.off", "  \n# only a comment\n", "empty file");
}

TEST(ReadErrors, BadHeader) {
  error_for("header.off", "PLY\n3 1 0\n", "bad header: expected OFF, COFF, NOFF or NCOFF, found 'PLY'");
  error_for("header4.off", "4OFF\n3 1 0\n", "unsupported OFF variant '4OFF'");
  error_for("header_counts.off", "OFF\nthree 1 0\n", "line 2: malformed integer 'three'");
  error_for("header_negative.off", "OFF\n-3 1 0\n", "negative vertex count -3");
  error_for("header.ply", "PLX\nformat ascii 1.0\n", "not a PLY file");
  error_for("header_format.ply", "ply\nformat ebcdic 1.0\nend_header\n", "line 2: unsupported PLY format 'ebcdic'");
  error_for("header_type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty real x\nend_header\n",
            "line 4: unknown property type 'real'");
  error_for("header_count.ply", "ply\nformat ascii 1.0\nelement vertex -3\nend_header\n",
            "line 3: element 'vertex' has a bad count '-3'");
  error_for("header_end.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", "truncated header: no 'end_header' line");
  error_for("header_noxyz.ply",
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
            "vertex element has no 'z' property");
  error_for("header_noface.ply",
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
            "end_header\n0 0 0\n",
            "no faces");
}

TEST(ReadErrors, TruncatedVertexList) {
  const std::string v = "0.000000 0.000000 0.000000\n";
  error_for("trunc_vertices.off", "OFF\n5 1 0\n" + v + v + "0.000000 0.0",
            "truncated: expected 5 vertices, file ends after 2");
  error_for("trunc_vertices.ply",
            "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n" +
                v + v + v + "0.000000 0.0",
            "truncated: expected 5 vertices, file ends after 3");
}

TEST(ReadErrors, TruncatedFaces) {
  error_for("trunc_faces.off", "OFF\n3 4 0\n0.0 0.0 0.0\n1.0 0.0 0.0\n0.0 1.0 0.0\n3 0 1 2\n3 0 1 2\n3 0 1",
            "truncated: expected 4 faces, file ends after 2");
  error_for("trunc_faces.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n",
            "truncated: file ends inside facet 0");
}

TEST(ReadErrors, IndexOutOfRange) {
  error_for("range.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 9001 2\n",
            "line 8: face 1 has index 9001 out of range (4 vertices)");
  error_for("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9001\n",
            "line 5: face 1 has index 9001 out of range (3 vertices)");
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n");
  for (int i = 0; i < 9; ++i) b.put<float>(static_cast<float>(i));
  b.put<std::uint8_t>(3).put<std::uint32_t>(0).put<std::uint32_t>(4000000000u).put<std::uint32_t>(2);
  error_for("range.ply", b.str(), "face 0 has index 4000000000 out of range (3 vertices)");
}

TEST(ReadErrors, NegativeIndex) {
  error_for("negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
            "face 0 has index -1 out of range (3 vertices)");
  error_for("negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n",
            "line 4: relative index -4 reaches before the first vertex (3 vertices so far)");
  error_for("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4: face corner '0' has index 0");
  error_for("negative_count.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n",
            "line 6: face 0 has a negative corner count -3");
}

TEST(ReadErrors, HugeClaimedCountsInTinyFilesFailFast) {
  std::string filler;
  while (filler.size() < 1000) filler += "0 0 0\n";
  // Each is refused from its header, before anything is reserved for the
  // claimed count (the hostile-input suite runs such files under ulimit -v).
  const std::string huge = "OFF\n1000000000 1 0\n" + filler;
  error_for("huge.off", huge,
            "truncated or corrupt: header claims 1000000000 vertices, more than a " + std::to_string(huge.size()) +
                "-byte file can hold");
  error_for("huge_faces.off", "OFF\n3 1000000000 0\n" + filler, "header claims 1000000000 faces");
  error_for("huge_corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n",
            "line 6: face 0 lists 3 of its 1000000000 corners");
  error_for("huge_ascii.ply",
            "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
                filler,
            "header claims 1000000000 vertices");
  Bytes b;
  b.text(
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4000000000\nproperty list uint int vertex_indices\nend_header\n");
  for (int i = 0; i < 9; ++i) b.put<float>(0);
  error_for("huge_binary.ply", b.str() + filler, "header claims 4000000000 faces");
  Bytes list;
  list.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n");
  for (int i = 0; i < 9; ++i) list.put<float>(0);
  list.put<std::uint32_t>(4000000000u);
  error_for("huge_list.ply", list.str() + filler, "truncated: expected 1 face, file ends after 0");
  Bytes stl;
  stl.text(std::string(80, ' ')).put<std::uint32_t>(1000000000u).text(filler);
  error_for("huge.stl", stl.str(),
            "truncated: expected 1000000000 triangles, file ends after " + std::to_string(filler.size() / 50));
}

TEST(ReadErrors, BinaryGarbage) {
  std::mt19937 rng(1234);
  std::string garbage(4096, '\0');
  for (char& c : garbage) c = static_cast<char>(rng() & 0xFF);
  garbage[0] = '\x89';  // not a header of any format
  for (const char* ext : {".off", ".ply", ".obj"}) {
    const std::string message = error_for(std::string("garbage") + ext, garbage, "");
    EXPECT_FALSE(message.empty());
  }
  error_for("garbage_nul.off", literal("OFF\n3 1 0\n0 0 0\n1 0\0 0\n"), "line 4: unexpected NUL byte");
  error_for("garbage_nul.obj", literal("v 0 0 0\nv 1\0 0 0\n"), "line 2: unexpected NUL byte");
  error_for("garbage.ply", garbage, "not a PLY file");
  // As STL, random bytes are a binary file whose count does not match its size.
  error_for("garbage.stl", garbage, "truncated: expected");
  error_for("tiny_garbage.stl", "\x01\x02\x03", "not an STL file");
}

TEST(ReadErrors, MalformedNumber) {
  error_for("malformed.obj", "v 0 0 0\n# comment\nv 1 abc 0\n", "line 3: malformed number 'abc'");
  error_for("malformed.off", "OFF\n3 1 0\n0 0 0\n1 0 0x1\n0 1 0\n3 0 1 2\n", "line 4: malformed number '0x1'");
  error_for("malformed_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n", "line 6: malformed integer '1.5'");
  error_for("overflow.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99999999999999999999\n",
            "line 6: integer out of range '99999999999999999999'");
  error_for("malformed.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 --0\n3 0 1 2\n",
            "line 12: malformed number '--0'");
  error_for("malformed.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 z\n",
            "line 6: malformed number 'z'");
  error_for("short_vertex.obj", "v 0 0\n", "line 1: vertex has 2 coordinates (3 needed)");
  error_for("corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/x 2 3\n", "line 4: malformed face corner '1/x'");
  error_for("keyword.stl", "solid x\nfacet normal 0 0 1\nouter ring\n", "line 3: expected 'loop', found 'ring'");
}

TEST(ReadErrors, CorruptedBinaryPly) {
  const TriMesh mesh = test::icosphere(1);  // 42 vertices, 80 faces
  const std::string path = tmp_path("whole.ply");
  write_mesh(path, mesh);
  const std::string bytes = read_bytes(path);
  // Cut inside the faces: the header's counts still fit, the reader runs out.
  error_for("cut_faces.ply", bytes.substr(0, bytes.size() - 20), "truncated: expected 80 faces, file ends after 78");
  // Cut inside the vertices: the counts no longer fit the file at all.
  error_for("cut_vertices.ply", bytes.substr(0, bytes.size() - 13 * 80 - 100),
            "truncated or corrupt: header claims 42 vertices");
  // A corner count of 2 and a bad index count as corruption too.
  std::string two = bytes;
  two[bytes.size() - 13] = 2;
  error_for("two_corners.ply", two, "face 79 has 2 corners (at least 3 needed)");
}

TEST(ReadErrors, FaceWithTwoCorners) {
  error_for("two.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n2 0 1\n",
            "line 7: face 1 has 2 corners (at least 3 needed)");
  error_for("two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", "line 3: face 0 has 2 corners (at least 3 needed)");
  error_for("zero_corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n0\n", "face 0 has 0 corners");
}

TEST(ReadErrors, NoVerticesOrNoFaces) {
  error_for("no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces");
  error_for("no_vertices.off", "OFF\n0 0 0\n", "no vertices");
  error_for("no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces");
  error_for("no_faces.stl", "solid empty\nendsolid empty\n", "no faces (no facets)");
  error_for("zero_triangles.stl", std::string(80, ' ') + std::string(4, '\0'), "no faces");
}

// ---------------------------------------------------------------------------
// Robustness: every prefix and random corruptions of valid files either read
// as a valid mesh or fail with a message naming the file (ASan checks the rest).

void expect_clean(const std::string& path) {
  try {
    const TriMesh m = read_mesh(path);
    expect_indices_in_range(m);
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

TEST(Robustness, PrefixesAndCorruptionsOfEveryFormat) {
  const TriMesh mesh = test::icosphere(0);
  std::vector<std::pair<std::string, std::string>> files;
  for (const char* ext : {".ply", ".off", ".obj"}) {
    const std::string path = tmp_path(std::string("valid") + ext);
    write_mesh(path, mesh);
    files.emplace_back(ext, read_bytes(path));
  }
  files.emplace_back(".ply", binary_ply(true));
  files.emplace_back(".stl", binary_stl(mesh, "solid"));
  files.emplace_back(".stl", read_bytes(write_file("valid_ascii.stl",
                                                   "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                                   "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n")));
  std::mt19937 rng(99);
  for (std::size_t k = 0; k < files.size(); ++k) {
    const auto& [ext, bytes] = files[k];
    const std::string path = tmp_path("fuzz" + std::to_string(k) + ext);
    for (std::size_t n = 0; n < bytes.size(); n += 1 + n / 64) {
      write_file("fuzz" + std::to_string(k) + ext, bytes.substr(0, n));
      expect_clean(path);
    }
    for (int trial = 0; trial < 150; ++trial) {
      std::string copy = bytes;
      for (int flips = 0; flips < 3; ++flips) copy[rng() % copy.size()] = static_cast<char>(rng() & 0xFF);
      write_file("fuzz" + std::to_string(k) + ext, copy);
      expect_clean(path);
    }
  }
}

}  // namespace
}  // namespace isc
