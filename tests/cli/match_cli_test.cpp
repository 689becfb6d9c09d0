// End-to-end tests of `isc match` and `isc evaluate-matches`: output
// formats, vertex ids valid in both inputs, one-line errors with the right
// exit status, no output left behind on failure.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "isc/io/mesh_io.h"
#include "support/cli_fixture.h"
#include "support/match_csv.h"
#include "support/shapes.h"

namespace isc {
namespace {

// Small and quick: the meshes as they are, 100 samples, 60 eigenpairs.
const std::string kQuick = " --vertices 0 --samples 100 -k 60 --threads 2 --method assignment";
// The default method on the meshes as they are.
const std::string kDense = " --vertices 0 --threads 2";

class MatchCli : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    mesh_ = test::bumpy_torus(30, 20);
    write_mesh(file("a.off").string(), mesh_);
    write_mesh(file("b.off").string(), test::renumber(mesh_, 3, &perm_));
  }
  TriMesh mesh_;
  std::vector<int> perm_;  // perm_[id in a] = id in b
};

TEST_F(MatchCli, CsvPairsAreValidIdsCheapestFirstAndTrue) {
  // --dense: every vertex a row, so every true partner is among B's rows.
  const RunResult r = isc("match a.off b.off -o m.csv --ply both.ply --dense" + kQuick);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const std::vector<test::MatchRow> rows = test::read_match_csv(slurp(file("m.csv")));
  ASSERT_EQ(rows.size(), 600u);
  std::set<int> as, bs;
  int truth = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_GE(rows[k].a, 0);
    EXPECT_LT(rows[k].a, mesh_.V.rows());
    EXPECT_GE(rows[k].b, 0);
    EXPECT_LT(rows[k].b, mesh_.V.rows());
    EXPECT_TRUE(as.insert(rows[k].a).second);
    EXPECT_TRUE(bs.insert(rows[k].b).second);
    EXPECT_GE(rows[k].cost, 0.0);
    EXPECT_LE(rows[k].cost, 1.0);
    if (k > 0) {
      EXPECT_LE(rows[k - 1].cost, rows[k].cost);
    }
    truth += perm_[static_cast<std::size_t>(rows[k].a)] == rows[k].b;
  }
  // Measured: 600 of 600, here and for renumbering seeds 2, 5 and 11. (With
  // seeds 1 and 4, 445: a few descriptor rows move with the numbering, and
  // the torus's half-turn twins tie with their partners, as
  // correspondence_test's MatchMeshes counts.)
  EXPECT_EQ(truth, 600) << "of 600 pairs on the true partner";
  // Both meshes side by side, one vertex colour each.
  const TriMesh both = read_mesh(file("both.ply").string());
  EXPECT_EQ(both.V.rows(), 2 * mesh_.V.rows());
  EXPECT_EQ(both.F.rows(), 2 * mesh_.F.rows());
}

TEST_F(MatchCli, TopAndJson) {
  const RunResult csv = isc("match a.off b.off --top 7" + kQuick);
  ASSERT_EQ(csv.status, 0) << csv.err;
  const std::vector<test::MatchRow> rows = test::read_match_csv(csv.out);
  ASSERT_EQ(rows.size(), 7u);
  const RunResult r = isc("match a.off b.off --top 7 --json" + kQuick);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["a"], "a.off");
  EXPECT_EQ(j["b"], "b.off");
  EXPECT_EQ(j["pairs"], 100);
  ASSERT_EQ(j["matches"].size(), 7u);
  double sum = 0.0;
  for (std::size_t k = 0; k < 7; ++k) {
    EXPECT_EQ(j["matches"][k]["a"], rows[k].a);
    EXPECT_EQ(j["matches"][k]["b"], rows[k].b);
    sum += j["matches"][k]["cost"].get<double>();
  }
  EXPECT_GE(j["total_cost"].get<double>(), sum);
}

TEST_F(MatchCli, BadInputIsOneLineWithStatusOneAndLeavesNoOutput) {
  write_text("bad.off", "OFF\n10 1 0\n0 0 0\n");
  for (const std::string& args :
       {"match a.off bad.off -o m.csv --ply p.ply" + kQuick, "match missing.off a.off -o m.csv" + kQuick,
        "match a.off bad.off -o m.csv --ply p.ply" + kDense, "match missing.off a.off -o m.csv" + kDense}) {
    const RunResult r = isc(args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("isc: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(".off"), std::string::npos) << r.err;
  }
  // More samples than the mesh has vertices.
  const RunResult r = isc("match a.off b.off -o m.csv --vertices 0 --samples 5000 -k 20 --method assignment");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(outputs_besides({"a.off", "b.off", "bad.off"}), std::vector<std::string>{});
}

TEST_F(MatchCli, UsageErrorsExitWithStatusTwo) {
  for (const char* args :
       {"match a.off", "match a.off b.off --order sorted --method assignment", "match a.off b.off --top 0",
        "match a.off b.off --ply out.off", "match a.off b.off --quantiles 10", "evaluate-matches",
        "evaluate-matches m.csv --order sorted --method assignment", "match a.off b.off --method nearest",
        "match a.off b.off --basis 1", "match a.off b.off --basis 10,50", "match a.off b.off --select-at 130",
        "evaluate-matches m.csv --zoomout-step 0"}) {
    const RunResult r = isc(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
  }
  EXPECT_EQ(outputs_besides({"a.off", "b.off"}), std::vector<std::string>{});
}

TEST_F(MatchCli, TheDescriptorOptionsBelongToTheAssignment) {
  for (const char* option : {"--samples 100", "--radii 0.1,0.2", "-k 40", "--dense", "--order canonical"}) {
    const RunResult r = isc(std::string("match a.off b.off ") + option);
    EXPECT_EQ(r.status, 2) << option;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("applies to --method assignment only"), std::string::npos) << r.err;
  }
}

TEST_F(MatchCli, DenseMapHasARowPerInputVertexInOrderAndFindsTheRenumbering) {
  // The egg: its one symmetry is a mirror, which the map must not take.
  mesh_ = test::mirror_symmetric_egg();
  write_mesh(file("a.off").string(), mesh_);
  write_mesh(file("b.off").string(), test::renumber(test::rigid_motion(mesh_, 8, 3.0), 3, &perm_));
  const RunResult r = isc("match a.off b.off -o m.csv --ply both.ply" + kDense);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const std::vector<test::MatchRow> rows = test::read_match_csv(slurp(file("m.csv")));
  ASSERT_EQ(rows.size(), mesh_.num_vertices());
  std::size_t exact = 0, near = 0;
  const double spacing = std::sqrt(surface_area(mesh_) / static_cast<double>(mesh_.num_vertices()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].a, static_cast<int>(i));
    ASSERT_GE(rows[i].b, 0);
    ASSERT_LT(rows[i].b, static_cast<int>(mesh_.num_vertices()));
    EXPECT_GE(rows[i].cost, 0.0);
    exact += rows[i].b == perm_[i];
    // Where B's vertex lies in A's frame (b.off is a moved, renumbered copy).
    const auto it = std::find(perm_.begin(), perm_.end(), rows[i].b);
    near += (mesh_.V.row(it - perm_.begin()) - mesh_.V.row(static_cast<Eigen::Index>(i))).norm() < 2.0 * spacing;
  }
  // The same surface moved, scaled and renumbered: nearly every vertex
  // finds itself, none its mirror image.
  EXPECT_GE(static_cast<double>(exact) / rows.size(), 0.6) << exact;
  EXPECT_GE(static_cast<double>(near) / rows.size(), 0.95) << near;
  // The picture: both meshes, every vertex coloured.
  const TriMesh both = read_mesh(file("both.ply").string());
  EXPECT_EQ(both.num_vertices(), 2 * mesh_.num_vertices());

  const RunResult top = isc("match a.off b.off --top 5 --json" + kDense);
  ASSERT_EQ(top.status, 0) << top.err;
  const auto j = nlohmann::json::parse(top.out);
  EXPECT_EQ(j["method"], "fmap");
  EXPECT_EQ(j["pairs"], mesh_.num_vertices());
  ASSERT_EQ(j["matches"].size(), 5u);
  for (std::size_t k = 1; k < 5; ++k)
    EXPECT_LE(j["matches"][k - 1]["cost"].get<double>(), j["matches"][k]["cost"].get<double>());
}

TEST_F(MatchCli, EvaluateReportsTheCurveAgainstChance) {
  write_text("m.csv", "file,class\na.off,torus\nb.off,torus\n");
  // b.off is renumbered, so give evaluate-matches copies sharing a's numbering.
  write_mesh(file("c.off").string(), test::rigid_motion(mesh_, 5, 2.0));
  write_text("m.csv", "file,class\na.off,torus\nc.off,torus\n");
  const RunResult r = isc("evaluate-matches m.csv --json --plot curve.png" + kQuick);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["thresholds"].size(), 26u);
  ASSERT_EQ(j["curve"].size(), 26u);
  ASSERT_EQ(j["chance"].size(), 26u);
  EXPECT_EQ(j["matches"], 100);
  ASSERT_EQ(j["pairs"].size(), 1u);
  EXPECT_EQ(j["pairs"][0]["a"].get<std::string>().find("a.off") != std::string::npos, true);
  for (std::size_t k = 1; k < 26; ++k) EXPECT_GE(j["curve"][k].get<double>(), j["curve"][k - 1].get<double>());
  // A rigid copy at twice the size: far above chance (measured: 37% exact,
  // curve mean 0.49 against 0.08; the torus's near-symmetries take the rest).
  EXPECT_GE(j["curve"][0].get<double>(), 0.25);
  EXPECT_GT(j["mean"].get<double>(), 3.0 * j["chance_mean"].get<double>());
  EXPECT_GT(fs::file_size(file("curve.png")), 1000u);
  EXPECT_EQ(slurp(file("curve.png")).substr(1, 3), "PNG");

  const RunResult text = isc("evaluate-matches m.csv" + kQuick);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("0.25\t"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("chance"), std::string::npos);

  // The default, dense: every vertex of A scored, or a seeded sample.
  const RunResult dense = isc("evaluate-matches m.csv --json" + kDense);
  ASSERT_EQ(dense.status, 0) << dense.err;
  const auto d = nlohmann::json::parse(dense.out);
  EXPECT_EQ(d["method"], "fmap");
  EXPECT_EQ(d["matches"], mesh_.num_vertices());
  EXPECT_GE(d["curve"][25].get<double>(), 0.95);  // within 0.25 √area
  EXPECT_LE(d["mean_error"].get<double>(), 0.05);
  const RunResult sampled = isc("evaluate-matches m.csv --json --error-samples 50" + kDense);
  ASSERT_EQ(sampled.status, 0) << sampled.err;
  EXPECT_EQ(nlohmann::json::parse(sampled.out)["matches"], 50);
}

TEST_F(MatchCli, EvaluateRefusesManifestsWithoutPairsOrSharedNumbering) {
  write_text("single.csv", "file,class\na.off,torus\nb.off,other\n");
  RunResult r = isc("evaluate-matches single.csv --plot p.png" + kQuick);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  write_mesh(file("small.off").string(), test::icosphere(2));  // 162 vertices: no partner for most ids
  // Either order: with the smaller mesh first every id had a partner, and
  // meaningless numbers came out with status 0.
  write_text("mixed.csv", "file,class\na.off,x\nsmall.off,x\n");
  write_text("mixed2.csv", "file,class\nsmall.off,x\na.off,x\n");
  for (const char* manifest : {"mixed.csv", "mixed2.csv"}) {
    r = isc(std::string("evaluate-matches ") + manifest + " --plot p.png" + kQuick);
    EXPECT_EQ(r.status, 1) << manifest << ": " << r.err;
    EXPECT_NE(r.err.find("vertex numbering"), std::string::npos) << r.err;
  }
  EXPECT_EQ(outputs_besides({"a.off", "b.off", "single.csv", "small.off", "mixed.csv", "mixed2.csv"}),
            std::vector<std::string>{});
}

}  // namespace
}  // namespace isc
