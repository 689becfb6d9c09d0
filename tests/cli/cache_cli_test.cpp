// End-to-end tests of the descriptor cache through the `isc` tool: a cache
// that cannot be written, forged entries, repair warnings on a hit.

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "isc/core/detail/hash.h"
#include "isc/io/mesh_io.h"
#include "support/cli_fixture.h"
#include "support/files.h"
#include "support/shapes.h"

namespace isc {
// Named, not anonymous: the stage's test files are compiled as one unity
// source (tests/CMakeLists.txt), and other files define some of these names.
namespace cache_cli_test {

const std::string kFast = " --vertices 0 --samples 30 -k 30";

/// The one entry ("<key>.isc") in a cache folder.
fs::path only_entry(const fs::path& folder) {
  fs::path found;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".isc") found = found.empty() ? e.path() : fs::path("several");
  return found;
}

// A cluster's array task runs `describe --cache DIR` alone: a cache it
// could not write once still exited 0, and the task counted as done.
TEST_F(Cli, DescribeWithTheCacheAloneFailsWhenTheCacheCannotBeWritten) {
  write_mesh(file("sphere.off").string(), test::icosphere(2));
  write_text("blocker", "a file where the cache's folder would go");
  RunResult r = isc("describe sphere.off --cache blocker/cache" + kFast);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("isc: sphere.off: cannot store its descriptor in the cache: blocker/cache: ", 0), 0u) << r.err;

  // Several meshes: each failure said, the run fails.
  write_mesh(file("torus.off").string(), test::torus(24, 12));
  r = isc("describe sphere.off torus.off --cache blocker/cache" + kFast);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("isc: torus.off: cannot store its descriptor in the cache: blocker/cache"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("2 of 2 meshes failed"), std::string::npos) << r.err;

  // With -o the descriptor files are the output: written, and the cache's
  // failure a warning.
  r = isc("describe sphere.off --cache blocker/cache -o out" + kFast);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.rfind("isc: warning: cache not written: blocker/cache: ", 0), 0u) << r.err;
  EXPECT_TRUE(fs::exists(file("out/sphere.yml.gz")));

  // A full disk (a 4 KiB tmpfs, filled).
  const test::SmallTmpfs tmpfs(file("full"));
  if (!tmpfs.mounted()) GTEST_SKIP() << tmpfs.why_not();
  write_text("full/filler", std::string(16384, 'x'));  // as much as fits
  r = isc("describe sphere.off --cache full/cache" + kFast);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("isc: sphere.off: cannot store its descriptor in the cache: full/cache", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
}

// Issue 30's attack: the torus's entry copied over the sphere's, its key
// and its unkeyed checksum made to fit, made the sphere a torus.
TEST_F(Cli, AForgedCacheEntryIsAMiss) {
  write_mesh(file("sphere.off").string(), test::icosphere(2));
  write_mesh(file("torus.off").string(), test::torus(24, 12));
  ASSERT_EQ(isc("describe sphere.off -o fresh" + kFast).status, 0);
  ASSERT_EQ(isc("describe torus.off --cache t" + kFast).status, 0);
  ASSERT_EQ(isc("describe sphere.off --cache s" + kFast).status, 0);
  const fs::path torus = only_entry(file("t")), sphere = only_entry(file("s"));
  ASSERT_TRUE(fs::is_regular_file(torus) && fs::is_regular_file(sphere));
  std::string forged = slurp(torus);
  const std::string from = torus.stem().string(), to = sphere.stem().string();
  const std::size_t at = forged.find(from);
  ASSERT_NE(at, std::string::npos);
  forged.replace(at, from.size(), to);
  forged.resize(forged.size() - 8);
  const std::uint64_t checksum = Fnv1a64().add(forged.data(), forged.size()).value();
  forged.append(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
  write_bytes("s/" + sphere.filename().string(), forged);

  const RunResult r = isc("describe sphere.off --cache s -o out --json" + kFast);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("\"cached\": false"), std::string::npos) << r.out;
  EXPECT_TRUE(slurp(file("out/sphere.yml.gz")) == slurp(file("fresh/sphere.yml.gz")))
      << "not the sphere's own descriptor";
  // The entry was replaced: the next run is a hit, with the same descriptor.
  const RunResult again = isc("describe sphere.off --cache s -o again --json" + kFast);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("\"cached\": true"), std::string::npos) << again.out;
  EXPECT_TRUE(slurp(file("again/sphere.yml.gz")) == slurp(file("fresh/sphere.yml.gz")));
}

// A read-only folder (as root, whom file modes do not stop: a read-only
// tmpfs mounted there) stores nothing: with --cache alone, a failure.
TEST_F(Cli, DescribeIntoAReadOnlyCacheFolderFails) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a read-only tmpfs";
  const fs::path folder = file("ro");
  fs::create_directories(folder);
  if (::mount("tmpfs", folder.c_str(), "tmpfs", MS_RDONLY, "size=4k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  write_mesh(file("sphere.off").string(), test::icosphere(2));
  const RunResult r = isc("describe sphere.off --cache ro" + kFast);
  ::umount2(folder.c_str(), MNT_DETACH);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("isc: sphere.off: cannot store its descriptor in the cache: ro: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
}

// A secret others can read lets them forge: the cache is refused, on one
// line naming it, before any mesh is described.
TEST_F(Cli, ACacheWhoseSecretOthersCanReadIsRefused) {
  write_mesh(file("sphere.off").string(), test::icosphere(2));
  ASSERT_EQ(isc("describe sphere.off --cache c" + kFast).status, 0);
  fs::permissions(file("c/secret"), fs::perms::group_read | fs::perms::others_read, fs::perm_options::add);
  for (const std::string command :
       {"describe sphere.off --cache c -o out", "build-bank m.csv -o b.iscbank --cache c"}) {
    write_text("m.csv", "file,class\nsphere.off,sphere\n");
    const RunResult r = isc(command + kFast);
    EXPECT_EQ(r.status, 1) << command << ": " << r.err;
    EXPECT_EQ(r.err,
              "isc: c/secret: the descriptor cache's secret can be read or written by others (mode 0644, not 0600); "
              "remove it to start the cache afresh (its entries are then recomputed)\n")
        << command;
  }
  EXPECT_FALSE(fs::exists(file("out")));
  EXPECT_FALSE(fs::exists(file("b.iscbank")));
  // Removed, as the message says: the cache works again.
  fs::remove(file("c/secret"));
  EXPECT_EQ(isc("describe sphere.off --cache c -o out" + kFast).status, 0);
}

// A mesh that needs repair says so with the cache cold and warm alike.
TEST_F(Cli, DescribeWarnsOfRepairsOnACacheHitAsOnAMiss) {
  write_mesh(file("two.off").string(), test::two_spheres());
  const RunResult cold = isc("describe two.off --cache cache --json" + kFast);
  ASSERT_EQ(cold.status, 0) << cold.err;
  EXPECT_NE(cold.err.find("isc: warning: two.off: kept the largest of 2 components"), std::string::npos) << cold.err;
  const RunResult warm = isc("describe two.off --cache cache --json" + kFast);
  ASSERT_EQ(warm.status, 0) << warm.err;
  EXPECT_NE(warm.out.find("\"cached\": true"), std::string::npos) << warm.out;
  EXPECT_EQ(warm.err, cold.err);
}

}  // namespace cache_cli_test
}  // namespace isc
