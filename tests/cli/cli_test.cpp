// End-to-end tests of the `isc` command line: exit statuses, one-line error
// messages naming the file, outputs that are complete or absent.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "isc/io/mesh_io.h"
#include "isc/report/colormap.h"
#include "support/cli_fixture.h"
#include "support/ply_colors.h"
#include "support/shapes.h"

namespace isc {
namespace {

// --- usage -------------------------------------------------------------------

TEST_F(Cli, VersionAndHelp) {
  RunResult r = isc("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind(std::string("isc ") + ISC_PROJECT_VERSION, 0), 0u) << r.out;
  // Built from a git checkout: the commit it was built from, as git names it.
  if (fs::exists(fs::path(ISC_SOURCE_DIR) / ".git")) {
    const RunResult head = run_shell("git -C '" + std::string(ISC_SOURCE_DIR) + "' rev-parse --short=12 HEAD");
    ASSERT_EQ(head.status, 0) << head.err;
    const std::string commit = head.out.substr(0, head.out.find('\n'));
    ASSERT_EQ(commit.size(), 12u) << head.out;
    EXPECT_NE(r.out.find(" (commit " + commit), std::string::npos) << r.out;
  }
  for (const char* sub : {"info", "simplify", "spectrum", "hks"}) {
    r = isc(std::string(sub) + " --help");
    EXPECT_EQ(r.status, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

TEST_F(Cli, OutputThatCannotBeWrittenIsAnError) {
  write_mesh(file("sphere.off").string(), test::icosphere(2));
  const std::string tool = "'" + std::string(ISC_TOOL) + "'";
  // A full device, a closed stdout: the command's own work succeeds, its
  // output goes nowhere, and that must not pass for success.
  const struct {
    std::string redirect, reason;
  } cases[] = {{">/dev/full", "No space left on device"}, {">&-", "Bad file descriptor"}};
  for (const auto& c : cases)
    for (const char* command :
         {"info sphere.off --json", "info sphere.off", "spectrum sphere.off -k 5 --vertices 0 --json", "--version"}) {
      const RunResult r = run_shell("sh -c \"" + tool + " " + command + " " + c.redirect + "\"");
      EXPECT_EQ(r.status, 1) << command << " " << c.redirect;
      EXPECT_EQ(r.err, "isc: cannot write to standard output (" + c.reason + ")\n") << command << " " << c.redirect;
    }
}

TEST_F(Cli, JsonOfANameThatIsNotUtf8) {
  // Once "internal error: [json.exception.type_error.316] ...", naming no
  // file, after describe had written its outputs.
  const std::string name = "caf\xe9.off";  // Latin-1, not UTF-8
  write_mesh(file(name).string(), test::icosphere(2));
  RunResult r = isc("info '" + name + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["file"], "caf\xef\xbf\xbd.off");  // the bad byte as U+FFFD
  r = isc("describe '" + name + "' -o out --json --vertices 0 --samples 20");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["file"], "caf\xef\xbf\xbd.off");
  EXPECT_TRUE(fs::exists(file("out") / "caf\xe9.yml.gz"));
}

TEST_F(Cli, AnOutputNeverOverwritesAnInput) {
  write_mesh(file("a.off").string(), test::icosphere(1));
  write_mesh(file("b.off").string(), test::icosphere(2));
  write_mesh(file("c.ply").string(), test::icosphere(2));
  write_text("m.csv", "file,class\na.off,sphere\nb.off,sphere\n");
  fs::create_symlink("a.off", file("link.off"));
  const std::string a = slurp(file("a.off")), m = slurp(file("m.csv"));
  for (const char* command :
       {"match a.off b.off -o a.off", "match a.off c.ply --ply c.ply", "simplify a.off -n 100 -o a.off",
        "simplify a.off -n 100 -o link.off", "build-bank m.csv -o m.csv",
        "compare-metrics --loo m.csv --predictions m.csv", "hks a.off -o out.ply --csv a.off"}) {
    const RunResult r = isc(command);
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("is an input of this command"), std::string::npos) << command << ": " << r.err;
  }
  EXPECT_EQ(slurp(file("a.off")), a);
  EXPECT_EQ(slurp(file("m.csv")), m);
  EXPECT_FALSE(fs::exists(file("out.ply")));
}

TEST_F(Cli, TheCacheNeverSkipsTheIntake) {
  const std::string bank = " --bank '" + std::string(ISC_TEST_SOURCE_DIR) + "/fuzz/corpus/fuzz_bank/tiny.yml'";
  write_mesh(file("two.off").string(), test::two_spheres());  // two components: repaired, or refused by --strict
  write_mesh(file("a.off").string(), test::icosphere(2));     // 162 vertices
  write_mesh(file("b.off").string(), test::torus(24, 10));
  // A cached run once let --strict and --max-input-vertices pass unchecked.
  ASSERT_EQ(isc("classify two.off --cache c" + bank).status, 0);
  RunResult r = isc("classify two.off --cache c --strict" + bank);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err.rfind("isc: two.off: ", 0), 0u) << r.err;
  ASSERT_EQ(isc("classify a.off --cache c" + bank).status, 0);
  r = isc("classify a.off --cache c --max-input-vertices 100" + bank);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("a.off: 162 vertices, more than the maximum of 100"), std::string::npos) << r.err;

  // One mesh's entry copied over another's answered for the other mesh.
  const RunResult first_a = isc("classify a.off --cache d" + bank);
  ASSERT_EQ(first_a.status, 0) << first_a.err;
  std::set<fs::path> entries;
  for (const auto& e : fs::directory_iterator(file("d")))
    if (e.path().extension() == ".isc") entries.insert(e.path());
  ASSERT_EQ(entries.size(), 1u);
  const fs::path entry_a = *entries.begin();
  const RunResult first_b = isc("classify b.off --cache d" + bank);
  ASSERT_EQ(first_b.status, 0) << first_b.err;
  fs::path entry_b;
  for (const auto& e : fs::directory_iterator(file("d")))
    if (e.path() != entry_a && e.path().extension() == ".isc") entry_b = e.path();
  ASSERT_FALSE(entry_b.empty());
  fs::copy_file(entry_a, entry_b, fs::copy_options::overwrite_existing);
  EXPECT_EQ(isc("classify b.off --cache d" + bank).out, first_b.out);
  fs::remove(entry_b);
  fs::create_symlink(entry_a, entry_b);
  EXPECT_EQ(isc("classify b.off --cache d" + bank).out, first_b.out);
  EXPECT_EQ(isc("classify a.off --cache d" + bank).out, first_a.out);
}

TEST_F(Cli, NumbersAndCacheOptionsAreTakenAsWritten) {
  write_mesh(file("a.off").string(), test::icosphere(2));
  const std::string bank = " --bank '" + std::string(ISC_TEST_SOURCE_DIR) + "/fuzz/corpus/fuzz_bank/tiny.yml'";
  const struct {
    std::string args, says;
  } cases[] = {
      {"spectrum a.off --vertices 0x100", "'0x100' is not a whole number in decimal digits"},  // was 256
      // simplify's --vertices is the intake table's, with its range, as every command's
      {"simplify a.off -n 1e3 -o out.ply", "--vertices: Value 1e3 not in range 0 to 1000000"},
      {"classify a.off --threads -1" + bank, "--threads"},                            // was a 310-digit bound
      {"classify a.off --no-cache --cache x" + bank, "--cache excludes --no-cache"},  // was accepted
  };
  for (const auto& c : cases) {
    const RunResult r = isc(c.args);
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    EXPECT_LT(r.err.size(), 200u) << r.err;
  }
  // No HOME (nor XDG_CACHE_HOME, ISC_CACHE_DIR): no cache, said once,
  // instead of a .isc-cache folder wherever the command was started.
  const RunResult r =
      run_shell("env -u HOME -u XDG_CACHE_HOME -u ISC_CACHE_DIR '" + std::string(ISC_TOOL) + "' classify a.off" + bank);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err,
            "isc: warning: no descriptor cache: none of ISC_CACHE_DIR, XDG_CACHE_HOME and HOME is set (give "
            "--cache DIR)\n");
  EXPECT_EQ(outputs_besides({"a.off"}), std::vector<std::string>{});
}

TEST_F(Cli, UsageErrorsExitWithStatusTwo) {
  for (const char* args : {"", "frobnicate", "info", "info a.off --bogus", "spectrum a.off --laplacian heat",
                           "spectrum a.off -k -3", "hks a.off"}) {
    const RunResult r = isc(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("isc: ", 0), 0u) << r.err;
  }
}

// --- bad input: one line naming the file, status 1 ----------------------------

struct BadInput {
  const char* name;
  const char* text;
  const char* message;  // expected substring of the error line
};

TEST_F(Cli, BadMeshFilesAreReportedOnOneLine) {
  const BadInput cases[] = {
      {"empty.off", "", "empty"},
      {"truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n", "truncated"},
      {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "out of range"},
      {"header.off", "PFF\n3 1 0\n", "header"},
  };
  for (const auto& c : cases) {
    write_text(c.name, c.text);
    for (const std::string sub : {"info", "spectrum", "hks"}) {
      const std::string args = sub + " " + c.name + (sub == "hks" ? " -o out.ply" : "");
      const RunResult r = isc(args);
      EXPECT_EQ(r.status, 1) << args;
      EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
      EXPECT_NE(r.err.find(c.name), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(c.message), std::string::npos) << args << ": " << r.err;
    }
  }
  EXPECT_TRUE(outputs_besides({"empty.off", "truncated.off", "range.off", "header.off"}).empty());
}

TEST_F(Cli, MissingFileAndUnknownFormat) {
  RunResult r = isc("info nothing.off");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("nothing.off: cannot open"), std::string::npos) << r.err;
  write_text("mesh.xyz", "1 2 3\n");
  r = isc("info mesh.xyz");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("mesh.xyz: unknown mesh format"), std::string::npos) << r.err;
}

TEST_F(Cli, NonFiniteCoordinatesAreRefused) {
  write_text("nan.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\nnan 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  RunResult r = isc("info nan.off --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["nonfinite_vertices"], 1);
  r = isc("spectrum nan.off --vertices 0 -k 2");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("nan.off: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("NaN"), std::string::npos) << r.err;
}

// The library names parameters as it does ("by='matching'", "points=N",
// core/exceptions.h); the command line shows its flags in their place.
TEST_F(Cli, LibraryMessagesNameTheCommandLinesFlags) {
  write_mesh(file("sphere.off").string(), test::icosphere(2));
  fs::copy_file(fs::path(ISC_SOURCE_DIR) / "tests/fuzz/corpus/fuzz_bank/tiny.yml", file("tiny.yml"));
  const RunResult r = isc("classify sphere.off --bank tiny.yml --by matching");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "isc: tiny.yml: the bank holds no per-point descriptors for --by matching (build it with --points N) "
            "(see isc --help)\n");
  // Two tetrahedra apart: two components, refused with --strict.
  std::ofstream(file("two.off")) << "OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 0 0\n6 0 0\n5 1 0\n5 0 1\n"
                                    "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n";
  const RunResult strict = isc("describe two.off -o d --strict");
  EXPECT_EQ(strict.status, 1);
  EXPECT_EQ(strict.err.rfind("isc: two.off: mesh has problems (--strict): 2 connected components", 0), 0u)
      << strict.err;
}

TEST_F(Cli, InputsAboveTheMaximumSizeAreRefusedBeforeComputing) {
  write_mesh(file("sphere.off").string(), test::icosphere(2));  // 162 vertices
  for (const std::string command :
       {"spectrum sphere.off -k 4 --vertices 0", "hks sphere.off -o h.ply -k 40 --vertices 0",
        "describe sphere.off -o d -k 40 --samples 50 --vertices 0", "simplify sphere.off -n 100 -o s.off"}) {
    RunResult r = isc(command + " --max-input-vertices 161");
    EXPECT_EQ(r.status, 1) << command;
    EXPECT_EQ(r.err, "isc: sphere.off: 162 vertices, more than the maximum of 161 (--max-input-vertices)\n") << command;
    EXPECT_FALSE(fs::exists(file("h.ply")) || fs::exists(file("d")) || fs::exists(file("s.off"))) << command;
    r = isc(command + " --max-input-vertices 162");
    EXPECT_EQ(r.status, 0) << command << ": " << r.err;
    for (const char* output : {"h.ply", "d", "s.off"}) fs::remove_all(file(output));
  }
  EXPECT_EQ(isc("info sphere.off --max-input-vertices 1").status, 2);  // info reads any size: no such option
}

TEST_F(Cli, SeveralComponentsKeepTheLargestOrAreRefusedWithStrict) {
  write_mesh(file("two.off").string(), test::two_spheres());

  RunResult r = isc("spectrum two.off --vertices 0 -k 5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("two.off"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("component"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["vertices"], 162);  // the larger sphere

  r = isc("spectrum two.off --vertices 0 -k 5 --strict");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("two.off: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("component"), std::string::npos) << r.err;
}

/// A closed tetrahedron (outward faces) plus extra text for a problem.
std::string tetra_off(const std::string& extra_vertices, int extra_vertex_count, const std::string& extra_faces,
                      int extra_face_count, const std::string& face0 = "3 0 2 1") {
  return "OFF\n" + std::to_string(4 + extra_vertex_count) + " " + std::to_string(4 + extra_face_count) +
         " 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + extra_vertices + face0 + "\n3 0 1 3\n3 1 2 3\n3 0 3 2\n" + extra_faces;
}

TEST_F(Cli, MeshProblemsAreRepairedWithAWarningOrRefusedWithStrict) {
  const BadInput cases[] = {
      {"fin.off", "", "non-manifold"},       // an edge with three faces
      {"bowtie.off", "", "non-manifold"},    // two tetrahedra sharing a vertex
      {"degenerate.off", "", "degenerate"},  // a face with a repeated corner
      {"duplicate.off", "", "duplicate"},    // a vertex repeated at the same position
      {"isolated.off", "", "isolated"},      // a vertex no face uses
  };
  write_text("fin.off", tetra_off("0.5 -1 0.2\n", 1, "3 0 1 4\n", 1));
  write_text("bowtie.off",
             "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
             "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 4 5\n3 0 6 4\n3 0 5 6\n3 4 6 5\n");
  write_text("degenerate.off", tetra_off("", 0, "3 1 1 2\n", 1));
  write_text("duplicate.off", tetra_off("0 0 0\n", 1, "", 0, "3 4 2 1"));
  write_text("isolated.off", tetra_off("5 5 5\n", 1, "", 0));
  for (const auto& c : cases) {
    RunResult r = isc(std::string("spectrum ") + c.name + " --vertices 0 -k 3 --json");
    EXPECT_EQ(r.status, 0) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(std::string("warning: ") + c.name), std::string::npos) << c.name << ": " << r.err;
    r = isc(std::string("spectrum ") + c.name + " --vertices 0 -k 3 --strict");
    EXPECT_EQ(r.status, 1) << c.name;
    EXPECT_EQ(lines(r.err), 1) << c.name << ": " << r.err;
    EXPECT_EQ(r.err.rfind(std::string("isc: ") + c.name + ": ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
    r = isc(std::string("info ") + c.name + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(nlohmann::json::parse(r.out)["problems"].empty()) << c.name;
  }
}

// --- the subcommands on good input -------------------------------------------

TEST_F(Cli, InfoReportsExactCounts) {
  const TriMesh sphere = test::icosphere(2);
  write_mesh(file("sphere.ply").string(), sphere);
  const RunResult r = isc("info sphere.ply --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 162);
  EXPECT_EQ(j["faces"], 320);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["boundary_loops"], 0);
  EXPECT_EQ(j["manifold"], true);
  EXPECT_EQ(j["closed"], true);
  EXPECT_TRUE(j["problems"].empty());
  // The area of the triangles as written (PLY keeps every bit), summed here
  // from cross products; a little under the sphere's 4π.
  double area = 0.0;
  for (Eigen::Index f = 0; f < sphere.F.rows(); ++f) {
    const Eigen::Vector3d p = sphere.V.row(sphere.F(f, 0)), q = sphere.V.row(sphere.F(f, 1)),
                          t = sphere.V.row(sphere.F(f, 2));
    area += 0.5 * (q - p).cross(t - p).norm();
  }
  EXPECT_NEAR(j["area"].get<double>(), area, 1e-12 * area);
  EXPECT_LT(area, 4 * M_PI);
  EXPECT_EQ(isc("info sphere.ply").status, 0);
}

TEST_F(Cli, SpectrumJsonHasAscendingEigenvalues) {
  write_mesh(file("torus.obj").string(), test::torus(30, 12));
  for (const char* kind : {"graph", "normalized", "cotan", "idt"}) {
    const RunResult r = isc(std::string("spectrum torus.obj --vertices 0 -k 40 --json --laplacian ") + kind);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["vertices"], 360);
    EXPECT_EQ(j["laplacian"], kind);
    const auto values = j["eigenvalues"].get<std::vector<double>>();
    ASSERT_EQ(values.size(), 40u);
    EXPECT_NEAR(values[0], 0.0, 1e-8);
    EXPECT_TRUE(std::is_sorted(values.begin(), values.end()));
  }
}

TEST_F(Cli, SpectrumRefusesTooManyEigenpairs) {
  write_mesh(file("small.off").string(), test::icosphere(1));
  const RunResult r = isc("spectrum small.off --vertices 0 -k 300");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("small.off: spectrum: k = 300 is out of range"), std::string::npos) << r.err;
}

TEST_F(Cli, SimplifyWritesTheRequestedVertexCount) {
  write_mesh(file("sphere.off").string(), test::icosphere(4));
  const RunResult r = isc("simplify sphere.off -n 500 -o small.ply");
  ASSERT_EQ(r.status, 0) << r.err;
  const TriMesh out = read_mesh(file("small.ply").string());
  EXPECT_NEAR(static_cast<double>(out.V.rows()), 500.0, 5.0);
  EXPECT_EQ(isc("simplify sphere.off -n 500 -o small.stl").status, 1);
  EXPECT_FALSE(fs::exists(file("small.stl")));
}

TEST_F(Cli, AFailedDescribeLeavesNoFoldersBehind) {
  // -o x/y/z makes three folders; a run that writes nothing removes all
  // three, and leaves a folder that was there before.
  write_text("broken.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n");  // truncated
  fs::create_directories(file("there"));
  for (const std::string out : {"x/y/z", "there/y/z"}) {
    const RunResult r = isc("describe broken.off -o " + out);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
  }
  EXPECT_FALSE(fs::exists(file("x")));
  EXPECT_TRUE(fs::exists(file("there")));
  EXPECT_FALSE(fs::exists(file("there/y")));
}

TEST_F(Cli, AnInterruptedRunLeavesWholePairsAndNoTemporaries) {
  // SIGTERM at a spread of moments through describe runs that write a pair
  // per mesh, and through classify runs that fill the cache: whenever it
  // lands, every output is whole and paired, and no temporary is left.
  for (int i = 0; i < 4; ++i)
    write_mesh(file("m" + std::to_string(i) + ".off").string(), test::rigid_motion(test::icosphere(3), 5u + i, 1.0));
  const std::string fast = " --vertices 0 --samples 60 -k 40 --times log:4 --threads 1";
  int interrupted = 0;
  for (int k = 0; k < 12; ++k) {
    const std::string delay = std::to_string(0.02 + 0.05 * k);
    fs::remove_all(file("out"));
    const RunResult r = run_shell("timeout -s TERM " + delay + " '" + ISC_TOOL +
                                  "' describe m0.off m1.off m2.off m3.off -o out" + fast);
    interrupted += r.status == 124;  // timeout's status when it sent the signal
    EXPECT_TRUE(r.status == 0 || r.status == 124) << r.status << " " << r.err;
    std::set<std::string> stems_yml, stems_png;
    if (fs::exists(file("out")))
      for (const auto& e : fs::directory_iterator(file("out"))) {
        const std::string name = e.path().filename().string();
        EXPECT_EQ(name.find(".tmp-"), std::string::npos) << "left after " << delay << " s: " << name;
        if (name.size() > 7 && name.compare(name.size() - 7, 7, ".yml.gz") == 0)
          stems_yml.insert(name.substr(0, name.size() - 7));
        if (name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0)
          stems_png.insert(name.substr(0, name.size() - 4));
      }
    EXPECT_EQ(stems_yml, stems_png) << "after " << delay << " s";
    // Two outputs of one run, and the cache's entries.
    fs::remove(file("hks.ply"));
    fs::remove(file("hks.csv"));
    run_shell("timeout -s TERM " + delay + " '" + ISC_TOOL + "' hks m1.off -o hks.ply --csv hks.csv -k 40");
    EXPECT_EQ(fs::exists(file("hks.ply")), fs::exists(file("hks.csv"))) << "after " << delay << " s";
    run_shell("timeout -s TERM " + delay + " '" + ISC_TOOL + "' classify m2.off m3.off --cache cache");
    for (const fs::path& folder : {dir_, file("cache")}) {
      if (!fs::exists(folder)) continue;
      for (const auto& e : fs::directory_iterator(folder))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
    }
  }
  // The spread reached into the runs, not only past their end.
  EXPECT_GT(interrupted, 2);
}

TEST_F(Cli, RunningOutOfMemoryNamesTheFile) {
  // Once "isc: out of memory", which does not say which input was too
  // large, nor at which stage. The Lanczos basis for 1400 eigenpairs of
  // 10 242 vertices (2100 vectors, 172 MB in one allocation) does not fit in
  // 150 MB; 1400 keeps within the solver's work limit (kMaxSpectraWork),
  // which 2000 would pass.
  write_mesh(file("big.off").string(), test::icosphere(5));
  const RunResult r = isc_bounded("spectrum big.off --vertices 0 -k 1400", {60, 150LL << 10});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "isc: big.off: out of memory while computing its spectrum\n");
  EXPECT_TRUE(r.out.empty());
}

TEST_F(Cli, ACacheHitSaysTheRepairsOfTheRunThatMadeTheEntry) {
  // Once silent: a hit skipped the intake, and with it the warnings.
  TriMesh mesh = test::icosphere(3);
  mesh.V.conservativeResize(mesh.V.rows() + 1, 3);
  mesh.V.row(mesh.V.rows() - 1) << 9.0, 9.0, 9.0;  // used by no face
  write_mesh(file("sphere.off").string(), mesh);
  const std::string run = "classify sphere.off --cache cache";
  const RunResult cold = isc(run), warm = isc(run);
  ASSERT_EQ(cold.status, 0) << cold.err;
  ASSERT_EQ(warm.status, 0) << warm.err;
  EXPECT_EQ(cold.err, "isc: warning: sphere.off: removed 1 unused vertex\n");
  EXPECT_EQ(warm.err, cold.err);
  EXPECT_EQ(warm.out, cold.out);
}

TEST_F(Cli, WroteLinesAreOneLineWhateverTheName) {
  // A name holding a line break or an escape sequence is shown escaped, as
  // every other report is, not as a second line or a terminal command.
  write_mesh(file("sphere.off").string(), test::icosphere(3));
  const RunResult r = isc("simplify sphere.off -n 200 -o \"$(printf 'two\\nlines\\033[2J.ply')\"");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(file("two\nlines\x1b[2J.ply")));
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("isc: wrote two\\nlines\\x1b[2J.ply (", 0), 0u) << r.err;
}

TEST_F(Cli, HksWritesAColouredPlyAndCsv) {
  write_mesh(file("torus.off").string(), test::torus(40, 16));
  const RunResult r = isc("hks torus.off --vertices 300 -k 50 -o hks.ply --csv hks.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const TriMesh out = read_mesh(file("hks.ply").string());
  EXPECT_NEAR(static_cast<double>(out.V.rows()), 300.0, 3.0);
  const std::string ply = slurp(file("hks.ply"));
  EXPECT_NE(ply.find("property uchar red"), std::string::npos);
  const std::string csv = slurp(file("hks.csv"));
  EXPECT_EQ(lines(csv), out.V.rows() + 1);
  EXPECT_EQ(csv.rfind("vertex,", 0), 0u);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  // The colours are the CSV's signature, each column scaled to [0, 1], the
  // columns averaged, on the blue-green-yellow-red ramp (to one unit: the
  // CSV keeps 9 digits).
  std::istringstream rows(csv);
  std::string line;
  std::getline(rows, line);
  Eigen::MatrixXd h(out.V.rows(), std::count(line.begin(), line.end(), ','));
  for (Eigen::Index v = 0; v < h.rows() && std::getline(rows, line); ++v) {
    std::istringstream fields(line);
    std::string field;
    std::getline(fields, field, ',');
    for (Eigen::Index t = 0; t < h.cols() && std::getline(fields, field, ','); ++t) h(v, t) = std::stod(field);
  }
  for (Eigen::Index t = 0; t < h.cols(); ++t) {
    const double lo = h.col(t).minCoeff(), hi = h.col(t).maxCoeff();
    h.col(t) = (h.col(t).array() - lo) / (hi - lo);
  }
  const RgbColors expected = blue_green_yellow_red(h.rowwise().mean());
  const auto colors = test::ply_colors(ply);
  ASSERT_EQ(colors.size(), static_cast<std::size_t>(out.V.rows()));
  int off = 0;
  for (std::size_t v = 0; v < colors.size(); ++v)
    for (int c = 0; c < 3; ++c)
      off += std::abs(colors[v][static_cast<std::size_t>(c)] - expected(static_cast<Eigen::Index>(v), c)) > 1;
  EXPECT_EQ(off, 0) << "colour channels more than one unit from the ramp";
  EXPECT_TRUE(outputs_besides({"torus.off", "hks.ply", "hks.csv"}).empty());
}

TEST_F(Cli, HksLeavesNoOutputWhenItFails) {
  write_mesh(file("small.off").string(), test::icosphere(1));
  RunResult r = isc("hks small.off --vertices 0 -k 300 -o hks.ply --csv hks.csv");
  EXPECT_EQ(r.status, 1);
  r = isc("hks small.off --vertices 0 -k 10 -o hks.off");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("hks.off"), std::string::npos) << r.err;
  r = isc("hks small.off --vertices 0 -k 10 -o hks.ply --csv no/such/folder/h.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(outputs_besides({"small.off"}).empty());
}

TEST_F(Cli, HksOfTheCgalManHasTheDefaultVertexCount) {
  if (!fs::exists(cgal_mesh("man.off"))) GTEST_SKIP() << "libcgal-demo's man.off not unpacked in " ISC_DATA_DIR;
  const RunResult r = isc("hks '" + cgal_mesh("man.off") + "' -o man.ply");
  ASSERT_EQ(r.status, 0) << r.err;
  const TriMesh out = read_mesh(file("man.ply").string());
  EXPECT_NEAR(static_cast<double>(out.V.rows()), 2000.0, 20.0);
}

// --- describe ----------------------------------------------------------------

TEST_F(Cli, DescribeWritesMatrixAndPictureAndJson) {
  write_mesh(file("torus.off").string(), test::torus(40, 25));
  write_mesh(file("sphere.ply").string(), test::icosphere(3));
  RunResult r = isc("describe torus.off sphere.ply -o out --vertices 800 --samples 200 -k 60 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["file"], "torus.off");
  EXPECT_EQ(j[0]["rows"], 200);
  EXPECT_EQ(j[0]["cols"], 12);
  EXPECT_EQ(j[0]["output"], "out/torus.yml.gz");
  for (const char* f : {"out/torus.yml.gz", "out/torus.png", "out/sphere.yml.gz", "out/sphere.png"})
    EXPECT_TRUE(fs::exists(file(f))) << f;
  // A second run gives the same bytes.
  const std::string first = slurp(file("out/torus.yml.gz"));
  r = isc("describe torus.off -o again --vertices 800 --samples 200 -k 60");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(file("again/torus.yml.gz")), first);
}

TEST_F(Cli, DescribeGoesOnAfterAFailedMeshAndEndsWithStatusOne) {
  write_mesh(file("good.off").string(), test::torus(40, 25));
  write_text("bad.off", "OFF\n3 1 0\n0 0 0\n");
  const RunResult r = isc("describe bad.off good.off -o out --vertices 800 --samples 100 -k 40");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("isc: bad.off: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 2 meshes failed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(file("out/good.yml.gz")));
  EXPECT_FALSE(fs::exists(file("out/bad.yml.gz")));
  EXPECT_FALSE(fs::exists(file("out/bad.png")));
}

TEST_F(Cli, DescribeRefusesBadRequestsOnOneLine) {
  write_mesh(file("small.off").string(), test::icosphere(2));  // 162 vertices
  RunResult r = isc("describe small.off -o out --vertices 0");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("small.off: descriptor: the mesh has 162 vertices, fewer than the 500 samples"),
            std::string::npos)
      << r.err;
  r = isc("describe small.off -o out --vertices 0 --samples 50 --radii 5,10 --absolute-radii -k 20");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("larger than the shape"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file("out/small.yml.gz")));
  for (const char* args :
       {"describe small.off", "describe small.off -o out --radii 0.3,0.2", "describe small.off -o out --order random",
        "describe a/x.off b/x.off -o out", "describe small.off --chart-vertex 3"}) {
    r = isc(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
  }
}

// Exact geodesics on a cone (resampled to the default 2000 vertices) would
// take minutes: its flat sides keep every window of CGAL's exact algorithm
// alive. The default limit refuses them within seconds, projecting from
// the first 17 samples, on one line that says what to use instead, and
// leaves nothing, in the cache neither. (The only run of this cone: the
// library's test of the limit, FarthestPointTest.ExactSamplingPastTheWork
// LimitIsRefused, uses small limits on a small sphere.)
TEST_F(Cli, DescribeRefusesExactGeodesicsThatWouldTakeMinutes) {
  write_mesh(file("cone.off").string(), test::closed_cone(25, 40));
  const RunResult r = isc("describe cone.off -o out --geodesic exact --cache cache");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("isc: cone.off: sampling: exact geodesics from 500 samples would unfold about "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("for the first 17)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("use the heat method (--geodesic heat)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file("out")));
  int entries = 0;
  if (fs::exists(file("cache")))
    for (const auto& e : fs::recursive_directory_iterator(file("cache"))) entries += e.is_regular_file();
  EXPECT_EQ(entries, 0);
}

TEST_F(Cli, DescribeShardsFillTheCacheThatBuildBankReads) {
  std::string manifest = "file,class\n", meshes;
  for (int i = 0; i < 6; ++i) {
    const std::string name = "m" + std::to_string(i) + ".off";
    TriMesh mesh = i % 2 == 0 ? test::torus(24 + i, 12, 1.0, 0.3) : test::icosphere(3);
    mesh.V *= 1.0 + 0.1 * i;  // every file its own bytes: its own cache entry
    write_mesh(file(name).string(), mesh);
    manifest += name + (i % 2 == 0 ? ",torus\n" : ",sphere\n");
    meshes += " " + name;
  }
  write_text("train.csv", manifest);
  const std::string options = " --vertices 300 --samples 60 -k 40";
  std::set<std::string> described;
  std::size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    const RunResult r =
        isc("describe" + meshes + " --cache cache --json --shard " + std::to_string(k) + "/3" + options);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const auto& line : nlohmann::json::parse(r.out)) {
      described.insert(line["file"].get<std::string>());
      EXPECT_FALSE(line["cached"].get<bool>());
      EXPECT_FALSE(line.contains("output")) << "no -o: no files";
      ++total;
    }
  }
  EXPECT_EQ(total, 6u) << "each mesh in exactly one shard";
  EXPECT_EQ(described.size(), 6u);
  const auto entries = [&] {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(file("cache"))) n += e.path().extension() == ".isc";
    return n;
  };
  ASSERT_EQ(entries(), 6u);
  // A mesh's shard follows from its path alone: listed alone, in another
  // order or among others, it stays in the shard it was in.
  RunResult r = isc("describe m5.off m0.off --cache cache --json --shard 2/3" + options);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& line : nlohmann::json::parse(r.out)) EXPECT_TRUE(line["cached"].get<bool>());
  // build-bank finds every descriptor: it stores nothing, and its bank is
  // that of a run without the cache.
  r = isc("build-bank train.csv -o cached.iscbank --cache cache" + options);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(entries(), 6u);
  r = isc("build-bank train.csv -o fresh.iscbank --no-cache" + options);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(file("cached.iscbank")), slurp(file("fresh.iscbank")));
  for (const char* shard : {"0/3", "4/3", "1/0", "a/b", "3", "1/3/5", "-1/3", " 1/3"}) {
    r = isc("describe m0.off --cache cache --shard '" + std::string(shard) + "'" + options);
    EXPECT_EQ(r.status, 2) << shard << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << shard << ": " << r.err;
    EXPECT_NE(r.err.find("--shard takes K/N"), std::string::npos) << r.err;
  }
}

TEST_F(Cli, DescribeDrawsAChart) {
  write_mesh(file("torus.off").string(), test::torus(40, 25));
  const RunResult r = isc("describe torus.off --vertices 800 -k 40 --chart-vertex 10 --chart-ply chart.ply");
  ASSERT_EQ(r.status, 0) << r.err;
  const TriMesh chart = read_mesh(file("chart.ply").string());
  EXPECT_EQ(chart.V.rows(), 800);
  // The centre white, the landmarks black (at most rings x bins = 12 of
  // them), the vertices outside the chart grey, and some of each.
  const auto colors = test::ply_colors(slurp(file("chart.ply")));
  ASSERT_EQ(colors.size(), 800u);
  std::size_t white = 0, black = 0, grey = 0;
  for (std::size_t v = 0; v < colors.size(); ++v) {
    white += colors[v] == std::array<int, 3>{255, 255, 255};
    black += colors[v] == std::array<int, 3>{0, 0, 0};
    grey += colors[v] == std::array<int, 3>{190, 190, 190};
  }
  EXPECT_EQ(colors[10], (std::array<int, 3>{255, 255, 255})) << "the centre, vertex 10";
  EXPECT_EQ(white, 1u);
  EXPECT_GE(black, 4u);
  EXPECT_LE(black, 12u);
  EXPECT_GT(grey, 0u);
  EXPECT_LT(grey + black + white, 800u) << "the bins have colours";
}

TEST_F(Cli, DescribeWithOtherSignatures) {
  write_mesh(file("torus.off").string(), test::torus(40, 25));
  RunResult r = isc("describe torus.off -o wks --vertices 0 --samples 50 -k 40 --signature wks --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j[0]["cols"], 12);
  r =
      isc("describe torus.off -o both --vertices 0 --samples 50 -k 40 --signature hks+wks+sihks --field all "
          "--times log:3 --energies 5 --frequencies 2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j[0]["cols"], 3 * 4 * (3 + 5 + 2));
  r = isc("describe torus.off -o mean --vertices 0 --samples 50 -k 40 --signature sihks+hks --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)[0]["cols"], 3 * 4 * 2);  // a mean field per signature

  r = isc("describe torus.off -o out --signature bogus");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("unknown signature 'bogus' (expected hks, wks or sihks)"), std::string::npos) << r.err;
  r = isc("describe torus.off -o out --signature hks+hks");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("names hks twice"), std::string::npos) << r.err;
  r = isc("describe torus.off -o out --signature wks --energies 1");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(file("out")));
  r = isc("describe --help");
  EXPECT_NE(r.out.find("--signature"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace isc
