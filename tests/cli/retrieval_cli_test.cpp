// End-to-end tests of evaluate-retrieval: its measures agree with
// compare-metrics' leave-one-out, the distance matrix and the curve are
// written together, options are taken from the bank, usage errors exit 2,
// and a mesh that fails leaves the others measured (exit 1).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "isc/io/mesh_io.h"
#include "support/cli_fixture.h"
#include "support/shapes.h"

namespace isc {
// Named, not anonymous: the stage's test files are compiled as one unity
// source (tests/CMakeLists.txt), and other files define some of these names.
namespace retrieval_cli_test {

const std::string kFast = " --vertices 0 --samples 60 -k 40 --times log:4 --field all --quantiles 20 ";

class RetrievalCli : public Cli {
 protected:
  /// Three classes (spheres, tori, thin tori) of 3 meshes each, and a bank
  /// built from them with the fast parameters.
  void SetUp() override {
    Cli::SetUp();
    std::string manifest = "file,class\n";
    for (int i = 0; i < 3; ++i) {
      const auto s = static_cast<unsigned>(i);
      write_mesh(file("sphere" + std::to_string(i) + ".off").string(),
                 test::rigid_motion(test::icosphere(3), 10u + s, 1.0 + 0.5 * i));
      write_mesh(file("torus" + std::to_string(i) + ".off").string(),
                 test::rigid_motion(test::torus(36 + 2 * i, 18, 1.0, 0.35), 20u + s, 1.0 + 0.3 * i));
      write_mesh(file("thin" + std::to_string(i) + ".off").string(),
                 test::rigid_motion(test::torus(40 + 2 * i, 12, 1.0, 0.12), 30u + s, 1.0 + 0.2 * i));
      manifest += "sphere" + std::to_string(i) + ".off,sphere\ntorus" + std::to_string(i) + ".off,torus\nthin" +
                  std::to_string(i) + ".off,thin\n";
    }
    write_text("set.csv", manifest);
    ASSERT_EQ(isc("build-bank set.csv -o bank.yml.gz --points 10" + kFast + cache()).status, 0);
  }
  std::string cache() const { return " --cache '" + file("cache").string() + "' "; }
};

TEST_F(RetrievalCli, NearestNeighbourIsTheLeaveOneOutAccuracy) {
  RunResult r = isc("evaluate-retrieval set.csv --bank bank.yml.gz --json" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"nn", "first_tier", "second_tier", "e_measure", "dcg", "n", "classes"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["n"], 9);
  ASSERT_EQ(j["classes"].size(), 3u);
  EXPECT_EQ(j["classes"][0]["class"], "sphere");
  EXPECT_EQ(j["classes"][0]["n"], 3);
  for (const char* key : {"nn", "first_tier", "second_tier", "e_measure", "dcg"}) {
    const double v = j[key].get<double>();
    EXPECT_GE(v, 0.0) << key;
    EXPECT_LE(v, 1.0) << key;
  }
  r = isc("compare-metrics --loo set.csv --json --points 10" + kFast + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto loo = nlohmann::json::parse(r.out);
  // The bank has global descriptors: the default is the fused distance.
  EXPECT_NE(j["scoring"].get<std::string>().find("fused"), std::string::npos) << j["scoring"];
  EXPECT_DOUBLE_EQ(j["nn"].get<double>(), 1.0 - loo["metrics"]["fused"]["error_rate"].get<double>());
  r = isc("evaluate-retrieval set.csv --bank bank.yml.gz --json --by template" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.out)["nn"].get<double>(),
                   1.0 - loo["metrics"]["ccoeff_normed"]["error_rate"].get<double>());
  r = isc("evaluate-retrieval set.csv --bank bank.yml.gz --json --metric sqdiff" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.out)["nn"].get<double>(),
                   1.0 - loo["metrics"]["sqdiff"]["error_rate"].get<double>());

  r = isc("evaluate-retrieval set.csv --bank bank.yml.gz --json --by matching" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.out)["nn"].get<double>(),
                   1.0 - loo["metrics"]["matching"]["error_rate"].get<double>());
  r = isc("evaluate-retrieval set.csv --bank bank.yml.gz --json --metric sqdiff --normalization none" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  r = isc("evaluate-retrieval set.csv --bank bank.yml.gz" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\nall "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("fused"), std::string::npos) << r.out;
}

TEST_F(RetrievalCli, DistancesAndCurveAreWrittenTogether) {
  RunResult r =
      isc("evaluate-retrieval set.csv --bank bank.yml.gz --distances d.csv --plot pr.png --threads 2" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(file("pr.png")));
  const std::string csv = slurp(file("d.csv"));
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("file,sphere0.off,torus0.off,thin0.off,sphere1.off", 0), 0u) << line;
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 9) << line;
  }
  EXPECT_EQ(rows, 9);
  EXPECT_EQ(csv.find("\nsphere0.off,0,"), csv.find('\n')) << csv.substr(0, 200);  // self-distance 0
  // One thread, no cache: the same bytes.
  r = isc("evaluate-retrieval set.csv --bank bank.yml.gz --distances d1.csv --threads 1 --no-cache");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(file("d1.csv")), csv);
  // An unwritable plot: refused before any work, no distances either.
  r = isc("evaluate-retrieval set.csv --bank bank.yml.gz --distances d2.csv --plot no/such/dir/pr.png" + cache());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("no/such/dir/pr.png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file("d2.csv")));
}

TEST_F(RetrievalCli, OptionsComeFromTheBankUnlessGiven) {
  // The bank's parameters: a query described otherwise would not match
  // its cache entries, so a warm run stores nothing new.
  ASSERT_EQ(isc("evaluate-retrieval set.csv --bank bank.yml.gz" + cache()).status, 0);
  const auto entries = [&] {
    int n = 0;
    for (const auto& e : fs::directory_iterator(file("cache"))) n += e.path().extension() == ".isc";
    return n;
  };
  EXPECT_EQ(entries(), 9);
  // One option over the bank's: new descriptors, and the text says which.
  RunResult r = isc("evaluate-retrieval set.csv --bank bank.yml.gz --json --angular-bins 2" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(entries(), 18);
  const std::string descriptor = nlohmann::json::parse(r.out)["descriptor"];
  EXPECT_NE(descriptor.find("angular-bins=2"), std::string::npos) << descriptor;
  EXPECT_NE(descriptor.find("samples=60"), std::string::npos) << descriptor;
  // The report's row order: one row per sample unless --quantiles is given.
  r = isc("evaluate-retrieval set.csv --bank bank.yml.gz --json --order sampling" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(nlohmann::json::parse(r.out)["descriptor"].get<std::string>().find("order=sampling"), std::string::npos);
}

TEST_F(RetrievalCli, UsageErrorsExitTwoWithOneLine) {
  for (const std::string& bad : std::vector<std::string>{
           "evaluate-retrieval set.csv --bank bank.yml.gz --by template --points 5",
           "evaluate-retrieval set.csv --bank bank.yml.gz --by matching --metric sqdiff",
           "evaluate-retrieval set.csv --bank bank.yml.gz --by fused --metric sqdiff",
           "evaluate-retrieval set.csv --bank bank.yml.gz --by matching --points 0",
           "evaluate-retrieval set.csv --bank bank.yml.gz --by nearest",
           "evaluate-retrieval set.csv --bank bank.yml.gz --distances set.csv",
           "evaluate-retrieval set.csv --bank bank.yml.gz --distances same.csv --plot same.csv",
           "evaluate-retrieval",
       }) {
    const RunResult r = isc(bad + cache());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << bad << ": " << r.err;
  }
  EXPECT_EQ(slurp(file("set.csv")).rfind("file,class\n", 0), 0u);  // never overwritten
}

TEST_F(RetrievalCli, AFailedMeshLeavesTheOthersMeasured) {
  write_text("broken.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n");  // truncated
  write_text("with_broken.csv", slurp(file("set.csv")) + "broken.off,torus\n");
  const RunResult r = isc("evaluate-retrieval with_broken.csv --bank bank.yml.gz --json --distances d.csv" + cache());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("broken.off"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 10 meshes failed"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["n"], 9);
  EXPECT_EQ(j["failed"], 1);
  EXPECT_EQ(lines(slurp(file("d.csv"))), 10);
}

}  // namespace retrieval_cli_test
}  // namespace isc
