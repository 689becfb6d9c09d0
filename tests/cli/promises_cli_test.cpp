// Promises of README.md that no other test checks, each at the command
// line: the line charts where their data puts them, the colours of
// `match --ply`, files over 8 GiB refused unread, a closed pipe on standard
// output, `--solver dense`, `-k auto`, `--seed`, every subcommand's `--help`
// and the descriptor writer on a full disk.

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "isc/io/mesh_io.h"
#include "isc/report/png.h"
#include "support/cli_fixture.h"
#include "support/files.h"
#include "support/match_csv.h"
#include "support/ply_colors.h"
#include "support/shapes.h"

extern char** environ;

namespace isc {
namespace {

// --- helpers -----------------------------------------------------------------

/// match's colour of a point from its place in a box: x, y, z to red, green,
/// blue, 40 at the box's low side, 255 at its high side (cmd_match.cpp).
std::array<int, 3> box_colour(const Eigen::RowVector3d& p, const Eigen::RowVector3d& lo, const Eigen::RowVector3d& hi) {
  std::array<int, 3> c{};
  for (int k = 0; k < 3; ++k)
    c[static_cast<std::size_t>(k)] = static_cast<int>(std::lround(40.0 + 215.0 * (p[k] - lo[k]) / (hi[k] - lo[k])));
  return c;
}

/// What curve_plot.h states of the chart's geometry.
constexpr int kChartCols = 608, kChartRows = 424;
int chart_column(double x, double x0, double x1) {
  return 64 + static_cast<int>(std::lround((x - x0) / (x1 - x0) * 520));
}
int chart_row(double y) { return 48 + static_cast<int>(std::lround((1.0 - y) * 320)); }
const cv::Vec3b kFirstCurve(180, 119, 31), kSecondCurve(14, 127, 255);

std::vector<double> doubles(const nlohmann::json& j) { return j.get<std::vector<double>>(); }

// --- the line charts ---------------------------------------------------------

TEST_F(Cli, EvaluateMatchesPlotsBothCurvesWhereItsJsonPutsThem) {
  const TriMesh mesh = test::bumpy_torus(30, 20);
  write_mesh(file("a.off").string(), mesh);
  write_mesh(file("c.off").string(), test::rigid_motion(mesh, 5, 2.0));
  write_text("m.csv", "file,class\na.off,torus\nc.off,torus\n");
  const RunResult r =
      isc("evaluate-matches m.csv --json --plot curve.png --vertices 0 --threads 2 --error-samples 200");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const std::vector<double> x = doubles(j["thresholds"]), curve = doubles(j["curve"]), chance = doubles(j["chance"]);
  ASSERT_EQ(x.size(), 26u);
  const cv::Mat image = read_png(file("curve.png").string());
  ASSERT_EQ(image.type(), CV_8UC3);
  ASSERT_EQ(image.cols, kChartCols);
  ASSERT_EQ(image.rows, kChartRows);
  // The chance curve is drawn last: every dot of it is there. The match
  // curve's dots are, where the chance curve's do not cover them.
  int seen = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int cx = chart_column(x[i], x.front(), x.back());
    EXPECT_EQ(image.at<cv::Vec3b>(chart_row(chance[i]), cx), kSecondCurve) << "chance at " << x[i];
    if (std::abs(chart_row(curve[i]) - chart_row(chance[i])) > 8) {
      EXPECT_EQ(image.at<cv::Vec3b>(chart_row(curve[i]), cx), kFirstCurve) << "curve at " << x[i];
      ++seen;
    }
  }
  EXPECT_GE(seen, 10) << "the curves should part on this easy pair";
}

TEST_F(Cli, EvaluateRetrievalPlotsThePrecisionRecallCurveOfItsJson) {
  std::string manifest = "file,class\n";
  for (int i = 0; i < 3; ++i) {
    const auto s = static_cast<unsigned>(i);
    const std::string n = std::to_string(i);
    write_mesh(file("sphere" + n + ".off").string(), test::rigid_motion(test::icosphere(2), 10u + s, 1.0 + 0.5 * i));
    write_mesh(file("torus" + n + ".off").string(),
               test::rigid_motion(test::torus(24 + 2 * i, 12, 1.0, 0.35), 20u + s, 1.0 + 0.3 * i));
    manifest += "sphere" + n + ".off,sphere\ntorus" + n + ".off,torus\n";
  }
  write_text("set.csv", manifest);
  const RunResult r =
      isc("evaluate-retrieval set.csv --by template --json --plot pr.png --cache c --vertices 0 --samples 40 -k 30 "
          "--times log:4 --quantiles 10");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::vector<double> recall = doubles(j["precision_recall"]["recall"]),
                      precision = doubles(j["precision_recall"]["precision"]);
  ASSERT_EQ(recall.size(), 20u);
  // The curve starts at recall 0 with the first level's precision.
  recall.insert(recall.begin(), 0.0);
  precision.insert(precision.begin(), precision.front());
  const cv::Mat image = read_png(file("pr.png").string());
  ASSERT_EQ(image.size(), cv::Size(kChartCols, kChartRows));
  for (std::size_t i = 0; i < recall.size(); ++i)
    EXPECT_EQ(image.at<cv::Vec3b>(chart_row(precision[i]), chart_column(recall[i], 0.0, 1.0)), kFirstCurve)
        << "recall " << recall[i] << ", precision " << precision[i];
}

// --- match --ply -------------------------------------------------------------

class MatchPly : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    a_ = test::bumpy_torus(30, 20);
    b_ = test::rigid_motion(a_, 4, 1.5);
    write_mesh(file("a.off").string(), a_);
    write_mesh(file("b.off").string(), b_);
  }
  /// The colours of both.ply, A's rows then B's.
  void read_colours(std::vector<std::array<int, 3>>& a, std::vector<std::array<int, 3>>& b) const {
    const auto all = test::ply_colors(slurp(file("both.ply")));
    ASSERT_EQ(all.size(), static_cast<std::size_t>(a_.V.rows() + b_.V.rows()));
    a.assign(all.begin(), all.begin() + a_.V.rows());
    b.assign(all.begin() + a_.V.rows(), all.end());
  }
  TriMesh a_, b_;
};

TEST_F(MatchPly, FmapColoursBByPositionAndAByItsImage) {
  const RunResult r = isc("match a.off b.off -o m.csv --ply both.ply --vertices 0 --threads 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<test::MatchRow> pairs = test::read_match_csv(slurp(file("m.csv")));
  ASSERT_EQ(pairs.size(), static_cast<std::size_t>(a_.V.rows()));
  std::vector<std::array<int, 3>> ca, cb;
  read_colours(ca, cb);
  // B: its own position in its bounding box.
  const Eigen::RowVector3d lo = b_.V.colwise().minCoeff(), hi = b_.V.colwise().maxCoeff();
  std::set<std::array<int, 3>> distinct;
  for (Eigen::Index v = 0; v < b_.V.rows(); ++v) {
    EXPECT_EQ(cb[static_cast<std::size_t>(v)], box_colour(b_.V.row(v), lo, hi)) << "B vertex " << v;
    distinct.insert(cb[static_cast<std::size_t>(v)]);
  }
  EXPECT_GT(distinct.size(), 300u) << "a colouring by position has many colours";
  // A: each vertex in the colour of the B vertex it is matched to.
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    ASSERT_EQ(pairs[i].a, static_cast<int>(i));
    EXPECT_EQ(ca[i], cb[static_cast<std::size_t>(pairs[i].b)]) << "A vertex " << i << " -> " << pairs[i].b;
  }
}

TEST_F(MatchPly, AssignmentPaintsEachPairInTheColourOfItsPointOfA) {
  const RunResult r =
      isc("match a.off b.off -o m.csv --ply both.ply --vertices 0 --samples 60 -k 40 --threads 2 --method assignment");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<test::MatchRow> pairs = test::read_match_csv(slurp(file("m.csv")));
  ASSERT_EQ(pairs.size(), 60u);
  std::vector<std::array<int, 3>> ca, cb;
  read_colours(ca, cb);
  const Eigen::RowVector3d lo = a_.V.colwise().minCoeff(), hi = a_.V.colwise().maxCoeff();
  for (const test::MatchRow& p : pairs) {
    const std::array<int, 3> expected = box_colour(a_.V.row(p.a), lo, hi);
    EXPECT_EQ(ca[static_cast<std::size_t>(p.a)], expected) << "A point " << p.a;
    EXPECT_EQ(cb[static_cast<std::size_t>(p.b)], expected) << "B point " << p.b << " (matched to " << p.a << ")";
  }
  // Away from every matched point (beyond 2% of √area), grey.
  const std::array<int, 3> grey = {200, 200, 200};
  const int greys = static_cast<int>(std::count(ca.begin(), ca.end(), grey));
  EXPECT_GT(greys, 0);
  EXPECT_LT(greys, static_cast<int>(ca.size()));
}

// --- files over 8 GiB --------------------------------------------------------

TEST_F(Cli, FilesOver8GiBAreRefusedUnread) {
  // Sparse: no disk used, nothing to read in the time allowed. Removed at
  // the end, so that no copy of the build tree meets 32 GiB of them.
  const std::uint64_t size = (std::uint64_t{8} << 30) + 1;
  struct Remove {
    fs::path dir;
    ~Remove() {
      for (const char* name : {"big.off", "big.ply", "big.obj", "big.stl"}) fs::remove(dir / name);
    }
  } remove{dir_};
  for (const char* name : {"big.off", "big.ply", "big.obj", "big.stl"}) {
    const int fd = ::open(file(name).c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_GE(fd, 0);
    const bool made = ::ftruncate(fd, static_cast<off_t>(size)) == 0;
    ::close(fd);
    if (!made) GTEST_SKIP() << "cannot make a sparse file of 8 GiB here";
  }
  Bounds bounds;
  bounds.seconds = 10;
  bounds.memory_kib = 1LL << 20;  // 1 GiB: the file was not read into memory
  const std::string why = ": longer than 8589934592 bytes, the most an input may hold\n";
  for (const std::string name : {"big.off", "big.ply", "big.obj", "big.stl"}) {
    const auto start = std::chrono::steady_clock::now();
    const RunResult r = isc_bounded("info " + name, bounds);
    EXPECT_EQ(r.status, 1) << name << ": " << r.err;
    EXPECT_EQ(r.err, "isc: " + name + why);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0) << name;
  }
  // Through the cache's hashing and the computing commands too.
  for (const std::string command :
       {"describe big.off -o out --cache c", "describe big.off -o out", "hks big.off -o h.ply", "spectrum big.off"}) {
    const RunResult r = isc_bounded(command, bounds);
    EXPECT_EQ(r.status, 1) << command << ": " << r.err;
    EXPECT_EQ(r.err, "isc: big.off" + why) << command;
  }
  EXPECT_FALSE(fs::exists(file("out")));
  EXPECT_FALSE(fs::exists(file("h.ply")));
}

// --- a closed pipe on standard output ----------------------------------------

/// Runs isc with standard output a pipe whose reading end is already
/// closed (the reader gone before the first write); stderr captured.
RunResult isc_into_closed_pipe(const fs::path& dir, const std::vector<std::string>& args) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  ::close(fds[0]);
  const std::string err_path = (dir / ".stderr").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  std::vector<std::string> argv_strings = {ISC_TOOL};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  // SIGPIPE as a shell leaves it (default: death), so isc must ignore it itself.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  const std::string cwd = fs::current_path().string();
  fs::current_path(dir);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, ISC_TOOL, &actions, &attr, argv.data(), environ);
  fs::current_path(cwd);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[1]);
  RunResult r;
  EXPECT_EQ(spawned, 0);
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.err = slurp(err_path);
  fs::remove(err_path);
  return r;
}

TEST_F(Cli, AClosedPipeOnStandardOutputIsAnError) {
  write_mesh(file("sphere.off").string(), test::icosphere(2));
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"spectrum", "sphere.off", "-k", "5", "--vertices", "0", "--json"},
                                             {"spectrum", "sphere.off", "-k", "5", "--vertices", "0"},
                                             {"info", "sphere.off"},
                                             {"match", "sphere.off", "sphere.off", "--vertices", "0", "--method",
                                              "assignment", "--samples", "30", "-k", "20"},
                                             {"--version"},
                                             {"info", "--help"}}) {
    std::string command;
    for (const auto& a : args) command += a + " ";
    const RunResult r = isc_into_closed_pipe(dir_, args);
    EXPECT_EQ(r.status, 1) << command << ": " << r.err;
    EXPECT_EQ(r.err, "isc: cannot write to standard output (Broken pipe)\n") << command;
  }
  // A reader that leaves after the first byte of more output than a pipe
  // holds (64 KiB; this JSON has 1200 matches, some 97 KB): the rest has
  // nowhere to go.
  write_mesh(file("torus.off").string(), test::bumpy_torus(40, 30));
  const std::string tool = "'" + std::string(ISC_TOOL) + "'";
  const RunResult r = run_shell("bash -c \"set -o pipefail; " + tool +
                                " match torus.off torus.off --vertices 0 --basis 6 --select-at 20 --zoomout-to 30 "
                                "--json 2>err.txt | head -c 1 >/dev/null\"");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(slurp(file("err.txt")), "isc: cannot write to standard output (Broken pipe)\n");
}

// --- --solver dense ----------------------------------------------------------

std::vector<double> eigenvalues(const RunResult& r) {
  EXPECT_EQ(r.status, 0) << r.err;
  if (r.status != 0) return {};
  return doubles(nlohmann::json::parse(r.out)["eigenvalues"]);
}

TEST_F(Cli, DenseSolverAgreesWithSpectraAndWithTheIcosahedron) {
  // The icosahedron's graph Laplacian: 0, 5 − √5 (three times), 6 (five),
  // 5 + √5 (three), the last of which spectrum leaves out (k < #V).
  write_mesh(file("ico.off").string(), test::icosphere(0));
  const double s5 = std::sqrt(5.0);
  const std::vector<double> exact = {0, 5 - s5, 5 - s5, 5 - s5, 6, 6, 6, 6, 6, 5 + s5, 5 + s5};
  for (const char* solver : {"spectra", "dense"}) {
    const RunResult r =
        isc(std::string("spectrum ico.off --vertices 0 --laplacian graph -k 11 --json --solver ") + solver);
    const std::vector<double> values = eigenvalues(r);
    ASSERT_EQ(values.size(), exact.size()) << solver;
    for (std::size_t i = 0; i < exact.size(); ++i) EXPECT_NEAR(values[i], exact[i], 1e-9) << solver << " " << i;
    EXPECT_EQ(nlohmann::json::parse(r.out)["solver"], solver);
  }
  // A mesh with no symmetry to help, every operator.
  write_mesh(file("torus.off").string(), test::bumpy_torus(24, 12));
  for (const char* laplacian : {"graph", "normalized", "cotan", "idt"}) {
    const std::string command = std::string("spectrum torus.off --vertices 0 -k 40 --json --laplacian ") + laplacian;
    const std::vector<double> lanczos = eigenvalues(isc(command + " --solver spectra"));
    const std::vector<double> dense = eigenvalues(isc(command + " --solver dense"));
    ASSERT_EQ(lanczos.size(), 40u) << laplacian;
    ASSERT_EQ(dense.size(), 40u) << laplacian;
    for (std::size_t i = 0; i < 40; ++i)
      EXPECT_NEAR(dense[i], lanczos[i], 1e-8 * std::max(1.0, std::abs(lanczos[i]))) << laplacian << " " << i;
    EXPECT_GT(dense.back(), dense[1]) << laplacian;
  }
}

// --- -k auto -----------------------------------------------------------------

/// hks --csv's matrix (header vertex,t1,...; a row per vertex).
Eigen::MatrixXd read_hks_csv(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const auto cols = static_cast<Eigen::Index>(std::count(line.begin(), line.end(), ','));
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string field;
    std::getline(fields, field, ',');  // the vertex
    rows.emplace_back();
    while (std::getline(fields, field, ',')) rows.back().push_back(std::stod(field));
  }
  Eigen::MatrixXd h(static_cast<Eigen::Index>(rows.size()), cols);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (static_cast<Eigen::Index>(rows[i].size()) != cols) return {};
    for (Eigen::Index j = 0; j < cols; ++j) h(static_cast<Eigen::Index>(i), j) = rows[i][static_cast<std::size_t>(j)];
  }
  return h;
}

TEST_F(Cli, AutoKIsTheSmallestKWhoseTruncationErrorIsBelowOneInAMillion) {
  const TriMesh mesh = test::bumpy_torus(24, 12);
  write_mesh(file("torus.off").string(), mesh);
  // The graph Laplacian D − A of the mesh, built here, and its whole
  // spectrum by a dense solver: the k README promises, found independently.
  const auto n = static_cast<Eigen::Index>(mesh.V.rows());
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  std::set<std::pair<int, int>> edges;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int e = 0; e < 3; ++e) edges.insert(std::minmax(mesh.F(f, e), mesh.F(f, (e + 1) % 3)));
  for (const auto& [i, j] : edges) {
    L(i, j) = L(j, i) = -1.0;
    L(i, i) += 1.0;
    L(j, j) += 1.0;
  }
  const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(L).eigenvalues();
  for (const double t_min : {2.5, 5.0, 20.0}) {
    Eigen::Index expected = 0;  // 1-based: λ_1 = 0
    while (expected < n && std::exp(-lambda[expected] * t_min) >= 1e-6) ++expected;
    ++expected;
    ASSERT_LT(expected, n) << t_min;
    // Not a knife edge: the chosen eigenvalue is clearly past the bound,
    // the one before clearly short of it.
    const double bound = std::log(1e6) / t_min;
    ASSERT_GT(lambda[expected - 1], bound * (1 + 1e-6)) << t_min;
    ASSERT_LT(lambda[expected - 2], bound * (1 - 1e-6)) << t_min;
    std::ostringstream times;
    times << t_min << "," << 2 * t_min;
    const std::string common = "hks torus.off --vertices 0 --laplacian graph --times " + times.str();
    const RunResult r = isc(common + " -k auto -o auto.ply --csv auto.csv");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("isc: -k auto chose k = " + std::to_string(expected) + "\n"), std::string::npos)
        << "t_min " << t_min << ": expected k = " << expected << ", got " << r.err;
    // The signature of that k given outright (to the solver's precision:
    // auto solves for more eigenpairs and cuts).
    const RunResult fixed = isc(common + " -k " + std::to_string(expected) + " -o fixed.ply --csv fixed.csv");
    ASSERT_EQ(fixed.status, 0) << fixed.err;
    const Eigen::MatrixXd h_auto = read_hks_csv(slurp(file("auto.csv"))),
                          h_fixed = read_hks_csv(slurp(file("fixed.csv")));
    ASSERT_EQ(h_auto.rows(), n);
    ASSERT_EQ(h_auto.cols(), 2);
    ASSERT_EQ(h_fixed.rows(), n);
    ASSERT_EQ(h_fixed.cols(), 2);
    EXPECT_LT((h_auto - h_fixed).cwiseAbs().maxCoeff(), 1e-6 * h_fixed.cwiseAbs().maxCoeff()) << t_min;
  }
  // The log times follow the spectrum: -k auto cannot choose from them.
  const RunResult log = isc("hks torus.off --vertices 0 -k auto -o log.ply");
  EXPECT_EQ(log.status, 2) << log.err;
  EXPECT_EQ(lines(log.err), 1) << log.err;
}

// --- --seed ------------------------------------------------------------------

TEST_F(Cli, EvaluateMatchesSeedRepeatsAndChangesTheSampledOutput) {
  // B stretched, not an isometry of A: the matches have errors, and which
  // vertices are drawn shows in their mean.
  const TriMesh mesh = test::bumpy_torus(30, 20);
  TriMesh stretched = mesh;
  stretched.V.col(0) *= 1.4;
  write_mesh(file("a.off").string(), mesh);
  write_mesh(file("c.off").string(), stretched);
  write_text("m.csv", "file,class\na.off,torus\nc.off,torus\n");
  const std::string quick = " --json --vertices 0 --threads 2 --basis 6,10 --select-at 20 --zoomout-to 40";
  const std::string common = "evaluate-matches m.csv --error-samples 40" + quick;
  const RunResult first = isc(common + " --seed 7");
  const RunResult again = isc(common + " --seed 7");
  const RunResult other = isc(common + " --seed 8");
  const RunResult fallback = isc(common);  // the default seed, 1
  const RunResult one = isc(common + " --seed 1");
  for (const RunResult* r : {&first, &again, &other, &fallback, &one}) ASSERT_EQ(r->status, 0) << r->err;
  EXPECT_EQ(first.out, again.out);
  EXPECT_EQ(fallback.out, one.out);
  const auto a = nlohmann::json::parse(first.out), b = nlohmann::json::parse(other.out);
  EXPECT_EQ(a["matches"], 40);
  EXPECT_EQ(b["matches"], 40);
  // Another seed draws other vertices of A and other shuffles: the chance
  // level moves, and so, on these 40 of 600 vertices, do the errors.
  EXPECT_NE(a["chance_mean_error"], b["chance_mean_error"]);
  EXPECT_NE(a["mean_error"], b["mean_error"]);
  // Every vertex scored: the seed moves only the chance level.
  const std::string every = "evaluate-matches m.csv" + quick;
  const auto all7 = nlohmann::json::parse(isc(every + " --seed 7").out),
             all8 = nlohmann::json::parse(isc(every + " --seed 8").out);
  EXPECT_EQ(all7["matches"], 600);
  EXPECT_GT(all7["mean_error"].get<double>(), 0.0);
  EXPECT_EQ(all7["curve"], all8["curve"]);
  EXPECT_NE(all7["chance_mean_error"], all8["chance_mean_error"]);
}

// --- --help ------------------------------------------------------------------

/// The help's entry for `option` ("--json", "-o"): its first line and the
/// lines of description that follow it; empty if no entry names it.
std::string help_entry(const std::string& help, const std::string& option) {
  std::istringstream in(help);
  std::string line, entry;
  bool inside = false;
  while (std::getline(in, line)) {
    const bool starts_entry = line.rfind("  -", 0) == 0;
    if (starts_entry) {
      if (inside) break;
      const std::string names = line.substr(2, line.find(' ', 2) - 2);  // "-o,--output"
      std::istringstream list(names);
      std::string name;
      while (std::getline(list, name, ','))
        if (name == option) inside = true;
    } else if (inside && line.rfind("      ", 0) != 0) {
      break;
    }
    if (inside) entry += line + "\n";
  }
  return entry;
}

struct HelpPromise {
  std::string option;
  std::string shown;  ///< text the entry must hold ("=idt", "{binary,yaml"), or empty
};

TEST_F(Cli, EveryHelpNamesItsOptionsWithTheDefaultsReadmeStates) {
  // README's "Command line": each subcommand's options and the defaults it
  // states for them.
  const std::vector<HelpPromise> mesh = {
      {"--vertices", "=2000"}, {"--strict", ""}, {"--max-input-vertices", "=10000000"}};
  const std::vector<HelpPromise> descriptor = {
      {"--samples", "=500"},    {"--geodesic", "=heat"}, {"--radii", "=[0.1,0.2,0.3]"}, {"--absolute-radii", ""},
      {"--angular-bins", "=4"}, {"--signature", "=hks"}, {"--energies", "=100"},        {"--frequencies", "=6"},
      {"--field", "=mean"},     {"--time-index", ""},    {"--laplacian", "=idt"},       {"-k", "=300"},
      {"--times", "=log"}};
  const std::vector<HelpPromise> batch = {{"--cache", "~/.cache/isc"}, {"--no-cache", ""}, {"--threads", ""}};
  auto with = [](std::vector<HelpPromise> own, std::initializer_list<const std::vector<HelpPromise>*> shared) {
    for (const auto* s : shared) own.insert(own.end(), s->begin(), s->end());
    return own;
  };
  const std::vector<HelpPromise> order_sorted = {{"--order", "=sorted"}, {"--quantiles", ""}};
  const std::map<std::string, std::vector<HelpPromise>> promises = {
      {"info", {{"--json", ""}}},
      {"simplify", {{"-n", "=2000"}, {"-o", "REQUIRED"}, {"--strict", ""}, {"--max-input-vertices", "=10000000"}}},
      {"spectrum", with({{"--laplacian", "{graph,normalized,cotan,idt}=idt"},
                         {"-k", ""},
                         {"--solver", "{spectra,dense}"},
                         {"--json", ""}},
                        {&mesh})},
      {"hks", with({{"-o", "REQUIRED"}, {"--csv", ""}, {"--times", "=log"}, {"-k", "auto"}, {"--laplacian", "=idt"}},
                   {&mesh})},
      {"describe",
       with({{"-o", ""}, {"--cache", ""}, {"--shard", ""}, {"--json", ""}, {"--chart-vertex", ""}, {"--chart-ply", ""}},
            {&mesh, &descriptor, &order_sorted})},
      {"build-bank", with({{"-o", "REQUIRED"},
                           {"--format", "binary,yaml"},
                           {"--mode", "=all"},
                           {"--points", "Default: 30"},
                           {"--png", ""},
                           {"--skip-failed", ""}},
                          {&mesh, &descriptor, &order_sorted, &batch})},
      {"classify", with({{"--bank", ""}, {"--by", "Default: fused"}, {"--metric", "=ccoeff_normed"}, {"--json", ""}},
                        {&mesh, &descriptor, &order_sorted, &batch})},
      {"compare-metrics", with({{"--loo", ""},
                                {"--bank", ""},
                                {"--test", ""},
                                {"--points", "Default: 30"},
                                {"--markdown", ""},
                                {"--json", ""},
                                {"--plot", ""},
                                {"--predictions", ""}},
                               {&mesh, &descriptor, &order_sorted, &batch})},
      {"evaluate-retrieval", with({{"--bank", ""},
                                   {"--by", "template,matching,fused"},
                                   {"--metric", ""},
                                   {"--points", ""},
                                   {"--json", ""},
                                   {"--distances", ""},
                                   {"--plot", ""}},
                                  {&mesh, &batch})},
      {"match", with({{"-o", ""},
                      {"--ply", ""},
                      {"--top", ""},
                      {"--json", ""},
                      {"--method", "{fmap,assignment}=fmap"},
                      {"--basis", "=[6,8,10,12,15,20,30]"},
                      {"--select-at", "=40"},
                      {"--zoomout-to", "=120"},
                      {"--zoomout-step", "=5"},
                      {"--dense", ""},
                      {"--samples", "=500"},
                      {"--order", "=sampling"},
                      {"--threads", ""}},
                     {&mesh})},
      {"evaluate-matches", with({{"--json", ""},
                                 {"--plot", ""},
                                 {"--seed", "=1"},
                                 {"--threads", ""},
                                 {"--method", "=fmap"},
                                 {"--error-samples", "=0"}},
                                {&mesh})},
  };
  ASSERT_EQ(promises.size(), 11u);
  for (const auto& [command, options] : promises) {
    const RunResult r = isc(command + " --help");
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_TRUE(r.err.empty()) << command << ": " << r.err;
    EXPECT_NE(r.out.find("Usage: "), std::string::npos) << command;
    EXPECT_NE(r.out.find(" " + command + " [OPTIONS]"), std::string::npos) << command << ":\n" << r.out;
    for (const HelpPromise& p : options) {
      const std::string entry = help_entry(r.out, p.option);
      EXPECT_FALSE(entry.empty()) << command << " --help does not name " << p.option << ":\n" << r.out;
      if (!p.shown.empty()) {
        EXPECT_NE(entry.find(p.shown), std::string::npos) << command << " " << p.option << ":\n" << entry;
      }
    }
  }
  // The top level lists all eleven.
  const RunResult top = isc("--help");
  EXPECT_EQ(top.status, 0);
  for (const auto& [command, options] : promises)
    EXPECT_NE(top.out.find("  " + command + " "), std::string::npos) << command << " missing from isc --help";
}

// --- the descriptor writer on a full disk ------------------------------------

TEST_F(Cli, DescribeOnAFullDiskFailsNamingItsOutputAndLeavesNothing) {
  const fs::path full = file("full");
  const test::SmallTmpfs tmpfs(full);
  if (!tmpfs.mounted()) GTEST_SKIP() << tmpfs.why_not();
  write_text("full/filler", std::string(16384, 'x'));  // as much as fits
  write_mesh(file("sphere.off").string(), test::icosphere(2));
  const std::string quick = " --vertices 0 --samples 20 -k 20";
  // Cache off, cache on and empty, cache on and holding the descriptor.
  for (const std::string cache : {"", " --cache c", " --cache c"}) {
    for (const std::string out : {"full", "full/new"}) {
      const RunResult r = isc("describe sphere.off -o " + out + quick + cache);
      EXPECT_EQ(r.status, 1) << out << cache << ": " << r.err;
      EXPECT_EQ(lines(r.err), 1) << r.err;
      const bool names_output = r.err.rfind("isc: " + out + "/sphere.yml.gz: ", 0) == 0 ||
                                r.err.rfind("isc: " + out + "/sphere.png: ", 0) == 0 ||
                                r.err.rfind("isc: " + out + ": ", 0) == 0;
      EXPECT_TRUE(names_output) << "the message names a file the user did not: " << r.err;
      EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
      std::vector<std::string> left;
      for (const auto& e : fs::recursive_directory_iterator(full))
        if (e.path().filename() != "filler") left.push_back(e.path().filename().string());
      EXPECT_TRUE(left.empty()) << out << cache << " left " << left.front();
    }
  }
  // With room, the same command writes both.
  const RunResult ok = isc("describe sphere.off -o room" + quick + " --cache c");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists(file("room/sphere.yml.gz")));
  EXPECT_TRUE(fs::exists(file("room/sphere.png")));
}

TEST_F(Cli, EveryOutputOnAFullDiskIsNamedAsTheUserGaveIt) {
  // Outputs written through a file name (PLY, CSV, PNG) to a temporary
  // once named the temporary (".h.tmp-123-0.ply") in the error.
  const fs::path full = file("full");
  const test::SmallTmpfs tmpfs(full);
  if (!tmpfs.mounted()) GTEST_SKIP() << tmpfs.why_not();
  write_text("full/filler", std::string(16384, 'x'));
  write_mesh(file("sphere.off").string(), test::icosphere(2));
  std::string manifest = "file,class\n";
  for (int i = 0; i < 2; ++i) {
    const std::string n = std::to_string(i);
    write_mesh(file("s" + n + ".off").string(), test::rigid_motion(test::icosphere(2), 10u + i, 1.0 + i));
    write_mesh(file("t" + n + ".off").string(), test::rigid_motion(test::torus(24, 12), 20u + i, 1.0 + i));
    manifest += "s" + n + ".off,sphere\nt" + n + ".off,torus\n";
  }
  write_text("set.csv", manifest);
  const std::string set = " --cache c --vertices 0 --samples 30 -k 20 --times log:4 --quantiles 10";
  const struct {
    std::string command, output;
  } cases[] = {
      {"hks sphere.off --vertices 0 -k 20 -o full/h.ply", "full/h.ply"},
      {"hks sphere.off --vertices 0 -k 20 -o h.ply --csv full/h.csv", "full/h.csv"},
      {"match sphere.off sphere.off --vertices 0 --method assignment --samples 30 -k 20 -o m.csv --ply full/m.ply",
       "full/m.ply"},
      {"evaluate-retrieval set.csv --by template --plot full/pr.png" + set, "full/pr.png"},
      {"compare-metrics --loo set.csv --points 0 --plot full/plots" + set, "full/plots/error_rates.png"},
  };
  for (const auto& c : cases) {
    const RunResult r = isc(c.command);
    EXPECT_EQ(r.status, 1) << c.command << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << c.command << ": " << r.err;
    EXPECT_EQ(r.err.rfind("isc: " + c.output + ": cannot write", 0), 0u) << c.command << ": " << r.err;
    for (const auto& e : fs::recursive_directory_iterator(full))
      EXPECT_EQ(e.path().filename(), "filler") << c.command << " left " << e.path();
  }
  for (const char* kept : {"h.ply", "m.csv"}) EXPECT_FALSE(fs::exists(file(kept))) << kept << " without its pair";
}

}  // namespace
}  // namespace isc
