// Hostile inputs through every subcommand that takes them: meshes through
// info, simplify, spectrum, hks, describe and classify; manifests through
// build-bank and compare-metrics; banks through classify and compare-metrics.
//
// Each run is bounded (tests/support/cli_fixture.h, isc_bounded): 20 s of
// wall time and 2 GiB of address space, far above what these small inputs
// need, so a hang or a header whose count is believed fails the test instead
// of blocking CI or swapping. Per input the test states what is right:
//   Refused   every subcommand exits 1 with one stderr line "isc: <file>: ..."
//             and leaves no output (not even a temporary file or an empty folder);
//   Repaired  the mesh is usable after repair: status 0, and a warning naming
//             the file says what was changed;
//   Clean     status 0 and no warning.
// `info` reads a file without repairing it, so it succeeds on every file
// that parses (it reports the problems) and refuses the others.
//
// The inputs are generated here; the crash inputs fuzzing found are kept
// here too (search for "fuzz").

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <zlib.h>

#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "isc/classify/template_bank.h"
#include "isc/io/mesh_io.h"
#include "support/cli_fixture.h"
#include "support/shapes.h"

namespace isc {
namespace {

/// A tiny bank (2 classes, 8 samples, 200 vertices) made with build-bank; it
/// is also the fuzz_bank seed, so classify here costs little per mesh.
const std::string kTinyBank = std::string(ISC_TEST_SOURCE_DIR) + "/fuzz/corpus/fuzz_bank/tiny.yml";

/// Small computation for the subcommands that compute.
const std::string kSmall = " --vertices 200 ";
const std::string kDescribe = " --vertices 200 --samples 20 -k 20 --times log:4 ";

enum class Expect { Refused, Repaired, Clean };

struct MeshCase {
  std::string name;   ///< file name (its extension picks the reader); also the test's name
  std::string bytes;  ///< file content
  bool parses;        ///< `info` succeeds (the file reads; problems are only reported)
  Expect pipeline;    ///< what the computing subcommands must do
  std::string why;    ///< expected substring of the refusal (empty: any)
};

// Names the case in gtest's messages instead of dumping its bytes.
void PrintTo(const MeshCase& c, std::ostream* os) { *os << c.name; }

// --- generators ---------------------------------------------------------------

/// Deterministic pseudo-random bytes (a 64-bit LCG), NUL bytes included.
std::string garbage(std::size_t n, std::uint64_t seed) {
  std::string s(n, '\0');
  for (char& c : s) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    c = static_cast<char>(seed >> 56);
  }
  return s;
}

template <class T>
std::string le(T value) {
  std::string s(sizeof(T), '\0');
  std::memcpy(s.data(), &value, sizeof(T));  // x86-64 and every CI machine here are little-endian
  return s;
}

std::string off_of(const TriMesh& m) {
  std::string s = "OFF\n" + std::to_string(m.V.rows()) + " " + std::to_string(m.F.rows()) + " 0\n";
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    s += std::to_string(m.V(v, 0)) + " " + std::to_string(m.V(v, 1)) + " " + std::to_string(m.V(v, 2)) + "\n";
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    s += "3 " + std::to_string(m.F(f, 0)) + " " + std::to_string(m.F(f, 1)) + " " + std::to_string(m.F(f, 2)) + "\n";
  return s;
}

const char* const kTetraVertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const char* const kTetraFaces = "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
std::string tetra_with(const std::string& vertices, const std::string& faces = kTetraFaces) {
  return "OFF\n4 4 0\n" + vertices + faces;
}

/// A closed n-gonal prism (two n-gon caps, n quads), shifted along x; its
/// vertices numbered from `base` (for several in one file).
void prism(int n, double x, int base, std::string& vertices, std::string& faces, int& nv, int& nf) {
  for (int ring = 0; ring < 2; ++ring)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.14159265358979 * i / n;
      vertices +=
          std::to_string(x + std::cos(a)) + " " + std::to_string(std::sin(a)) + " " + std::to_string(ring * 1.5) + "\n";
    }
  std::string bottom = std::to_string(n), top = std::to_string(n);
  for (int i = 0; i < n; ++i) {
    bottom += " " + std::to_string(base + n - 1 - i);  // outward: clockwise seen from above
    top += " " + std::to_string(base + n + i);
    faces += "4 " + std::to_string(base + i) + " " + std::to_string(base + (i + 1) % n) + " " +
             std::to_string(base + n + (i + 1) % n) + " " + std::to_string(base + n + i) + "\n";
  }
  faces += bottom + "\n" + top + "\n";
  nv += 2 * n;
  nf += n + 2;
}

std::string prisms_off(int from, int to) {
  std::string vertices, faces;
  int nv = 0, nf = 0;
  for (int n = from; n <= to; ++n) prism(n, 3.0 * (n - from), nv, vertices, faces, nv, nf);
  return "OFF\n" + std::to_string(nv) + " " + std::to_string(nf) + " 0\n" + vertices + faces;
}

std::string ply_header(const std::string& format, long long vertices, long long faces,
                       const std::string& list = "uchar int") {
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(faces) +
         "\nproperty list " + list + " vertex_indices\nend_header\n";
}

/// A binary little-endian PLY tetrahedron, with `face3` as its last face's
/// bytes (count and indices) so that a case can corrupt it.
std::string binary_ply_tetra(const std::string& face3, const std::string& list = "uchar int") {
  std::string s = ply_header("binary_little_endian", 4, 4, list);
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& p : v)
    for (float c : p) s += le(c);
  const int f[3][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}};
  for (const auto& t : f) {
    s += le<std::uint8_t>(3);
    for (int i : t) s += le<std::int32_t>(i);
  }
  return s + face3;
}

std::string binary_stl(std::uint32_t claimed, const std::vector<std::array<float, 9>>& triangles) {
  std::string s = std::string(80, ' ') + le(claimed);
  for (const auto& t : triangles) {
    s += std::string(12, '\0');
    for (float c : t) s += le(c);
    s += std::string(2, '\0');
  }
  return s;
}

/// A valid binary PLY sphere (as isc writes it) with bytes in the middle of
/// its face list overwritten by 0xFF: counts of 255 and indices of -1.
std::string corrupted_binary_ply(const fs::path& scratch) {
  write_mesh(scratch.string(), test::icosphere(2));
  std::string s = slurp(scratch);
  fs::remove(scratch);
  const std::size_t body = s.find("end_header\n") + 11;
  const std::size_t faces = body + 3 * 8 * 162;  // after 162 vertices of 3 float64
  for (std::size_t i = faces + (s.size() - faces) / 2; i < faces + (s.size() - faces) / 2 + 40; ++i) s[i] = '\xFF';
  return s;
}

std::vector<MeshCase> mesh_cases() {
  const auto R = Expect::Refused;
  std::vector<MeshCase> c;
  // Nothing, or too little.
  c.push_back({"empty.off", "", false, R, "empty file"});
  c.push_back({"blank.obj", "\n  \n# only a comment\n", false, R, "no vertices"});
  c.push_back({"header_only.ply", "ply\nformat ascii 1.0\nend_header\n", false, R, "no vertex element"});
  c.push_back({"truncated_vertices.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n", false, R, "truncated"});
  c.push_back(
      {"truncated_faces.ply", ply_header("ascii", 4, 4) + kTetraVertices + "3 0 2 1\n3 0 1", false, R, "truncated"});
  c.push_back({"truncated_binary.ply", binary_ply_tetra("").substr(0, 120), false, R, "truncated"});
  c.push_back({"truncated.stl", binary_stl(4, {{0, 0, 0, 1, 0, 0, 0, 1, 0}}), false, R, "truncated"});
  // Binary garbage under each extension.
  for (const char* ext : {"off", "ply", "obj", "stl"})
    c.push_back({std::string("garbage.") + ext, garbage(4096, 7), false, R, ""});
  c.push_back({"garbage_text.obj", "v 1 2\nf 1 2 3\n", false, R, "coordinate"});
  // Headers that lie about the size: refused before anything is reserved.
  c.push_back({"billion_vertices.off", "OFF\n1000000000 1 0\n0 0 0\n", false, R, "header claims"});
  c.push_back({"billion_faces.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", false, R, "header claims"});
  c.push_back({"billion_vertices.ply", ply_header("ascii", 1000000000, 1) + kTetraVertices, false, R, "header claims"});
  c.push_back({"billion_faces_binary.ply", ply_header("binary_little_endian", 3, 1000000000) + std::string(64, '\0'),
               false, R, "header claims"});
  c.push_back({"billion_triangles.stl", binary_stl(1000000000, {{0, 0, 0, 1, 0, 0, 0, 1, 0}}), false, R, "truncated"});
  c.push_back({"billion_corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n", false, R, "corners"});
  c.push_back({"count_overflow.off", "OFF\n99999999999999999999 1 0\n", false, R, "out of range"});
  c.push_back({"negative_count.off", "OFF\n-3 1 0\n", false, R, "negative"});
  c.push_back({"negative_list.ply", binary_ply_tetra("\xFF" + le<std::int32_t>(0), "char int"), false, R,
               "negative list length"});
  // Indices: negative, past the end, past int and past 64 bits.
  c.push_back({"negative_index.off", tetra_with(kTetraVertices, "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 -1 2\n"), false, R,
               "out of range"});
  c.push_back({"index_past_end.off", tetra_with(kTetraVertices, "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 4 2\n"), false, R,
               "out of range"});
  c.push_back({"index_past_int.off", tetra_with(kTetraVertices, "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 4294967296 2\n"), false,
               R, "out of range"});
  c.push_back({"index_overflow.off",
               tetra_with(kTetraVertices, "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 99999999999999999999 2\n"), false, R,
               "out of range"});
  c.push_back({"index_uint_max.ply",
               binary_ply_tetra(
                   le<std::uint8_t>(3) + le<std::uint32_t>(0) + le<std::uint32_t>(0xFFFFFFFFu) + le<std::uint32_t>(2),
                   "uchar uint"),
               false, R, "out of range"});
  c.push_back({"relative_before_first.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9\n", false, R, "before the first"});
  c.push_back({"zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", false, R, "index 0"});
  c.push_back({"forward_index.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n", false, R, "out of range"});
  c.push_back({"corrupted_binary.ply", std::string(), false, R, ""});  // filled in by the test (needs a file)
  // Coordinates.
  c.push_back({"nan.off", tetra_with("0 0 0\n1 0 0\nnan 1 0\n0 0 1\n"), true, R, "NaN"});
  const float kInf = std::numeric_limits<float>::infinity();  // what 1e39 becomes in float32
  c.push_back({"inf.stl",
               binary_stl(4, {{0, 0, 0, 0, 1, 0, 1, 0, 0},
                              {0, 0, 0, 1, 0, 0, 0, 0, kInf},
                              {1, 0, 0, 0, 1, 0, 0, 0, kInf},
                              {0, 0, 0, 0, 0, kInf, 0, 1, 0}}),
               true, R, "infinite"});
  c.push_back({"huge.off", tetra_with("0 0 0\n1e300 0 0\n0 1e300 0\n0 0 1e300\n"), true, R, "outside"});
  c.push_back({"overflowing.off", tetra_with("0 0 0\n1e999 0 0\n0 1 0\n0 0 1\n"), true, R, "infinite"});
  c.push_back({"tiny.off", tetra_with("0 0 0\n1e-300 0 0\n0 1e-300 0\n0 0 1e-300\n"), true, R, "outside"});
  // Degenerate faces only.
  c.push_back(
      {"all_repeated.off", tetra_with(kTetraVertices, "3 0 0 1\n3 1 2 2\n3 3 3 3\n3 0 1 0\n"), true, R, "no faces"});
  c.push_back({"all_collinear.off", tetra_with("0 0 0\n1 0 0\n2 0 0\n3 0 0\n"), true, R, "zero-area"});
  // Small but valid, or repairable.
  c.push_back({"single_triangle.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", true, Expect::Clean, ""});
  {  // five tetrahedra sharing vertex 0: a non-manifold fan, split by repair (the largest piece kept)
    std::string v = "0 0 0\n", f;
    for (int t = 0; t < 5; ++t) {
      const double a = 2 * 3.14159265358979 * t / 5;
      const int b = 1 + 3 * t;
      v += std::to_string(2 * std::cos(a)) + " " + std::to_string(2 * std::sin(a)) + " 0\n";
      v += std::to_string(2 * std::cos(a + 0.4)) + " " + std::to_string(2 * std::sin(a + 0.4)) + " 0\n";
      v += std::to_string(1.5 * std::cos(a + 0.2)) + " " + std::to_string(1.5 * std::sin(a + 0.2)) + " 1\n";
      const std::string p = std::to_string(b), q = std::to_string(b + 1), r = std::to_string(b + 2);
      f += "3 0 " + q + " " + p + "\n3 0 " + p + " " + r + "\n3 0 " + r + " " + q + "\n3 " + p + " " + q + " " + r +
           "\n";
    }
    c.push_back({"nonmanifold_fan.off", "OFF\n16 20 0\n" + v + f, true, Expect::Repaired, ""});
  }
  c.push_back({"disconnected.off", off_of(test::two_spheres()), true, Expect::Repaired, ""});  // the larger kept
  c.push_back({"polygons_3_to_12.off", prisms_off(3, 12), true, Expect::Repaired, ""});        // ten prisms, apart
  c.push_back({"dodecagon_prism.off", prisms_off(12, 12), true, Expect::Clean, ""});
  {  // an open cone of 300 triangles around one apex: edge collapse would take d³ (resample.h)
    const int n = 300;
    std::string v = "0 0 1\n", f;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.14159265358979 * i / n;
      v += std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
      f += "3 0 " + std::to_string(1 + i) + " " + std::to_string(1 + (i + 1) % n) + "\n";
    }
    c.push_back({"cone_valence_300.off", "OFF\n" + std::to_string(n + 1) + " " + std::to_string(n) + " 0\n" + v + f,
                 true, R, "vertex 0 is a corner of 300 triangles"});
  }
  return c;
}

// --- the mesh subcommands -------------------------------------------------------

/// Every subcommand that takes a mesh, with small settings; `M` stands for
/// the mesh. Outputs go into the test's folder.
std::vector<std::string> mesh_commands() {
  return {"info M", "simplify M -n 200 -o out.ply", "spectrum M" + kSmall + "-k 8",
          "hks M" + kSmall + "-k 8 -o hks.ply --csv hks.csv", "describe M" + kDescribe + "-o desc",
          "classify M --no-cache --bank '" + kTinyBank + "'",
          // The same with the cache on, in a folder of the test's own (an
          // entry must never stand in for the intake's refusals).
          "classify M --cache cache --bank '" + kTinyBank + "'"};
}

std::string with_mesh(std::string command, const std::string& mesh) {
  command.replace(command.find(" M"), 2, " " + mesh);
  return command;
}

std::string name_of(const ::testing::TestParamInfo<MeshCase>& info) {
  std::string s = info.param.name;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

class HostileMesh : public Cli, public ::testing::WithParamInterface<MeshCase> {};

/// One stderr line "isc: <file>: ..." or "isc: <file>:<line>: ..." (the file named first).
void expect_one_line_naming(const RunResult& r, const std::string& file, const std::string& command) {
  EXPECT_EQ(lines(r.err), 1) << command << ":\n" << r.err;
  EXPECT_EQ(r.err.rfind("isc: " + file + ":", 0), 0u) << command << ":\n" << r.err;
}

TEST_P(HostileMesh, EverySubcommandRefusesOrCopesWithinBounds) {
  MeshCase c = GetParam();
  if (c.name == "corrupted_binary.ply") c.bytes = corrupted_binary_ply(file("scratch.ply"));
  write_bytes(c.name, c.bytes);
  for (const std::string& command : mesh_commands()) {
    const std::string args = with_mesh(command, c.name);
    const bool info = command.rfind("info", 0) == 0;
    const RunResult r = isc_bounded(args);
    const bool refuse = info ? !c.parses : c.pipeline == Expect::Refused;
    if (refuse) {
      EXPECT_EQ(r.status, 1) << args << ":\n" << r.err;
      expect_one_line_naming(r, c.name, args);
      if (!c.why.empty()) {
        EXPECT_NE(r.err.find(c.why), std::string::npos) << args << ":\n" << r.err;
      }
      EXPECT_EQ(outputs_besides({c.name}), std::vector<std::string>{}) << args;
      continue;
    }
    EXPECT_EQ(r.status, 0) << args << ":\n" << r.err;
    const bool warned = r.err.find("isc: warning: " + c.name + ": ") != std::string::npos;
    if (!info) {
      EXPECT_EQ(warned, c.pipeline == Expect::Repaired) << args << ":\n" << r.err;
    }
    for (const auto& out : outputs_besides({c.name})) fs::remove_all(file(out));
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, HostileMesh, ::testing::ValuesIn(mesh_cases()), name_of);

// A named pipe nobody writes to used to block read_mesh and read_bank in
// open() forever; a folder named like a mesh or a bank is no file either.
TEST_F(Cli, NeedleTrianglesAreRefusedByGeodesicsWithOneLine) {
  // A tetrahedron 1e6 long and 1e-6 thin (angles of 1e-12 rad): the
  // spectrum works, but CGAL's heat method flipped edges forever on it and
  // its exact shortest paths crashed on such meshes. Everything that needs
  // geodesics must refuse it, naming the file, in one line, leaving nothing.
  write_bytes("needle.off", tetra_with("0 0 0\n1e6 0 0\n0 1e-6 0\n0 0 1e-6\n"));
  for (const std::string& command :
       {std::string("describe M --vertices 0 --samples 3 -k 3 --times log:4 -o desc"),
        "describe M" + kDescribe + "-o desc", "describe M" + kDescribe + "--geodesic exact -o desc",
        "classify M --no-cache --bank '" + kTinyBank + "'"}) {
    const std::string args = with_mesh(command, "needle.off");
    const RunResult r = isc_bounded(args);
    EXPECT_EQ(r.status, 1) << args << ":\n" << r.err;
    expect_one_line_naming(r, "needle.off", args);
    EXPECT_NE(r.err.find("nearly degenerate"), std::string::npos) << args << ":\n" << r.err;
    EXPECT_EQ(outputs_besides({"needle.off"}), std::vector<std::string>{}) << args;
  }
}

TEST_F(Cli, NamedPipesAndFoldersAreRefusedWithoutHanging) {
  ASSERT_EQ(::mkfifo(file("pipe.off").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo(file("pipe.yml").c_str(), 0600), 0);
  fs::create_directory(file("folder.off"));
  fs::create_directory(file("folder.yml"));
  write_mesh(file("a.off").string(), test::icosphere(2));
  for (const std::string mesh : {"pipe.off", "folder.off"})
    for (const std::string& command : mesh_commands()) {
      const std::string args = with_mesh(command, mesh);
      const RunResult r = isc_bounded(args, {10});
      EXPECT_EQ(r.status, 1) << args << ":\n" << r.err;
      expect_one_line_naming(r, mesh, args);
    }
  for (const std::string bank : {"pipe.yml", "folder.yml"}) {
    const std::string args = "classify a.off --no-cache --bank " + bank;
    const RunResult r = isc_bounded(args, {10});
    EXPECT_EQ(r.status, 1) << args << ":\n" << r.err;
    expect_one_line_naming(r, bank, args);
  }
  EXPECT_EQ(outputs_besides({"pipe.off", "pipe.yml", "folder.off", "folder.yml", "a.off"}), std::vector<std::string>{});
}

// A device never ends (/dev/zero) and a huge file of NUL bytes used to be
// read whole before its first byte was judged; a file name with a line
// break must still give one line.
TEST_F(Cli, DevicesHugeBinaryTextAndLineBreaksInNamesStayOneLineAndQuick) {
  fs::create_symlink("/dev/zero", file("zero.off"));
  fs::create_symlink("/dev/urandom", file("random.stl"));
  {  // 3 GiB of NUL bytes, stored sparse: nothing on disk
    std::ofstream(file("sparse.off")) << "";
    fs::resize_file(file("sparse.off"), std::uintmax_t{3} << 30);
    std::ofstream(file("sparse.obj")) << "";
    fs::resize_file(file("sparse.obj"), std::uintmax_t{3} << 30);
    std::ofstream(file("sparse.stl")) << "";
    fs::resize_file(file("sparse.stl"), std::uintmax_t{3} << 30);
  }
  write_bytes("line\nbreak.off", "OFF\n3 1 0\n0 0 0\n");
  const struct {
    std::string mesh, why;
  } cases[] = {{"zero.off", "not a regular file or pipe"},
               {"random.stl", "not a regular file or pipe"},
               {"sparse.off", "unexpected NUL byte"},
               {"sparse.obj", "unexpected NUL byte"},
               {"sparse.stl", "no faces (binary STL with 0 triangles)"},
               {"line\nbreak.off", "truncated"}};
  for (const auto& c : cases)
    for (const std::string& command : mesh_commands()) {
      const std::string args = with_mesh(command, "'" + c.mesh + "'");
      const RunResult r = isc_bounded(args, {10});
      EXPECT_EQ(r.status, 1) << args << ":\n" << r.err;
      EXPECT_EQ(lines(r.err), 1) << args << ":\n" << r.err;
      std::string named = c.mesh;
      if (const auto at = named.find('\n'); at != std::string::npos) named.replace(at, 1, "\\n");  // escaped
      EXPECT_EQ(r.err.rfind("isc: " + named + ": ", 0), 0u) << args << ":\n" << r.err;
      EXPECT_NE(r.err.find(c.why), std::string::npos) << args << ":\n" << r.err;
    }
  EXPECT_EQ(outputs_besides({"zero.off", "random.stl", "sparse.off", "sparse.obj", "sparse.stl", "line\nbreak.off"}),
            std::vector<std::string>{});
}

// A destination that cannot be written is refused before any work, so that
// no other output of the run is left behind.
TEST_F(Cli, BadDestinationsAreRefusedBeforeAnythingIsWritten) {
  write_mesh(file("a.off").string(), test::icosphere(2));
  write_mesh(file("b.off").string(), test::icosphere(2));
  write_bytes("two.csv", "file,class\na.off,sphere\nb.off,sphere\n");
  fs::create_directory(file("folder"));
  write_bytes("plain", "a file where a folder should be\n");
  const struct {
    std::string args, named;
  } cases[] = {
      {"match a.off b.off -o folder --ply out.ply" + kDescribe + "--order sampling --method assignment", "folder"},
      {"match a.off b.off -o out.csv --ply folder" + kDescribe + "--order sampling --method assignment", "folder"},
      {"match a.off b.off -o folder --ply out.ply --vertices 200", "folder"},
      {"match a.off b.off -o out.csv --ply folder --vertices 200", "folder"},
      {"hks a.off -o out.ply --csv folder" + kSmall + "-k 10", "folder"},
      {"simplify a.off -o folder" + kSmall, "folder"},
      {"simplify a.off -o nowhere/out.ply" + kSmall, "nowhere/out.ply"},
      {"build-bank two.csv -o out.yml.gz --png plain --no-cache" + kDescribe, "plain"},
      {"build-bank two.csv -o folder --no-cache" + kDescribe, "folder"},
      {"compare-metrics --loo two.csv --predictions out.csv --plot plain/sub --no-cache" + kDescribe, "plain/sub"},
      {"compare-metrics --loo two.csv --predictions folder --plot out --no-cache" + kDescribe, "folder"},
      {"evaluate-matches two.csv --plot folder" + kDescribe + "--order sampling --method assignment", "folder"},
      {"evaluate-matches two.csv --plot folder --vertices 200", "folder"},
  };
  for (const auto& c : cases) {
    const RunResult r = isc_bounded(c.args, {10});
    EXPECT_EQ(r.status, 1) << c.args << ":\n" << r.err;
    expect_one_line_naming(r, c.named, c.args);
    EXPECT_EQ(outputs_besides({"a.off", "b.off", "two.csv", "folder", "plain"}), std::vector<std::string>{}) << c.args;
    EXPECT_TRUE(fs::is_empty(file("folder"))) << c.args;
  }
  // Two options naming one file: a usage error.
  for (const std::string& args : {"hks a.off -o out.ply --csv ./out.ply" + kSmall + "-k 10",
                                  std::string("match a.off b.off -o out.ply --ply out.ply --vertices 200")}) {
    const RunResult r = isc_bounded(args, {10});
    EXPECT_EQ(r.status, 2) << args << ":\n" << r.err;
    EXPECT_NE(r.err.find("name the same file"), std::string::npos) << args << ":\n" << r.err;
    EXPECT_FALSE(fs::exists(file("out.ply"))) << args;
  }
}

// --- manifests -------------------------------------------------------------------

class HostileManifest : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    write_mesh(file("a.off").string(), test::icosphere(2));
    write_mesh(file("b.off").string(), test::torus(24, 12));
    write_bytes("junk.off", garbage(2048, 11));
  }
  /// Every subcommand that takes a manifest (`M`).
  static std::vector<std::string> commands() {
    return {"build-bank M -o bank.yml.gz" + kDescribe + "--no-cache",
            "compare-metrics --loo M" + kDescribe + "--no-cache",
            "compare-metrics --bank '" + kTinyBank + "' --test M --no-cache"};
  }
  static std::string with(std::string command, const std::string& manifest) {
    command.replace(command.find(" M"), 2, " " + manifest);
    return command;
  }
};

TEST_F(HostileManifest, MalformedManifestsAreRefusedWithOneLineAndNoOutput) {
  const struct {
    std::string name, text, why;
  } cases[] = {
      {"empty.csv", "", "empty manifest"},
      {"garbage.csv", garbage(3000, 5), ""},
      {"header_only.csv", "file,class\n", "lists no meshes"},
      {"missing.csv", "file,class\na.off,sphere\nnope.off,torus\n", "does not exist"},
      {"duplicated.csv", "file,class\na.off,sphere\nb.off,torus\n./a.off,sphere\n", "listed twice"},
      {"folder.csv", "file,class\na.off,sphere\n.,torus\n", "mesh file '.' is a folder, not a mesh file"},
      {"dangling.csv", "file,class\na.off,sphere\nlink.off,torus\n", "mesh file 'link.off' is a link to nothing"},
      {"device.csv", "file,class\na.off,sphere\n/dev/null,torus\n", "mesh file '/dev/null' is not a regular file"},
      {"quote.csv", "file,class\n\"a.off,sphere\n", "unterminated quote"},
      {"short_row.csv", "file,class,pose\na.off,sphere\n", "expected 3 fields"},
  };
  fs::create_symlink("nowhere.off", file("link.off"));
  fs::create_symlink("/dev/zero", file("zero.csv"));
  ASSERT_EQ(::mkfifo(file("pipe.csv").c_str(), 0600), 0);
  for (const auto& [name, why] :
       {std::pair<std::string, std::string>{"zero.csv", "not a regular file or pipe"}, {"pipe.csv", "empty manifest"}})
    for (const auto& command : commands()) {
      const std::string args = with(command, name);
      const RunResult r = isc_bounded(args);
      EXPECT_EQ(r.status, 1) << args << ":\n" << r.err;
      expect_one_line_naming(r, name, args);
      EXPECT_NE(r.err.find(why), std::string::npos) << args << ":\n" << r.err;
    }
  for (const auto& c : cases) {
    write_bytes(c.name, c.text);
    for (const auto& command : commands()) {
      const std::string args = with(command, c.name);
      const RunResult r = isc_bounded(args);
      EXPECT_EQ(r.status, 1) << args << ":\n" << r.err;
      expect_one_line_naming(r, c.name, args);
      if (!c.why.empty()) {
        EXPECT_NE(r.err.find(c.why), std::string::npos) << args << ":\n" << r.err;
      }
      EXPECT_FALSE(fs::exists(file("bank.yml.gz"))) << args;
    }
  }
}

TEST_F(HostileManifest, AnUnreadableMeshFailsAloneAndTheRunEndsWithStatusOne) {
  // Batch semantics: the others are described and reported on, the run says
  // how many failed. build-bank writes no bank then, unless --skip-failed.
  write_bytes("some.csv", "file,class\na.off,sphere\njunk.off,torus\nb.off,torus\n");
  for (const auto& command : commands()) {
    const std::string args = with(command, "some.csv");
    const RunResult r = isc_bounded(args);
    EXPECT_EQ(r.status, 1) << args << ":\n" << r.err;
    EXPECT_NE(r.err.find("isc: junk.off: "), std::string::npos) << args << ":\n" << r.err;
    EXPECT_NE(r.err.find("1 of 3 meshes failed"), std::string::npos) << args << ":\n" << r.err;
  }
  // A bank short of a member is only written on request.
  EXPECT_FALSE(fs::exists(file("bank.yml.gz")));
  const std::string skip = with(commands().front(), "some.csv") + " --skip-failed";
  RunResult built = isc_bounded(skip);
  EXPECT_EQ(built.status, 1) << skip << ":\n" << built.err;
  EXPECT_NE(built.err.find("1 of 3 meshes failed; the bank was built from the others"), std::string::npos) << built.err;
  EXPECT_NE(built.err.find("from 2 meshes)"), std::string::npos) << built.err;
  EXPECT_TRUE(fs::exists(file("bank.yml.gz")));
  // The same for meshes given on the command line.
  RunResult r = isc_bounded("classify a.off junk.off b.off --no-cache --bank '" + kTinyBank + "'");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.out.find("a.off: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("b.off: "), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("isc: junk.off: "), std::string::npos) << r.err;
  r = isc_bounded("describe a.off junk.off b.off -o desc" + kDescribe);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("isc: junk.off: "), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(file("desc/a.yml.gz")));
  EXPECT_TRUE(fs::exists(file("desc/b.yml.gz")));
  EXPECT_FALSE(fs::exists(file("desc/junk.yml.gz")));
}

TEST_F(HostileManifest, WhenEveryMeshFailsNothingIsWrittenAndOneLineSaysWhy) {
  write_bytes("only_junk.csv", "file,class\njunk.off,torus\n");
  for (const auto& command : commands()) {
    const std::string args = with(command, "only_junk.csv");
    const RunResult r = isc_bounded(args);
    EXPECT_EQ(r.status, 1) << args << ":\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << args << ":\n" << r.err;
    EXPECT_NE(r.err.find("isc: junk.off: "), std::string::npos) << args << ":\n" << r.err;
    EXPECT_FALSE(fs::exists(file("bank.yml.gz"))) << args;
  }
}

// --- banks ------------------------------------------------------------------------

TEST_F(Cli, HostileBanksAreRefusedWithOneLineWithinBounds) {
  write_mesh(file("a.off").string(), test::icosphere(2));
  write_bytes("test.csv", "file,class\na.off,sphere\n");
  const std::string text = slurp(kTinyBank);
  ASSERT_FALSE(text.empty()) << kTinyBank;
  std::vector<std::pair<std::string, std::string>> banks = {
      {"empty.yml", ""},
      {"garbage.yml", garbage(4096, 3)},
      {"garbage.yml.gz", garbage(4096, 4)},
      {"not_a_bank.yml", "%YAML:1.0\n---\nformat: isc-descriptor-1\n"},
  };
  for (const double cut : {0.05, 0.3, 0.6, 0.95, 0.999})
    banks.emplace_back("cut" + std::to_string(static_cast<int>(cut * 1000)) + ".yml",
                       text.substr(0, static_cast<std::size_t>(static_cast<double>(text.size()) * cut)));
  {  // one value changed: the checksum no longer matches
    std::string tampered = text;
    const auto digit = tampered.find_first_of("123456789", tampered.find("data: ["));
    tampered[digit] = tampered[digit] == '9' ? '8' : static_cast<char>(tampered[digit] + 1);
    banks.emplace_back("tampered.yml", tampered);
  }
  {  // a template that claims to be 100000 × 100000 (40 GB): refused without allocating it
    std::string huge = text;
    const auto rows = huge.find("rows: ", huge.find("matrix:"));
    const auto cols = huge.find("cols: ", rows);
    huge.replace(cols + 6, huge.find('\n', cols) - cols - 6, "100000");
    huge.replace(rows + 6, huge.find('\n', rows) - rows - 6, "100000");
    banks.emplace_back("huge_matrix.yml", huge);
  }
  {  // a bank written as gzip, then cut short
    const fs::path gz = file("whole.yml.gz");
    // OpenCV compresses by extension; build-bank is not needed for that:
    // copying the text through `gzip` keeps the test free of zlib code.
    ASSERT_EQ(std::system(("gzip -c '" + kTinyBank + "' > '" + gz.string() + "'").c_str()), 0);
    const std::string bytes = slurp(gz);
    fs::remove(gz);
    banks.emplace_back("cut.yml.gz", bytes.substr(0, bytes.size() / 2));
    // and under a name without .gz, which read_bank inflates itself
    banks.emplace_back("cut_gzip.yml", bytes.substr(0, bytes.size() / 2));
  }
  {  // Forged banks: sound checksums (write_bank computes them), options out of
     // the command line's ranges or not matching the templates. Each once hung,
     // ran out of memory without naming the bank, or blamed the query mesh.
    const TemplateBank tiny = read_bank(kTinyBank);
    const std::vector<std::pair<std::string, void (*)(TemplateBank&)>> forgeries = {
        {"forged_vertices_huge.yml", [](TemplateBank& b) { b.vertices = 2147483647; }},
        {"forged_vertices_3.yml", [](TemplateBank& b) { b.vertices = 3; }},
        {"forged_angular_bins_huge.yml", [](TemplateBank& b) { b.options.angular_bins = 100000000; }},
        {"forged_hks_count_neg.yml", [](TemplateBank& b) { b.options.hks.count = -5; }},
        {"forged_time_index_huge.yml",
         [](TemplateBank& b) {
           b.options.field = FieldMode::Single;
           b.options.time_index = 1000;
         }},
        {"forged_angular_bins_5.yml", [](TemplateBank& b) { b.options.angular_bins = 5; }},
        {"forged_field_all.yml", [](TemplateBank& b) { b.options.field = FieldMode::AllTimes; }},
    };
    for (const auto& [name, edit] : forgeries) {
      TemplateBank bank = tiny;
      edit(bank);
      const fs::path p = file("forging.yml");
      write_bank(p.string(), bank);
      banks.emplace_back(name, slurp(p));
      fs::remove(p);
    }
  }
  // Inputs the bank fuzzer or the adversarial run crashed on (a standard
  // exception out of OpenCV's parser, once reported as "internal error"
  // without the file's name; brackets nested 50 000 deep, a stack overflow).
  for (const auto& e : fs::directory_iterator(fs::path(ISC_TEST_SOURCE_DIR) / "fuzz/regressions/fuzz_bank"))
    banks.emplace_back("fuzz_" + e.path().filename().string(), slurp(e.path()));
  for (const auto& [name, bytes] : banks) {
    write_bytes(name, bytes);
    for (const std::string& args : {"classify a.off --no-cache --bank " + name,
                                    "compare-metrics --no-cache --bank " + name + " --test test.csv"}) {
      const RunResult r = isc_bounded(args);
      EXPECT_EQ(r.status, 1) << args << ":\n" << r.err;
      expect_one_line_naming(r, name, args);
      EXPECT_TRUE(r.out.empty()) << args;
    }
    fs::remove(file(name));
    EXPECT_EQ(outputs_besides({"a.off", "test.csv"}), std::vector<std::string>{}) << name;
  }
}

// A binary bank's header says how large its payload inflates. A few kB that
// claimed 1 GiB were believed: 1 GiB was allocated and zeroed before the
// stream was read (26 s and 1.06 GB resident under the 2 GiB bound), and
// under a smaller bound the run said "isc: out of memory", naming no file.
// Now a claim beyond what the stream can inflate to (1032:1) is refused at
// once, whatever the memory.
TEST_F(Cli, BankSizesAreBoundedByWhatTheFileCanHold) {
  write_mesh(file("a.off").string(), test::icosphere(2));
  const Bounds small{20, 256LL << 10};  // 256 MiB of address space
  const std::string tiny = slurp(std::string(ISC_TEST_SOURCE_DIR) + "/fuzz/corpus/fuzz_bank/tiny.iscbank");
  ASSERT_GT(tiny.size(), 32u);
  const auto with_size = [](std::string bytes, std::uint64_t size) {
    std::memcpy(bytes.data() + 16, &size, 8);  // the payload size (bank_binary.h)
    return bytes;
  };
  for (const Bounds& bounds : {Bounds{}, small}) {
    write_bytes("claim.iscbank", with_size(tiny, std::uint64_t{1} << 30));
    const auto start = std::chrono::steady_clock::now();
    const RunResult r = isc_bounded("classify a.off --no-cache --bank claim.iscbank", bounds);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 1) << r.err;
    expect_one_line_naming(r, "claim.iscbank", "classify");
    EXPECT_NE(r.err.find("compressed bytes can hold"), std::string::npos) << r.err;
    EXPECT_LT(seconds, 5.0);
  }
}

// A stream that really inflates past the memory there is (a quarter MiB that
// makes 256 MiB of zeros, under 256 MiB of address space) runs out naming
// the bank and the stage, where it said "isc: out of memory".
TEST_F(Cli, RunningOutOfMemoryReadingABankNamesTheBank) {
  write_mesh(file("a.off").string(), test::icosphere(2));
  const Bounds small{20, 256LL << 10};  // isc itself needs less than 128 MiB
  const std::string tiny = slurp(std::string(ISC_TEST_SOURCE_DIR) + "/fuzz/corpus/fuzz_bank/tiny.iscbank");
  ASSERT_GT(tiny.size(), 32u);
#ifdef ISC_TEST_SANITIZED
  // AddressSanitizer's operator new reports a failed allocation and ends the
  // process, allocator_may_return_null or not (clang 14): no bad_alloc to name.
  GTEST_SKIP() << "running out of memory is fatal under AddressSanitizer";
#endif
  // 256 MiB of zeros, deflated: a sound stream whose size the header tells truly.
  const std::uint64_t size = std::uint64_t{256} << 20;
  std::string stream(std::size_t{1} << 20, '\0');
  {
    z_stream z{};
    ASSERT_EQ(deflateInit(&z, Z_BEST_COMPRESSION), Z_OK);
    const std::string zeros(std::size_t{1} << 20, '\0');
    z.next_out = reinterpret_cast<Bytef*>(stream.data());
    z.avail_out = static_cast<uInt>(stream.size());
    for (std::uint64_t done = 0; done < size; done += zeros.size()) {
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(zeros.data()));
      z.avail_in = static_cast<uInt>(zeros.size());
      ASSERT_EQ(deflate(&z, done + zeros.size() < size ? Z_NO_FLUSH : Z_FINISH),
                done + zeros.size() < size ? Z_OK : Z_STREAM_END);
      ASSERT_EQ(z.avail_in, 0u);
    }
    stream.resize(z.total_out);
    deflateEnd(&z);
  }
  ASSERT_LE(size, 1032 * stream.size());
  std::string head = tiny.substr(0, 32);
  std::memcpy(head.data() + 16, &size, 8);
  write_bytes("zeros.iscbank", head + stream);
  const RunResult r = isc_bounded("classify a.off --no-cache --bank zeros.iscbank", small);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "isc: zeros.iscbank: out of memory reading the bank\n");
}

}  // namespace
}  // namespace isc
