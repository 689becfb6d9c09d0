// Same input and parameters give byte-identical outputs at any --threads,
// with or without the descriptor cache: descriptor files and pictures, banks,
// classifications, Table I reports, plots and matches.

#include <gtest/gtest.h>

#include "isc/io/mesh_io.h"
#include "support/cli_fixture.h"
#include "support/shapes.h"

namespace isc {
// Named, not anonymous: the stage's test files are compiled as one unity
// source (tests/CMakeLists.txt), and other files define some of these names.
namespace determinism_cli_test {

const std::string kFast = " --vertices 0 --samples 60 -k 40 --times log:4 --field all ";

class Determinism : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    for (int i = 0; i < 2; ++i) {
      write_mesh(file("sphere" + std::to_string(i) + ".off").string(),
                 test::rigid_motion(test::icosphere(3), 30u + static_cast<unsigned>(i), 1.0 + 0.4 * i));
      write_mesh(file("torus" + std::to_string(i) + ".off").string(),
                 test::rigid_motion(test::torus(36 + 2 * i, 18, 1.0, 0.35), 40u + static_cast<unsigned>(i)));
    }
    write_text("train.csv", "file,class\nsphere0.off,sphere\nsphere1.off,sphere\ntorus0.off,torus\ntorus1.off,torus\n");
  }

  /// Runs `command` (with OUT standing for a fresh folder per run) at each
  /// thread count and, for the batch commands (`cached`), without a cache,
  /// then twice through one cache; expects the same stdout and the same
  /// bytes in every file of OUT.
  void expect_same_everywhere(const std::string& command, bool cached = true) {
    std::vector<std::pair<std::string, std::string>> variants = {
        {"t1", " --threads 1"}, {"t2", " --threads 2"}, {"t3", " --threads 3"}};
    if (cached) {
      for (auto& v : variants) v.second += " --no-cache";
      variants.push_back({"cold", " --threads 2 --cache cache"});
      variants.push_back({"warm", " --threads 1 --cache cache"});
    }
    std::string first_out;
    std::vector<std::pair<std::string, std::string>> first_files;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const std::string out = "out_" + variants[v].first;
      fs::create_directories(file(out));
      std::string args = command;
      for (std::size_t at; (at = args.find("OUT")) != std::string::npos;) args.replace(at, 3, out);
      const RunResult r = isc(args + variants[v].second);
      ASSERT_EQ(r.status, 0) << args << variants[v].second << ": " << r.err;
      std::string stdout_text = r.out;
      for (std::size_t at; (at = stdout_text.find(out)) != std::string::npos;)
        stdout_text.replace(at, out.size(), "OUT");
      std::vector<std::pair<std::string, std::string>> files;
      for (const auto& e : fs::recursive_directory_iterator(file(out)))
        if (e.is_regular_file()) files.emplace_back(fs::relative(e.path(), file(out)).string(), slurp(e.path()));
      std::sort(files.begin(), files.end());
      if (v == 0) {
        first_out = stdout_text;
        first_files = files;
        continue;
      }
      EXPECT_EQ(stdout_text, first_out) << command << variants[v].second;
      ASSERT_EQ(files.size(), first_files.size()) << command << variants[v].second;
      for (std::size_t f = 0; f < files.size(); ++f) {
        EXPECT_EQ(files[f].first, first_files[f].first);
        EXPECT_TRUE(files[f].second == first_files[f].second)
            << files[f].first << " differs: " << command << variants[v].second;
      }
    }
  }
};

TEST_F(Determinism, Describe) {
  expect_same_everywhere("describe sphere0.off torus1.off -o OUT --json" + kFast, false);
}

TEST_F(Determinism, BuildBankClassifyAndCompareMetrics) {
  expect_same_everywhere("build-bank train.csv -o OUT/bank.yml.gz --points 10 --png OUT/pics" + kFast);
  ASSERT_EQ(isc("build-bank train.csv -o bank.yml.gz --points 10 --no-cache" + kFast).status, 0);
  expect_same_everywhere("classify sphere1.off torus0.off --bank bank.yml.gz --metric all --json");
  expect_same_everywhere("classify sphere1.off torus0.off --bank bank.yml.gz --by matching --json");
  expect_same_everywhere("compare-metrics --loo train.csv --points 10 --json --plot OUT/plots --predictions OUT/p.csv" +
                         kFast);
  expect_same_everywhere("compare-metrics --bank bank.yml.gz --test train.csv --markdown");
}

TEST_F(Determinism, Match) {
  expect_same_everywhere(
      "match sphere0.off sphere1.off -o OUT/m.csv --ply OUT/m.ply --json --vertices 0 --samples 60 -k 40 --method "
      "assignment",
      false);
  expect_same_everywhere("match sphere0.off torus1.off -o OUT/m.csv --ply OUT/m.ply --json --vertices 0", false);
}

}  // namespace determinism_cli_test
}  // namespace isc
