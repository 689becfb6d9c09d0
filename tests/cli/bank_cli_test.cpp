// End-to-end tests of build-bank, classify and compare-metrics: a bank
// classifies its own members, malformed manifests and banks give one line
// with the file (and line), failed meshes do not stop a run, options that
// disagree with a bank are refused, outputs do not depend on --threads.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "isc/io/mesh_io.h"
#include "support/cli_fixture.h"
#include "support/files.h"
#include "support/shapes.h"

namespace isc {
// Named, not anonymous: the stage's test files are compiled as one unity
// source (tests/CMakeLists.txt), and other files define some of these names.
namespace bank_cli_test {

/// Small, fast descriptor parameters for synthetic shapes.
const std::string kFast = " --vertices 0 --samples 60 -k 40 --times log:4 --field all ";

class BankCli : public Cli {
 protected:
  /// Two well separated classes: spheres and tori, each in 3 poses/scales.
  void write_two_classes() const {
    for (int i = 0; i < 3; ++i) {
      write_mesh(file("sphere" + std::to_string(i) + ".off").string(),
                 test::rigid_motion(test::icosphere(3), 10u + static_cast<unsigned>(i), 1.0 + 0.5 * i));
      write_mesh(
          file("torus" + std::to_string(i) + ".off").string(),
          test::rigid_motion(test::torus(36 + 2 * i, 18, 1.0, 0.35), 20u + static_cast<unsigned>(i), 1.0 + 0.3 * i));
    }
    write_text("train.csv",
               "file,class\nsphere0.off,sphere\nsphere1.off,sphere\nsphere2.off,sphere\n"
               "torus0.off,torus\ntorus1.off,torus\ntorus2.off,torus\n");
  }
  std::string cache() const { return " --cache '" + file("cache").string() + "' "; }
};

TEST_F(BankCli, BankClassifiesItsOwnMembersUnderEveryMetric) {
  write_two_classes();
  for (const char* mode : {"exemplar", "mean", "all"}) {
    RunResult r = isc("build-bank train.csv -o bank.yml.gz --mode " + std::string(mode) + kFast + cache());
    ASSERT_EQ(r.status, 0) << r.err;
    r = isc("classify sphere0.off sphere2.off torus1.off --bank bank.yml.gz --metric all --json" + cache());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j.size(), 3u);
    const char* truth[] = {"sphere", "sphere", "torus"};
    for (std::size_t i = 0; i < 3; ++i) {
      ASSERT_EQ(j[i]["predictions"].size(), 6u) << mode;
      for (const auto& [metric, p] : j[i]["predictions"].items())
        EXPECT_EQ(p["class"], truth[i]) << mode << " " << metric << " " << j[i]["file"];
    }
  }
}

TEST_F(BankCli, ClassifyTextNamesTheClassAndMetric) {
  write_two_classes();
  ASSERT_EQ(isc("build-bank train.csv -o bank.yml.gz" + kFast + cache()).status, 0);
  const RunResult r = isc("classify torus2.off --bank bank.yml.gz --metric sqdiff" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("torus2.off: torus (sqdiff ", 0), 0u) << r.out;
  EXPECT_EQ(lines(r.out), 1);
  // A bank built now keeps global descriptors: by default the fused distance
  // (0 for one of its own members), --by template the default metric.
  RunResult d = isc("classify torus2.off sphere0.off --bank bank.yml.gz" + cache());
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(d.out, "torus2.off: torus (fused 0)\nsphere0.off: sphere (fused 0)\n");
  d = isc("classify torus2.off --bank bank.yml.gz --json" + cache());
  ASSERT_EQ(d.status, 0) << d.err;
  const auto j = nlohmann::json::parse(d.out);
  EXPECT_EQ(j[0]["predictions"]["fused"]["class"], "torus") << d.out;
  EXPECT_EQ(j[0]["predictions"]["fused"]["unknown"], false) << d.out;
  d = isc("classify torus2.off --bank bank.yml.gz --by template" + cache());
  EXPECT_EQ(d.out.rfind("torus2.off: torus (ccoeff_normed ", 0), 0u) << d.out;
  d = isc("classify torus2.off --bank bank.yml.gz --by fused --metric sqdiff" + cache());
  EXPECT_EQ(d.status, 2) << d.err;
}

TEST_F(BankCli, BuildBankWritesTemplatePictures) {
  write_two_classes();
  const RunResult r = isc("build-bank train.csv -o bank.yml.gz --mode all --png pics" + kFast + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"sphere-01.png", "sphere-03.png", "torus-02.png"})
    EXPECT_TRUE(fs::exists(file("pics") / name)) << name;
}

TEST_F(BankCli, TemplatePicturesOfDifferentClassesNeverShareAName) {
  write_two_classes();
  // Once "a/b" and "a b" were both a_b.png; "a-01" could take the name of
  // class "a"'s first picture.
  write_text("odd.csv",
             "file,class\nsphere0.off,a/b\nsphere1.off,a b\nsphere2.off,a\ntorus0.off,a\ntorus1.off,a-01\n"
             "torus2.off,100%\n");
  const RunResult r = isc("build-bank odd.csv -o bank.yml.gz --mode all --png pics" + kFast + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  std::set<std::string> found;
  for (const auto& entry : fs::directory_iterator(file("pics"))) found.insert(entry.path().filename().string());
  EXPECT_EQ(found,
            (std::set<std::string>{"a%2Fb.png", "a%20b.png", "a-01.png", "a-02.png", "a%2D01.png", "100%25.png"}));
}

TEST_F(BankCli, MalformedManifestsNameTheLine) {
  write_two_classes();
  const struct {
    std::string text, expected;
  } cases[] = {
      {"file,class\nsphere0.off,sphere\nnope.off,sphere\n", "train.csv:3: mesh file 'nope.off' does not exist"},
      {"file,label\nsphere0.off,sphere\n", "train.csv:1: the header must name the columns 'file' and 'class'"},
      {"file,class\nsphere0.off,\n", "train.csv:2: empty class"},
      {"file,class\nsphere0.off,sphere\ntorus0.off,torus\nsphere0.off,sphere\n",
       "train.csv:4: 'sphere0.off' is listed twice (also on line 2)"},
      {"file,class\nsphere0.off\n", "train.csv:2: expected 2 fields, found 1"},
      {"", "train.csv:1: empty manifest"},
  };
  for (const auto& c : cases) {
    write_text("train.csv", c.text);
    for (const std::string command : {"build-bank train.csv -o bank.yml.gz", "compare-metrics --loo train.csv"}) {
      const RunResult r = isc(command + kFast + cache());
      EXPECT_EQ(r.status, 1) << command << "\n" << c.text;
      EXPECT_EQ(lines(r.err), 1) << r.err;
      EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists(file("bank.yml.gz")));
    }
  }
}

TEST_F(BankCli, OptionsThatDisagreeWithTheBankAreRefused) {
  write_two_classes();
  ASSERT_EQ(isc("build-bank train.csv -o bank.yml.gz" + kFast + cache()).status, 0);
  RunResult r = isc("classify sphere0.off --bank bank.yml.gz --laplacian graph" + cache());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bank.yml.gz: the bank's templates were described with other parameters: --laplacian graph "
                       "(bank: idt)"),
            std::string::npos)
      << r.err;
  r = isc("classify sphere0.off --bank bank.yml.gz --vertices 500" + cache());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("resampled to 0 vertices, not 500"), std::string::npos) << r.err;
  // A signature the bank was not described with; the bank's default named.
  r = isc("classify sphere0.off --bank bank.yml.gz --signature wks" + cache());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("other parameters: --signature wks (bank: hks)"), std::string::npos) << r.err;
  // Restating the bank's own value is fine, the default signature too.
  r = isc("classify sphere0.off --bank bank.yml.gz --samples 60 --signature hks" + cache());
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(BankCli, BinaryAndYamlBanksGiveTheSameAnswers) {
  write_two_classes();
  // The name picks the format unless --format says otherwise.
  ASSERT_EQ(isc("build-bank train.csv -o bank.iscbank --points 20" + kFast + cache()).status, 0);
  ASSERT_EQ(isc("build-bank train.csv -o bank.yml.gz --points 20" + kFast + cache()).status, 0);
  ASSERT_EQ(isc("build-bank train.csv -o forced.yml --format binary --points 20" + kFast + cache()).status, 0);
  ASSERT_EQ(isc("build-bank train.csv -o forced.bank --format yaml --points 20" + kFast + cache()).status, 0);
  EXPECT_EQ(slurp(file("bank.iscbank")).substr(0, 12), "isc-bank-b3\n");
  EXPECT_EQ(slurp(file("forced.yml")), slurp(file("bank.iscbank")));
  EXPECT_EQ(slurp(file("forced.bank")).rfind("%YAML:1.0\n---\nformat: isc-bank-3\n", 0), 0u);
  // A gzipped YAML bank is told by its content too, whatever its name.
  write_bytes("zipped.yml", slurp(file("bank.yml.gz")));
  const std::string query = " sphere1.off torus0.off torus2.off --json" + cache();
  for (const std::string by : {"fused", "template --metric all", "matching"}) {
    const RunResult yaml = isc("classify --bank bank.yml.gz --by " + by + query);
    ASSERT_EQ(yaml.status, 0) << yaml.err;
    for (const std::string bank : {"bank.iscbank", "forced.yml", "forced.bank", "zipped.yml"}) {
      const RunResult r = isc("classify --bank " + bank + " --by " + by + query);
      EXPECT_EQ(r.status, 0) << r.err;
      EXPECT_EQ(r.out, yaml.out) << bank << " --by " << by;
    }
  }
  const RunResult bad = isc("build-bank train.csv -o x.bank --format json" + kFast + cache());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--format"), std::string::npos) << bad.err;
  // A damaged binary bank: one line naming it.
  const std::string bytes = slurp(file("bank.iscbank"));
  write_text("cut.iscbank", bytes.substr(0, bytes.size() / 2));
  const RunResult cut = isc("classify sphere0.off --bank cut.iscbank" + cache());
  EXPECT_EQ(cut.status, 1);
  EXPECT_EQ(lines(cut.err), 1) << cut.err;
  EXPECT_EQ(cut.err.rfind("isc: cut.iscbank: damaged or truncated bank file", 0), 0u) << cut.err;
}

TEST_F(BankCli, DamagedBanksAreRefusedWithOneLine) {
  write_two_classes();
  ASSERT_EQ(isc("build-bank train.csv -o bank.yml" + kFast + cache()).status, 0);
  const std::string text = slurp(file("bank.yml"));
  write_text("truncated.yml", text.substr(0, text.size() / 2));
  std::string tampered = text;
  const auto data = tampered.find("data: [");
  ASSERT_NE(data, std::string::npos);
  const auto digit = tampered.find_first_of("123456789", data + 8);
  tampered[digit] = tampered[digit] == '9' ? '8' : static_cast<char>(tampered[digit] + 1);
  write_text("tampered.yml", tampered);
  write_text("garbage.yml.gz", "not a bank at all\n");
  for (const std::string bank : {"truncated.yml", "tampered.yml", "garbage.yml.gz", "missing.yml.gz"}) {
    const RunResult r = isc("classify sphere0.off --bank " + bank + cache());
    EXPECT_EQ(r.status, 1) << bank;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("isc: " + bank + ": ", 0), 0u) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST_F(BankCli, CompareMetricsWritesItsPlotsOnlyWithItsPredictions) {
  // The predictions fail on a full disk (a 4 KiB tmpfs, filled): the plots,
  // written first, must not stay behind, nor the folders made for them.
  const fs::path full = file("full");
  const test::SmallTmpfs tmpfs(full);
  if (!tmpfs.mounted()) GTEST_SKIP() << tmpfs.why_not();
  write_text("full/filler", std::string(16384, 'x'));  // as much as fits
  write_two_classes();
  const RunResult r =
      isc("compare-metrics --loo train.csv --plot new/plots --predictions full/p.csv" + kFast + cache());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("isc: full/p.csv: ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(file("new"))) << "plots kept without their predictions";
  EXPECT_FALSE(fs::exists(full / "p.csv"));
  // With room for both, both appear.
  const RunResult ok = isc("compare-metrics --loo train.csv --plot new/plots --predictions p.csv" + kFast + cache());
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists(file("new/plots/error_rates.png")));
  EXPECT_TRUE(fs::exists(file("p.csv")));
}

TEST_F(BankCli, CompareMetricsReportsEveryMetricAndGoesOnAfterAFailure) {
  write_two_classes();
  write_text("broken.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n");  // truncated
  write_text("loo.csv", slurp(file("train.csv")) + "broken.off,torus\n");
  RunResult r = isc("compare-metrics --loo loo.csv --json --plot plots --predictions p.csv" + kFast + cache());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("broken.off"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 7 meshes failed"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["n"], 6);
  EXPECT_EQ(j["failed"], 1);
  // The six metrics, matching and the fused distance (by default every mesh
  // keeps point rows, and the meshes have global descriptors).
  ASSERT_EQ(j["metrics"].size(), 8u);
  for (const char* m :
       {"sqdiff", "sqdiff_normed", "ccorr", "ccorr_normed", "ccoeff", "ccoeff_normed", "matching", "fused"}) {
    ASSERT_TRUE(j["metrics"].contains(m)) << m;
    const auto& confusion = j["metrics"][m]["confusion"];
    int total = 0, diagonal = 0;
    for (std::size_t a = 0; a < confusion.size(); ++a)
      for (std::size_t b = 0; b < confusion[a].size(); ++b) {
        total += confusion[a][b].get<int>();
        if (a == b) diagonal += confusion[a][b].get<int>();
      }
    EXPECT_EQ(total, 6);
    EXPECT_DOUBLE_EQ(j["metrics"][m]["error_rate"].get<double>(), (6 - diagonal) / 6.0);
  }
  EXPECT_TRUE(fs::exists(file("plots") / "error_rates.png"));
  EXPECT_TRUE(fs::exists(file("plots") / "confusion_ccoeff_normed.png"));
  const std::string csv = slurp(file("p.csv"));
  EXPECT_EQ(csv.rfind("file,class,sqdiff,sqdiff_normed,ccorr,ccorr_normed,ccoeff,ccoeff_normed,matching,fused\n", 0),
            0u)
      << csv;
  EXPECT_EQ(lines(csv), 7);

  r = isc("compare-metrics --loo train.csv --markdown" + kFast + cache());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| metric | errors | error rate |"), std::string::npos) << r.out;
}

TEST_F(BankCli, TestSetRunAgainstABank) {
  write_two_classes();
  ASSERT_EQ(isc("build-bank train.csv -o bank.yml.gz --mode all" + kFast + cache()).status, 0);
  write_text("test.csv", "file,class\nsphere1.off,sphere\ntorus0.off,torus\n");
  RunResult r = isc("compare-metrics --bank bank.yml.gz --test test.csv --json" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["n"], 2);
  for (const auto& [metric, m] : j["metrics"].items()) EXPECT_EQ(m["errors"], 0) << metric;
  write_text("test.csv", "file,class\nsphere1.off,cube\n");
  r = isc("compare-metrics --bank bank.yml.gz --test test.csv" + cache());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("test.csv:2: class 'cube' is not in the bank"), std::string::npos) << r.err;
  r = isc("compare-metrics --bank bank.yml.gz --test test.csv --mode all");
  EXPECT_EQ(r.status, 2);
}

TEST_F(BankCli, ResultsDoNotDependOnThreadsOrTheCache) {
  write_two_classes();
  const std::string args = "compare-metrics --loo train.csv --json --mode all" + kFast;
  const RunResult cold = isc(args + " --no-cache --threads 1");
  const RunResult warm1 = isc(args + cache() + " --threads 2");
  const RunResult warm2 = isc(args + cache() + " --threads 1");
  ASSERT_EQ(cold.status, 0) << cold.err;
  EXPECT_EQ(cold.out, warm1.out);
  EXPECT_EQ(cold.out, warm2.out);
  ASSERT_TRUE(fs::is_directory(file("cache")));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(file("cache"))) entries += e.path().extension() == ".isc";
  EXPECT_EQ(entries, 6);
}

TEST_F(BankCli, ClassifyByMatchingCostAndItsRowInTheComparison) {
  write_two_classes();
  RunResult r = isc("build-bank train.csv -o bank.yml.gz --points 20" + kFast + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  r = isc("classify sphere1.off torus0.off --bank bank.yml.gz --by matching --json" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  ASSERT_EQ(j[0]["predictions"].size(), 1u);
  EXPECT_EQ(j[0]["predictions"]["matching"]["class"], "sphere") << r.out;
  EXPECT_EQ(j[1]["predictions"]["matching"]["class"], "torus") << r.out;
  // A member matched against itself costs nothing.
  EXPECT_EQ(j[0]["predictions"]["matching"]["score"], 0.0) << r.out;
  r = isc("classify torus0.off --bank bank.yml.gz --by matching" + cache());
  EXPECT_EQ(r.out, "torus0.off: torus (matching 0)\n");

  r = isc("compare-metrics --loo train.csv --json --points 20" + kFast + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["metrics"].size(), 8u);  // six metrics, matching, fused
  EXPECT_EQ(j["metrics"]["matching"]["errors"], 0) << r.out;
  EXPECT_EQ(j["metrics"]["fused"]["errors"], 0) << r.out;
  r = isc("compare-metrics --bank bank.yml.gz --test train.csv" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\nmatching "), std::string::npos) << r.out;

  // Usage errors: a bank without point sets, --metric with --by matching,
  // --points with a bank of its own, more points than samples, canonical order.
  ASSERT_EQ(isc("build-bank train.csv -o plain.yml.gz --points 0" + kFast + cache()).status, 0);
  for (const std::string& bad :
       std::vector<std::string>{"classify torus0.off --bank plain.yml.gz --by matching",
                                "classify torus0.off --bank bank.yml.gz --by matching --metric sqdiff",
                                "compare-metrics --bank bank.yml.gz --test train.csv --points 5",
                                "build-bank train.csv -o more.yml.gz --points 61" + kFast,
                                "build-bank train.csv -o canonical.yml.gz --points 5 --order canonical" + kFast}) {
    r = isc(bad + cache());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << bad << ": " << r.err;
  }
  EXPECT_NE(isc("classify torus0.off --bank plain.yml.gz --by matching" + cache()).err.find("--points"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(file("more.yml.gz")));
  EXPECT_FALSE(fs::exists(file("canonical.yml.gz")));
}

TEST_F(BankCli, DefaultBankClassifiesTheCgalManAndBear) {
  if (!fs::exists(cgal_mesh("man.off")) || !fs::exists(cgal_mesh("bear.off")))
    GTEST_SKIP() << "libcgal-demo's man.off / bear.off not unpacked in " ISC_DATA_DIR;
  const RunResult r = isc("classify '" + cgal_mesh("man.off") + "' '" + cgal_mesh("bear.off") + "' --json" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["predictions"].begin().value()["class"], "human") << r.out;
  EXPECT_EQ(j[1]["predictions"].begin().value()["class"], "teddy") << r.out;
}

// Issue 18, item 6: man.off moved by 1e7 or 1e9 came out as glasses, and
// unknown. Issue 30: before the centred frame, grid_moved below scored
// 2.059 where grid scored 2.116 (the collapse ran at another remainder of
// working_origin's grid). Copies whose move is exact score the same within
// round-off, at 1e3 and 1e-3 of the size too: their descriptors differ by
// about 3e-8 of their entries (descriptor_test), a score by as little; 1e-6
// of it is what the float descriptors can be asked, and a different
// resampling moves it by percents. A move that rounds the coordinates
// (man.off's seven decimals moved by 1e7 lose their last bits) makes
// another mesh, 1e-9 of its size away, which edge collapse may resample
// otherwise (2.156 against 2.065 at 1e7): such copies keep their class.
// (A far copy scaled by 1e3 is such a move too: its coordinates round at
// 1e-16 of the offset.) Six copies stand for the nine this test once
// classified (three offsets times three scales), each offset and scale
// among them.
TEST_F(BankCli, DefaultBankScoresMovedAndScaledCopiesAlike) {
  if (!fs::exists(cgal_mesh("man.off"))) GTEST_SKIP() << "libcgal-demo's man.off not unpacked in " ISC_DATA_DIR;
  const TriMesh man = read_mesh(cgal_mesh("man.off"));
  // On a grid of 2^-26 (man.off spans 1): moves by multiples of it up to
  // 2^26 are exact, and write_mesh's 17 digits keep every bit.
  TriMesh grid = man;
  grid.V = man.V.unaryExpr([](double x) { return std::ldexp(std::round(std::ldexp(x, 26)), -26); });
  struct Copy {
    std::string name;
    const TriMesh& mesh;
    Eigen::RowVector3d offset;
    double scale;
    bool exact;  ///< moved without rounding
  };
  const Copy copies[] = {
      {"grid.off", grid, {0.0, 0.0, 0.0}, 1.0, true},
      {"grid_moved.off", grid, {1e7 + 0.375, -2.5e6, 1000.25}, 1.0, true},
      {"grid_1e3.off", grid, {0.0, 0.0, 0.0}, 1e3, true},
      {"grid_1e-3.off", grid, {0.0, 0.0, 0.0}, 1e-3, true},
      {"man_9_12.off", man, {1e9, 1e9, 1e9}, 1e12, false},
      {"man_7_-12.off", man, {1e7, 1e7, 1e7}, 1e-12, false},
  };
  std::string files;
  for (const Copy& c : copies) {
    TriMesh copy = c.mesh;
    copy.V = (c.mesh.V.rowwise() + c.offset) * c.scale;
    write_mesh(file(c.name).string(), copy);
    files += " " + c.name;
  }
  const RunResult r = isc("classify" + files + " --json" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), std::size(copies));
  const double reference = j[0]["predictions"]["fused"]["score"];
  for (std::size_t i = 0; i < std::size(copies); ++i) {
    const auto p = j[i]["predictions"]["fused"];
    EXPECT_EQ(p["class"], "human") << j[i];
    EXPECT_EQ(p["unknown"], false) << j[i];
    if (copies[i].exact) {
      EXPECT_NEAR(p["score"].get<double>(), reference, 1e-6 * reference) << j[i];
    }
  }
}

TEST_F(BankCli, ShippedThreeClassBankClassifiesTheCgalManAndBearByMatching) {
  if (!fs::exists(cgal_mesh("man.off")) || !fs::exists(cgal_mesh("bear.off")))
    GTEST_SKIP() << "libcgal-demo's man.off / bear.off not unpacked in " ISC_DATA_DIR;
  const std::string bank = std::string(ISC_SOURCE_DIR) + "/templates/shrec07-3class.iscbank";
  const RunResult r = isc("classify '" + cgal_mesh("man.off") + "' '" + cgal_mesh("bear.off") + "' --bank '" + bank +
                          "' --by matching --json" + cache());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["predictions"]["matching"]["class"], "human") << r.out;
  EXPECT_EQ(j[1]["predictions"]["matching"]["class"], "teddy") << r.out;
}

}  // namespace bank_cli_test
}  // namespace isc
