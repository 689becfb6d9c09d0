// Valid requests whose cost would be minutes or gigabytes: each is either
// fast or refused up front (or within seconds) on one line that says why
// and what to ask for instead (README, "Hardening"). Every run is bounded
// (cli_fixture.h), so that a request the tool does not refuse fails the
// test by its timeout rather than hanging the suite.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "isc/io/mesh_io.h"
#include "support/cli_fixture.h"
#include "support/shapes.h"

namespace isc {
namespace {

/// A UV sphere of `segments` meridians whose first and last rings lie
/// `polar` radians from the poles, the other rings evenly spaced: valid and
/// manifold, but the triangles between the polar rings and the next are
/// slivers (smallest angle about 2π·polar / segments / the ring spacing,
/// 1.6e-5 rad here), and the polar vertices have almost no area.
TriMesh sliver_sphere(int segments, int rings, double polar) {
  std::vector<double> theta = {polar};
  for (int i = 1; i < rings; ++i) theta.push_back(M_PI * i / rings);
  theta.push_back(M_PI - polar);
  const int n_rings = static_cast<int>(theta.size());
  TriMesh m;
  m.V.resize(2 + n_rings * segments, 3);
  m.V.row(0) << 0, 0, 1;
  for (int r = 0; r < n_rings; ++r)
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments;
      m.V.row(1 + r * segments + j) << std::sin(theta[r]) * std::cos(phi), std::sin(theta[r]) * std::sin(phi),
          std::cos(theta[r]);
    }
  const int south = 1 + n_rings * segments;
  m.V.row(south) << 0, 0, -1;
  m.F.resize(2 * segments * n_rings, 3);
  int f = 0;
  auto at = [&](int r, int j) { return 1 + r * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) m.F.row(f++) << 0, at(0, j), at(0, j + 1);
  for (int r = 0; r + 1 < n_rings; ++r)
    for (int j = 0; j < segments; ++j) {
      m.F.row(f++) << at(r, j), at(r + 1, j), at(r + 1, j + 1);
      m.F.row(f++) << at(r, j), at(r + 1, j + 1), at(r, j + 1);
    }
  for (int j = 0; j < segments; ++j) m.F.row(f++) << south, at(n_rings - 1, j + 1), at(n_rings - 1, j);
  return m;
}

/// A refusal: `status`, one line "isc: <prefix>...", holding each of `parts`.
void expect_refusal(const RunResult& r, int status, const std::string& prefix, std::initializer_list<const char*> parts,
                    const std::string& what) {
  EXPECT_EQ(r.status, status) << what << ": " << r.err;
  EXPECT_EQ(lines(r.err), 1) << what << ": " << r.err;
  EXPECT_EQ(r.err.rfind("isc: " + prefix, 0), 0u) << what << ": " << r.err;
  for (const char* part : parts)
    EXPECT_NE(r.err.find(part), std::string::npos) << what << ": '" << part << "' in " << r.err;
}

// 131,072 vertices, described as they are, would take many minutes and
// gigabytes (the spectrum's Lanczos basis and the samples' distance fields
// grow with the vertices); refused after reading, in seconds, naming the
// resampling to ask for. A resampling target beyond the limit is refused
// before the mesh is resampled.
TEST_F(Cli, DescribeRefusesAMeshTooLargeToDescribe) {
  write_mesh(file("big.ply").string(), test::torus(512, 256));
  RunResult r = isc_bounded("describe big.ply --vertices 0 -o out --cache cache");
  expect_refusal(r, 1, "big.ply: ", {"131072 vertices", "--vertices"}, "--vertices 0");
  EXPECT_FALSE(fs::exists(file("out")));
  r = isc_bounded("describe big.ply --vertices 300000 -o out");
  expect_refusal(r, 1, "big.ply: ", {"300000 vertices", "--vertices"}, "--vertices 300000");
  EXPECT_FALSE(fs::exists(file("out")));
  r = isc_bounded("spectrum big.ply --vertices 0");
  expect_refusal(r, 1, "big.ply: ", {"131072 vertices", "--vertices"}, "spectrum --vertices 0");
}

// Subdividing 2562 vertices towards a million makes 2,621,442, and
// collapsing 1.6 million edges back takes minutes: refused before the
// subdivision. One level less (655,362 vertices) is fast enough to run.
TEST_F(Cli, SimplifyRefusesAnUpsamplingThatWouldTakeMinutes) {
  write_mesh(file("s.off").string(), test::icosphere(4));
  RunResult r = isc_bounded("simplify s.off -n 1000000 -o up.ply");
  expect_refusal(r, 1, "s.off: ", {"2621442", "-n"}, "-n 1000000");
  EXPECT_FALSE(fs::exists(file("up.ply")));
  r = isc_bounded("simplify s.off -n 40000 -o up.ply");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE((r.out + r.err).find("(40000 vertices"), std::string::npos) << r.out << r.err;
}

// A valid sphere with slivers around its poles: its tiny polar areas put a
// few entries of the operator's diagonal 10⁵ times above the rest, which
// made the eigensolver's scale estimate far too large and its Lanczos
// iteration restart for minutes. Described as it is, in seconds.
TEST_F(Cli, DescribeOfASliverSphereIsFast) {
  write_mesh(file("sliver.off").string(), sliver_sphere(100, 20, 1e-4));
  const RunResult r = isc_bounded("describe sliver.off --vertices 0 -o out --json", {30});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"rows\": 500"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(file("out/sliver.yml.gz")));
}

// Every time its own field, 10,000 times: 500 × 120,000 cells, minutes and
// gigabytes. A usage error, before any mesh is read.
TEST_F(Cli, DescribeRefusesADescriptorOfTooManyCells) {
  write_mesh(file("s.off").string(), test::icosphere(3));
  const RunResult r = isc_bounded("describe s.off -o out --field all --times log:10000");
  expect_refusal(r, 2, "", {"60000000 cells", "--field mean"}, "log:10000");
  EXPECT_FALSE(fs::exists(file("out")));
}

}  // namespace
}  // namespace isc
