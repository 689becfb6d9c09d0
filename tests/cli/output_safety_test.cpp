// What an output may never do: replace a file the command reads (a mesh a
// manifest lists too), replace or write a device node, a FIFO or a link in
// the place of what they lead to, die of a file-size limit, name a
// temporary in its error, or leave a new folder behind when interrupted.
// Devices are stand-in nodes made in the test's own folder (mknod, as
// root; the tests skip otherwise), never the system's /dev.

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "isc/io/mesh_io.h"
#include "support/cli_fixture.h"
#include "support/files.h"
#include "support/shapes.h"

namespace isc {
namespace {

class OutputSafety : public Cli {
 protected:
  /// Four small meshes of two classes and their manifest.
  void write_manifest() {
    write_text("list.csv", "file,class\nm0.off,ball\nm1.off,ball\nm2.off,ring\nm3.off,ring\n");
    write_mesh(file("m0.off").string(), test::icosphere(2));
    write_mesh(file("m1.off").string(), test::rigid_motion(test::icosphere(2), 3u, 1.0));
    write_mesh(file("m2.off").string(), test::torus(24, 12));
    write_mesh(file("m3.off").string(), test::rigid_motion(test::torus(24, 12), 4u, 1.0));
  }

  /// A device node `name` in the test's folder; false (and `why` set) when
  /// this process may not make one.
  bool make_node(const std::string& name, mode_t type, unsigned major_number, unsigned minor_number,
                 std::string& why) const {
    if (::geteuid() != 0) {
      why = "needs root to make a stand-in device node";
      return false;
    }
    if (::mknod(file(name).c_str(), type | 0666, makedev(major_number, minor_number)) != 0) {
      why = std::string("cannot make a device node here: ") + std::strerror(errno);
      return false;
    }
    return true;
  }

  mode_t type_of(const std::string& name) const {
    struct stat s;
    return ::lstat(file(name).c_str(), &s) == 0 ? (s.st_mode & S_IFMT) : 0;
  }

  /// No ".tmp-" file in `folder` (the test's folder by default).
  void expect_no_temporaries(const fs::path& folder = {}) const {
    for (const auto& e : fs::directory_iterator(folder.empty() ? dir_ : folder))
      EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }

  /// The bytes `isc simplify m0.off -n 60` writes to a regular file.
  std::string simplified() {
    const RunResult r = isc("simplify m0.off -n 60 -o plain.ply");
    EXPECT_EQ(r.status, 0) << r.err;
    return slurp(file("plain.ply"));
  }
};

TEST_F(OutputSafety, NoOutputReplacesAMeshAManifestLists) {
  // Once every command that reads a manifest computed and then wrote its
  // plot, distances, predictions or bank over a mesh the manifest lists,
  // with exit status 0. Named directly, through a symbolic link or through
  // a hard link, each is refused before any work (status 2).
  write_manifest();
  const std::string before = slurp(file("m1.off"));
  const std::string bank = std::string(ISC_SOURCE_DIR) + "/templates/shrec07-3class.iscbank";
  fs::create_symlink("m1.off", file("soft.off"));
  fs::create_hard_link(file("m1.off"), file("hard.off"));
  for (const std::string& out : std::vector<std::string>{"m1.off", "soft.off", "hard.off"}) {
    for (const std::string& args : std::vector<std::string>{
             "evaluate-retrieval list.csv --distances " + out, "evaluate-retrieval list.csv --plot " + out,
             "evaluate-matches list.csv --plot " + out, "compare-metrics --loo list.csv --predictions " + out,
             "compare-metrics --test list.csv --bank '" + bank + "' --predictions " + out,
             "build-bank list.csv -o " + out}) {
      const RunResult r = isc_bounded(args, {30});
      EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
      EXPECT_NE(r.err.find(out + " is an input of this command"), std::string::npos) << args << "\n" << r.err;
      EXPECT_EQ(lines(r.err), 1) << r.err;
      EXPECT_TRUE(slurp(file("m1.off")) == before) << args;
    }
  }
  EXPECT_EQ(type_of("soft.off"), S_IFLNK);
  expect_no_temporaries();
}

TEST_F(OutputSafety, ACharacterDeviceIsWrittenThroughAndStaysADevice) {
  // A rename over a device node replaced it (as root, -o /dev/null would
  // replace the system's own); a full device said nothing. Stand-ins for
  // /dev/null (1,3) and /dev/full (1,7).
  write_mesh(file("m0.off").string(), test::icosphere(2));
  std::string why;
  if (!make_node("null.ply", S_IFCHR, 1, 3, why) || !make_node("full.ply", S_IFCHR, 1, 7, why)) GTEST_SKIP() << why;
  RunResult r = isc("simplify m0.off -n 60 -o null.ply");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(type_of("null.ply"), S_IFCHR);
  r = isc("simplify m0.off -n 60 -o full.ply");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "isc: full.ply: cannot write file (No space left on device)\n");
  EXPECT_EQ(type_of("full.ply"), S_IFCHR);
  // Two outputs of one run: the device refuses, so the file is not renamed into place.
  r = isc("hks m0.off --vertices 0 -k 20 -o pair.ply --csv full.ply");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "isc: full.ply: cannot write file (No space left on device)\n");
  EXPECT_FALSE(fs::exists(file("pair.ply")));
  expect_no_temporaries();
}

TEST_F(OutputSafety, ABlockDeviceOrASocketIsRefusedBeforeAnyWork) {
  write_mesh(file("m0.off").string(), test::icosphere(2));
  std::string why;
  // Loop device 250: a node no disk stands behind here.
  if (!make_node("disk.ply", S_IFBLK, 7, 250, why)) GTEST_SKIP() << why;
  RunResult r = isc("simplify m0.off -n 60 -o disk.ply");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "isc: disk.ply: is a block device: isc writes no disk\n");
  EXPECT_EQ(type_of("disk.ply"), S_IFBLK);
  r = isc("match m0.off m0.off -o disk.ply --vertices 0");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "isc: disk.ply: is a block device: isc writes no disk\n");
  EXPECT_EQ(type_of("disk.ply"), S_IFBLK);
  expect_no_temporaries();
}

TEST_F(OutputSafety, AFifoIsWrittenThroughToItsReader) {
  write_mesh(file("m0.off").string(), test::icosphere(2));
  const std::string plain = simplified();
  ASSERT_EQ(::mkfifo(file("pipe.ply").c_str(), 0600), 0) << std::strerror(errno);
  const RunResult r = run_shell("(cat pipe.ply > got.ply &) && '" + std::string(ISC_TOOL) +
                                "' simplify m0.off -n 60 -o pipe.ply && sleep 0.2");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(type_of("pipe.ply"), S_IFIFO);
  EXPECT_EQ(slurp(file("got.ply")), plain);
  // Standard output through a pipe, as -o /dev/stdout names it: a
  // stand-in link here to the same /proc/self/fd/1 (never the real /dev).
  fs::create_symlink("/proc/self/fd/1", file("stdout.csv"));
  const std::string match =
      "'" + std::string(ISC_TOOL) + "' match m0.off m0.off --vertices 0 --method assignment --samples 20 -o stdout.csv";
  const RunResult stdout_pipe = run_shell("(" + match + " | cat > piped.csv)");
  EXPECT_EQ(type_of("stdout.csv"), S_IFLNK);
  EXPECT_EQ(stdout_pipe.status, 0) << stdout_pipe.err;
  EXPECT_EQ(slurp(file("piped.csv")).rfind("a,b,cost\n", 0), 0u);
  // A reader gone (it ends before isc has computed): a write error, status 1.
  const RunResult gone = run_shell("(" + match + " | true)");
  EXPECT_EQ(gone.err, "isc: stdout.csv: cannot write file (Broken pipe)\n");
  EXPECT_EQ(type_of("stdout.csv"), S_IFLNK);
  expect_no_temporaries();
}

TEST_F(OutputSafety, ALinkIsFollowedToTheFileItLeadsTo) {
  // The file a link leads to is replaced and the link stays; a link to a
  // file yet to be made makes it; a loop or a link into a missing folder is
  // refused before any work.
  write_mesh(file("m0.off").string(), test::icosphere(2));
  const std::string plain = simplified();
  fs::create_directories(file("real"));
  write_text("real/old.ply", "old");
  fs::create_symlink("real/old.ply", file("link.ply"));
  fs::create_symlink("real/new.ply", file("new.ply"));
  fs::create_symlink("loop1.ply", file("loop2.ply"));
  fs::create_symlink("loop2.ply", file("loop1.ply"));
  fs::create_symlink("missing/x.ply", file("nowhere.ply"));
  RunResult r = isc("simplify m0.off -n 60 -o link.ply");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(type_of("link.ply"), S_IFLNK);
  EXPECT_EQ(slurp(file("real/old.ply")), plain);
  r = isc("simplify m0.off -n 60 -o new.ply");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(type_of("new.ply"), S_IFLNK);
  EXPECT_EQ(slurp(file("real/new.ply")), plain);
  r = isc("simplify m0.off -n 60 -o loop1.ply");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "isc: loop1.ply: is a link that leads nowhere (too many levels of links)\n");
  r = isc("simplify m0.off -n 60 -o nowhere.ply");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "isc: nowhere.ply: cannot create file (no folder missing)\n");
  EXPECT_EQ(type_of("nowhere.ply"), S_IFLNK);
  expect_no_temporaries();
  expect_no_temporaries(file("real"));
}

TEST_F(OutputSafety, AFileSizeLimitIsAWriteErrorThatLeavesNothing) {
  // SIGXFSZ killed isc (status 153) and left its temporaries. Under
  // `ulimit -f 8` (blocks of 512 bytes in sh), every writer stops on
  // "File too large", says so on one line and removes what it began.
  write_mesh(file("m0.off").string(), test::icosphere(3));
  write_text("list.csv", "file,class\nm0.off,ball\n");
  const std::string fast = " --vertices 0 --samples 40 -k 30 --times log:4";
  for (const std::string& args : std::vector<std::string>{
           std::string("simplify m0.off -n 400 -o out.ply"), "hks m0.off --vertices 0 -k 30 -o out.ply --csv out.csv",
           "describe m0.off -o out --vertices 0 --samples 150 -k 30 --times log:4",
           "build-bank list.csv -o out.iscbank --format yaml --no-cache" + fast}) {
    const RunResult r = run_shell("ulimit -f 8 && '" + std::string(ISC_TOOL) + "' " + args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("File too large"), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.err.find(".tmp-"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.rfind("isc: out", 0), 0u) << r.err;
    for (const std::string& name : std::vector<std::string>{"out.ply", "out.csv", "out.iscbank"})
      EXPECT_FALSE(fs::exists(file(name))) << args;
    expect_no_temporaries();
    if (fs::exists(file("out"))) expect_no_temporaries(file("out"));
    fs::remove_all(file("out"));
  }
}

TEST_F(OutputSafety, AnErrorNamesTheUsersPathNotATemporary) {
  // On a full disk the writers that a run's paired outputs go through said
  // "isc: full/.x.tmp-16010-0.ply: cannot ...".
  write_mesh(file("m0.off").string(), test::icosphere(2));
  write_text("list.csv", "file,class\nm0.off,ball\nm1.off,ball\n");
  write_mesh(file("m1.off").string(), test::rigid_motion(test::icosphere(2), 9u, 1.0));
  const test::SmallTmpfs tmpfs(file("full"));
  if (!tmpfs.mounted()) GTEST_SKIP() << tmpfs.why_not();
  write_text("full/filler", std::string(4096, 'x'));
  const std::string fast = " --vertices 0 --samples 40 -k 30 --times log:4";
  for (const std::string& args :
       std::vector<std::string>{std::string("hks m0.off --vertices 0 -k 20 -o full/x.ply"),
                                "hks m0.off --vertices 0 -k 20 -o x.ply --csv full/x.csv",
                                "match m0.off m1.off --vertices 0 --method assignment --samples 20 --ply full/x.ply",
                                "describe m0.off -o full/d" + fast}) {
    const RunResult r = isc(args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.find(".tmp-"), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("isc: full/", 0), 0u) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << args << "\n" << r.err;
  }
  expect_no_temporaries(file("full"));
  EXPECT_FALSE(fs::exists(file("x.ply")));
}

TEST_F(OutputSafety, ASignalBeforeAnyOutputLeavesNoNewFolder) {
  // A failed run removed the folders it made for its outputs; a run ended
  // by a signal before writing any left them.
  write_mesh(file("m0.off").string(), test::icosphere(4));
  int interrupted = 0;
  for (const std::string& delay : std::vector<std::string>{"0.2", "0.5"}) {
    const RunResult r = run_shell("timeout -s TERM " + delay + " '" + std::string(ISC_TOOL) +
                                  "' describe m0.off --vertices 0 -o new/sub --threads 1");
    interrupted += r.status == 124;
    EXPECT_FALSE(fs::exists(file("new"))) << "after " << delay << " s";
  }
  EXPECT_GT(interrupted, 0);
}

TEST_F(OutputSafety, OptionValuesMustBeFiniteAndNonEmpty) {
  // NaN passed every range check (it compares false) and failed after the
  // computation, blaming the mesh; `--shard ''` (an unset $K/$N) meant no
  // sharding; `--basis 6,,8` was the list 6,8. Each is a usage error now.
  write_mesh(file("m0.off").string(), test::icosphere(2));
  for (const std::string& args : std::vector<std::string>{
           "match m0.off m0.off --orientation-weight nan", "match m0.off m0.off --orientation-weight inf",
           "match m0.off m0.off --orientation-weight -Infinity", "match m0.off m0.off --orientation-weight 1e999",
           "describe m0.off -o d --radii 0.1,nan", "describe m0.off --cache c --shard ''",
           "match m0.off m0.off --basis 6,,8", "match m0.off m0.off --basis=6,8,", "describe m0.off -o d --radii ,0.2",
           "describe m0.off -o ''"}) {
    const RunResult r = isc_bounded(args, {10});
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
  EXPECT_FALSE(fs::exists(file("d")));
  EXPECT_FALSE(fs::exists(file("c")));
}

}  // namespace
}  // namespace isc
