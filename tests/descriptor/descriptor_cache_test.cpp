#include "isc/descriptor/descriptor_cache.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <thread>

#include "isc/core/detail/hash.h"
#include "isc/core/exceptions.h"
#include "isc/descriptor/descriptor_io.h"
#include "isc/io/mesh_io.h"
#include "support/same_bytes.h"

namespace isc {
namespace {

namespace fs = std::filesystem;

using test::same_bytes;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

/// What a forger could do to the unkeyed checksum that once ended every
/// entry: `entry` with the text `from` replaced by `to` (the entry's own
/// key, say), its last 8 bytes replaced by FNV-1a of all before them.
std::string with_checksum_recomputed(std::string entry, const std::string& from = "", const std::string& to = "") {
  if (!from.empty()) {
    const std::size_t at = entry.find(from);
    if (at == std::string::npos || to.size() != from.size()) return "";
    entry.replace(at, from.size(), to);
  }
  entry.resize(entry.size() - 8);
  const std::uint64_t checksum = Fnv1a64().add(entry.data(), entry.size()).value();
  return entry + std::string(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
}

class DescriptorCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(ISC_TEST_TMP_DIR) / (std::string("cache_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    mesh_ = (dir_ / "tiny.off").string();
    write_text(mesh_, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");  // the key only hashes bytes
  }

  static DescriptorOptions options() {
    DescriptorOptions o;
    o.samples = 50;
    return o;
  }

  /// A 50 × 12 descriptor of random floats in [−1, 1), full precision.
  static DescriptorRecord record(std::uint64_t seed) {
    DescriptorRecord r;
    r.options = options();
    r.vertices = 2000;
    r.source = "tiny.off";
    r.descriptor.matrix.create(50, 12, CV_32FC1);
    cv::RNG rng(seed);
    rng.fill(r.descriptor.matrix, cv::RNG::UNIFORM, -1.0f, 1.0f);
    for (int i = 0; i < 50; ++i) r.descriptor.samples.push_back((i * 37 + static_cast<int>(seed)) % 997);
    return r;
  }

  fs::path dir_;
  std::string mesh_;
};

TEST_F(DescriptorCacheTest, StoreThenLoadIsByteIdentical) {
  const DescriptorCache cache((dir_ / "cache" / "nested").string());  // created on the first store
  EXPECT_FALSE(fs::exists(cache.folder()));
  const std::string key = DescriptorCache::key(mesh_, 2000, options());
  EXPECT_EQ(key.size(), 32u);
  EXPECT_EQ(key.find_first_not_of("0123456789abcdef"), std::string::npos) << key;
  EXPECT_FALSE(cache.load(key, 2000, options()).has_value());  // nothing stored yet

  DescriptorRecord r = record(1);
  r.repairs = {"removed 1 unused vertex", "merged 3 duplicate vertices"};
  cache.store(key, r);
  EXPECT_TRUE(fs::is_regular_file(cache.entry_path(key)));
  EXPECT_EQ(fs::path(cache.entry_path(key)).filename().string(), key + ".isc");
  const auto back = cache.load(key, 2000, options());
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(same_bytes(back->matrix, r.descriptor.matrix));
  EXPECT_EQ(back->samples, r.descriptor.samples);
  std::vector<std::string> repairs;
  ASSERT_TRUE(cache.load(key, 2000, options(), &repairs).has_value());
  EXPECT_EQ(repairs, r.repairs);
  // Loading does not consume it.
  EXPECT_TRUE(cache.load(key, 2000, options()).has_value());
  // Another key is another entry.
  const DescriptorRecord other = record(2);
  cache.store("0123456789abcdef", other);
  EXPECT_TRUE(same_bytes(cache.load("0123456789abcdef", 2000, options())->matrix, other.descriptor.matrix));
  EXPECT_TRUE(same_bytes(cache.load(key, 2000, options())->matrix, r.descriptor.matrix));
}

TEST_F(DescriptorCacheTest, KeyDependsOnBytesVerticesAndEveryOption) {
  const DescriptorOptions base = options();
  const std::string key = DescriptorCache::key(mesh_, 2000, base);
  EXPECT_EQ(DescriptorCache::key(mesh_, 2000, base), key);  // stable
  // The same bytes under another name: the same key (content, not path).
  const std::string copy = (dir_ / "copy.off").string();
  fs::copy_file(mesh_, copy);
  EXPECT_EQ(DescriptorCache::key(copy, 2000, base), key);

  std::set<std::string> keys = {key};
  auto expect_new = [&](const std::string& k, const std::string& what) {
    EXPECT_TRUE(keys.insert(k).second) << what << " did not change the key";
  };
  // One changed byte, one added byte.
  std::string text = read_text(mesh_);
  text[text.size() - 2] = '3';
  write_text(copy, text);
  expect_new(DescriptorCache::key(copy, 2000, base), "a changed byte");
  write_text(copy, read_text(mesh_) + " ");
  expect_new(DescriptorCache::key(copy, 2000, base), "an added byte");
  expect_new(DescriptorCache::key(mesh_, 2000, base, "strict=1"), "the intake settings");

  expect_new(DescriptorCache::key(mesh_, 2001, base), "vertices");
  expect_new(DescriptorCache::key(mesh_, 0, base), "vertices 0");

  std::vector<std::pair<std::string, DescriptorOptions>> variants;
  auto vary = [&](const std::string& name, auto change) {
    DescriptorOptions o = base;
    change(o);
    variants.emplace_back(name, o);
  };
  vary("laplacian", [](DescriptorOptions& o) { o.laplacian = LaplacianKind::Cotan; });
  vary("eigenpairs", [](DescriptorOptions& o) { o.eigenpairs = 299; });
  vary("times", [](DescriptorOptions& o) { o.hks = hks_options_from_string("log:99"); });
  vary("explicit times", [](DescriptorOptions& o) { o.hks = hks_options_from_string("1,2,3"); });
  vary("field", [](DescriptorOptions& o) { o.field = FieldMode::AllTimes; });
  vary("geodesic", [](DescriptorOptions& o) { o.geodesic = GeodesicMethod::Exact; });
  vary("samples", [](DescriptorOptions& o) { o.samples = 51; });
  vary("radii", [](DescriptorOptions& o) { o.radii = {0.1, 0.2, 0.30000000000000004}; });
  vary("fewer radii", [](DescriptorOptions& o) { o.radii = {0.1, 0.2}; });
  vary("absolute radii", [](DescriptorOptions& o) { o.absolute_radii = true; });
  vary("angular bins", [](DescriptorOptions& o) { o.angular_bins = 8; });
  vary("row order", [](DescriptorOptions& o) { o.order = RowOrder::Canonical; });
  vary("signature wks", [](DescriptorOptions& o) { o.signature = signatures_from_string("wks"); });
  vary("signature hks+wks", [](DescriptorOptions& o) { o.signature = signatures_from_string("hks+wks"); });
  vary("signature wks+hks", [](DescriptorOptions& o) { o.signature = signatures_from_string("wks+hks"); });
  vary("signature sihks", [](DescriptorOptions& o) { o.signature = signatures_from_string("sihks"); });
  vary("energies", [](DescriptorOptions& o) {
    o.signature = signatures_from_string("wks");
    o.energies = 99;
  });
  vary("frequencies", [](DescriptorOptions& o) {
    o.signature = signatures_from_string("sihks");
    o.frequencies = 5;
  });
  for (const auto& [name, o] : variants) expect_new(DescriptorCache::key(mesh_, 2000, o), name);
  // Parameters that do not apply leave the key alone: the default signature
  // named, WKS energies without the WKS.
  DescriptorOptions same = base;
  same.signature = signatures_from_string("hks");
  same.energies = 7;
  same.frequencies = 3;
  EXPECT_EQ(DescriptorCache::key(mesh_, 2000, same), key);

  try {
    DescriptorCache::key((dir_ / "absent.off").string(), 2000, base);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.off"), std::string::npos) << e.what();
  }
}

TEST_F(DescriptorCacheTest, KeyRefusesWhatTheMeshReaderRefusesBeforeHashing) {
  // The key once hashed whatever the path held, before the reader's checks:
  // /dev/zero never ended. Now the reader's refusals come first, word for word.
  fs::create_symlink("/dev/zero", dir_ / "zero.off");
  fs::create_directory(dir_ / "folder.off");
  write_text(dir_ / "empty.off", "");
  write_text(dir_ / "nul.off", std::string("OFF\n3 1 0\n") + std::string(100, '\0'));
  for (const char* name : {"zero.off", "folder.off", "empty.off", "nul.off"}) {
    const std::string path = (dir_ / name).string();
    std::string reader;
    try {
      read_mesh(path);
    } catch (const IoError& e) {
      reader = e.what();
    }
    ASSERT_FALSE(reader.empty()) << name;
    try {
      DescriptorCache::key(path, 2000, options());
      ADD_FAILURE() << "no exception for " << name;
    } catch (const IoError& e) {
      EXPECT_EQ(std::string(e.what()), reader);
    }
  }
}

TEST_F(DescriptorCacheTest, AnEntryUnderAnotherKeysNameOrALinkIsAMiss) {
  // Copying or linking one mesh's entry over another's made the second mesh
  // answer with the first one's descriptor.
  const DescriptorCache cache((dir_ / "cache").string());
  const std::string other_mesh = (dir_ / "other.off").string();
  write_text(other_mesh, "OFF\n3 1 0\n0 0 0\n2 0 0\n0 2 0\n3 0 1 2\n");
  const std::string a = DescriptorCache::key(mesh_, 2000, options());
  const std::string b = DescriptorCache::key(other_mesh, 2000, options());
  ASSERT_NE(a, b);
  cache.store(a, record(5));
  cache.store(b, record(6));
  fs::copy_file(cache.entry_path(a), cache.entry_path(b), fs::copy_options::overwrite_existing);
  EXPECT_FALSE(cache.load(b, 2000, options()).has_value());
  EXPECT_FALSE(fs::exists(cache.entry_path(b)));

  fs::create_symlink(cache.entry_path(a), cache.entry_path(b));
  EXPECT_FALSE(cache.load(b, 2000, options()).has_value());
  EXPECT_FALSE(fs::exists(fs::symlink_status(cache.entry_path(b))));  // the link is gone
  const auto kept = cache.load(a, 2000, options());                   // and its target is untouched
  ASSERT_TRUE(kept.has_value());
  EXPECT_TRUE(same_bytes(kept->matrix, record(5).descriptor.matrix));
}

TEST_F(DescriptorCacheTest, AForgedEntryIsAMissAndReplaced) {
  // Issue 30: another mesh's descriptor put in an entry, its checksum
  // recomputed, was believed ("sph3.off: torus"). Entries now end in a MAC
  // keyed with the cache's own secret: a forger who cannot read it makes
  // misses only.
  const DescriptorCache cache((dir_ / "cache").string());
  const std::string sphere_mesh = (dir_ / "sphere.off").string();
  write_text(sphere_mesh, "OFF\n3 1 0\n0 0 0\n2 0 0\n0 2 0\n3 0 1 2\n");
  const std::string torus = DescriptorCache::key(mesh_, 2000, options());
  const std::string sphere = DescriptorCache::key(sphere_mesh, 2000, options());
  cache.store(torus, record(11));
  cache.store(sphere, record(12));
  const std::string torus_entry = read_text(cache.entry_path(torus));
  const std::string sphere_entry = read_text(cache.entry_path(sphere));

  const auto expect_miss = [&](const std::string& forged, const std::string& what) {
    ASSERT_FALSE(forged.empty()) << what;
    write_text(cache.entry_path(sphere), forged);
    const auto d = cache.load(sphere, 2000, options());
    EXPECT_FALSE(d.has_value()) << what << ": believed";
    EXPECT_FALSE(fs::exists(cache.entry_path(sphere))) << what << ": kept";
    // A miss is recomputed and the entry replaced by a sound one.
    cache.store(sphere, record(12));
    const auto again = cache.load(sphere, 2000, options());
    ASSERT_TRUE(again.has_value()) << what;
    EXPECT_TRUE(same_bytes(again->matrix, record(12).descriptor.matrix)) << what;
  };
  expect_miss(with_checksum_recomputed(torus_entry, torus, sphere), "the torus's entry under the sphere's key");
  // One edited byte of the matrix, with the checksum recomputed.
  std::string edited = sphere_entry;
  edited[edited.size() / 2] = static_cast<char>(edited[edited.size() / 2] ^ 0x01);
  expect_miss(with_checksum_recomputed(edited), "an edited byte");
  // An entry of another cache (its own secret), under the same key.
  const DescriptorCache other((dir_ / "other").string());
  other.store(sphere, record(11));
  ASSERT_TRUE(other.load(sphere, 2000, options()).has_value());
  expect_miss(read_text(other.entry_path(sphere)), "another cache's entry");
  // The torus's own entry is untouched by all this.
  const auto kept = cache.load(torus, 2000, options());
  ASSERT_TRUE(kept.has_value());
  EXPECT_TRUE(same_bytes(kept->matrix, record(11).descriptor.matrix));
}

TEST_F(DescriptorCacheTest, TheSecretIsMadeWithTheFolderReadableByItsOwnerOnly) {
  const fs::path folder = dir_ / "cache";
  const DescriptorCache cache(folder.string());
  const std::string key = DescriptorCache::key(mesh_, 2000, options());
  EXPECT_FALSE(cache.load(key, 2000, options()).has_value());
  EXPECT_FALSE(fs::exists(folder)) << "a lookup creates nothing";
  const mode_t saved = ::umask(0);  // the secret's mode does not follow the umask
  cache.store(key, record(1));
  ::umask(saved);
  const fs::path secret = folder / "secret";
  struct stat st {};
  ASSERT_EQ(::lstat(secret.c_str(), &st), 0) << "no " << secret;
  EXPECT_TRUE(S_ISREG(st.st_mode));
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(st.st_uid, ::geteuid());
  EXPECT_EQ(st.st_size, 32);
  const std::string bytes = read_text(secret);
  // Random bytes, not a constant: another folder's secret differs.
  const DescriptorCache other((dir_ / "other").string());
  other.store(key, record(1));
  EXPECT_NE(read_text(dir_ / "other" / "secret"), bytes);
  // Storing again keeps it; no temporary is left beside it.
  cache.store(key, record(2));
  EXPECT_EQ(read_text(secret), bytes);
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"secret", key + ".isc"}));
  // A new cache object on the folder reads the same secret: the entry holds.
  EXPECT_TRUE(DescriptorCache(folder.string()).load(key, 2000, options()).has_value());
}

TEST_F(DescriptorCacheTest, ProcessesCreatingOneCacheAtOnceAgreeOnOneSecret) {
  // A cluster's array tasks start together on a new shared folder: each
  // must end up with the same secret, or their entries are each other's
  // misses.
  constexpr int kProcesses = 6, kRounds = 8;
  for (int round = 0; round < kRounds; ++round) {
    const fs::path folder = dir_ / ("cache" + std::to_string(round));
    int gate[2];
    ASSERT_EQ(::pipe(gate), 0);
    std::vector<pid_t> children;
    for (int p = 0; p < kProcesses; ++p) {
      const pid_t child = ::fork();
      if (child == 0) {
        ::close(gate[1]);
        char c;
        (void)!::read(gate[0], &c, 1);  // all start when the gate closes
        int status = 0;
        try {
          const DescriptorCache cache(folder.string());
          cache.store("000000000000000" + std::to_string(p), record(static_cast<std::uint64_t>(p)));
        } catch (...) {
          status = 1;
        }
        ::_exit(status);
      }
      children.push_back(child);
    }
    ::close(gate[0]);
    ::close(gate[1]);
    for (const pid_t child : children) {
      int status = -1;
      ::waitpid(child, &status, 0);
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "round " << round;
    }
    // Every process's entry is sound under the one secret left.
    const DescriptorCache cache(folder.string());
    for (int p = 0; p < kProcesses; ++p) {
      const auto d = cache.load("000000000000000" + std::to_string(p), 2000, options());
      ASSERT_TRUE(d.has_value()) << "round " << round << ", process " << p;
      EXPECT_TRUE(same_bytes(d->matrix, record(static_cast<std::uint64_t>(p)).descriptor.matrix));
    }
    int secrets = 0, others = 0;
    for (const auto& e : fs::directory_iterator(folder))
      (e.path().filename() == "secret" ? secrets : others) += e.path().extension() != ".isc";
    EXPECT_EQ(secrets, 1) << "round " << round;
    EXPECT_EQ(others, 0) << "round " << round << ": a temporary left";
  }
}

TEST_F(DescriptorCacheTest, AnUnsoundSecretIsRefusedNamingTheFolder) {
  // A secret that others could read or replace (or not one of ours) would
  // let them forge entries: the cache refuses to run on it, on one line
  // that says how to start afresh, rather than trust or silently replace it.
  const fs::path folder = dir_ / "cache";
  const std::string key = DescriptorCache::key(mesh_, 2000, options());
  DescriptorCache(folder.string()).store(key, record(1));
  const fs::path secret = folder / "secret";
  const std::string good = read_text(secret);
  const auto expect_refused = [&](const std::string& part) {
    try {
      const DescriptorCache cache(folder.string());
      ADD_FAILURE() << part << ": no exception";
    } catch (const IoError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(secret.string() + ": ", 0), 0u) << message;
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
      EXPECT_NE(message.find("remove it"), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  };
  fs::permissions(secret, fs::perms::owner_read | fs::perms::owner_write | fs::perms::others_read);
  expect_refused("mode 0604");
  fs::permissions(secret, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  expect_refused("mode 0640");
  fs::permissions(secret, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_NO_THROW(DescriptorCache(folder.string()).load(key, 2000, options()));

  write_text(secret, good.substr(0, 31));
  expect_refused("31 bytes");
  write_text(secret, good + "x");
  expect_refused("33 bytes");
  fs::remove(secret);
  write_text(dir_ / "elsewhere", good);
  fs::permissions(dir_ / "elsewhere", fs::perms::owner_read | fs::perms::owner_write);
  fs::create_symlink(dir_ / "elsewhere", secret);
  expect_refused("link");
  fs::remove(secret);
  fs::create_directory(secret);
  expect_refused("not a regular file");
  fs::remove(secret);
  if (::geteuid() == 0) {  // only root can give a file away
    write_text(secret, good);
    fs::permissions(secret, fs::perms::owner_read | fs::perms::owner_write);
    ASSERT_EQ(::chown(secret.c_str(), 4242, 4242), 0);
    expect_refused("user 4242");
    fs::remove(secret);
  }
  // Removed, as the message says: the cache starts afresh, its old entries
  // misses (they were made with the old secret).
  write_text(secret, good);
  fs::remove(secret);
  const DescriptorCache fresh(folder.string());
  EXPECT_FALSE(fresh.load(key, 2000, options()).has_value());
  fresh.store(key, record(1));
  EXPECT_TRUE(fresh.load(key, 2000, options()).has_value());
}

TEST_F(DescriptorCacheTest, OtherParametersThanStoredAreAMiss) {
  const DescriptorCache cache((dir_ / "cache").string());
  const std::string key = DescriptorCache::key(mesh_, 2000, options());
  const DescriptorRecord r = record(3);

  DescriptorOptions other = options();
  other.laplacian = LaplacianKind::Graph;
  cache.store(key, r);
  EXPECT_FALSE(cache.load(key, 2000, other).has_value());
  EXPECT_FALSE(fs::exists(cache.entry_path(key)));  // a mismatching entry is removed

  other = options();
  other.radii = {0.1, 0.2, 0.4};
  cache.store(key, r);
  EXPECT_FALSE(cache.load(key, 2000, other).has_value());

  cache.store(key, r);
  EXPECT_FALSE(cache.load(key, 1999, options()).has_value());
  cache.store(key, r);
  EXPECT_FALSE(cache.load(key, 0, options()).has_value());

  cache.store(key, r);
  EXPECT_TRUE(cache.load(key, 2000, options()).has_value());
}

TEST_F(DescriptorCacheTest, DamagedEntriesAreAMissAndRemoved) {
  const DescriptorCache cache((dir_ / "cache").string());
  const std::string key = DescriptorCache::key(mesh_, 2000, options());
  const DescriptorRecord r = record(4);
  cache.store(key, r);
  const std::string path = cache.entry_path(key);
  const std::string good = read_text(path);
  ASSERT_GT(good.size(), 100u);

  // Cut anywhere: a miss, and the entry gone.
  for (std::size_t length = 0; length < good.size(); ++length) {
    write_text(path, good.substr(0, length));
    EXPECT_FALSE(cache.load(key, 2000, options()).has_value()) << "truncated to " << length;
    EXPECT_FALSE(fs::exists(path)) << "truncated to " << length;
  }
  for (const std::string& garbage : {std::string("garbage"), std::string("isc-cache-2\n"), good + "x"}) {
    write_text(path, garbage);
    EXPECT_FALSE(cache.load(key, 2000, options()).has_value());
    EXPECT_FALSE(fs::exists(path));
  }
  // Any one flipped bit: in the header, the matrix, the samples, the checksum.
  for (std::size_t at :
       {std::size_t{0}, std::size_t{13}, std::size_t{20}, good.size() / 2, good.size() - 40, good.size() - 1}) {
    std::string flipped = good;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
    write_text(path, flipped);
    EXPECT_FALSE(cache.load(key, 2000, options()).has_value()) << "flipped byte " << at;
    EXPECT_FALSE(fs::exists(path));
  }
  // And a sound entry written again is found again.
  cache.store(key, r);
  EXPECT_TRUE(cache.load(key, 2000, options()).has_value());
}

TEST_F(DescriptorCacheTest, EntriesHoldingNaNOrInfinityAreAMissAndRemoved) {
  // Stored through the cache itself, so magic, shape and checksum are sound:
  // only the values are impossible (describe() scales its fields to [0, 1]).
  const DescriptorCache cache((dir_ / "cache").string());
  const std::string key = DescriptorCache::key(mesh_, 2000, options());
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity()}) {
    DescriptorRecord r = record(7);
    r.descriptor.matrix.at<float>(31, 5) = bad;
    cache.store(key, r);
    ASSERT_TRUE(fs::exists(cache.entry_path(key)));
    EXPECT_FALSE(cache.load(key, 2000, options()).has_value()) << bad;
    EXPECT_FALSE(fs::exists(cache.entry_path(key))) << bad;
  }
  cache.store(key, record(7));
  EXPECT_TRUE(cache.load(key, 2000, options()).has_value());
}

TEST_F(DescriptorCacheTest, TwoWritersAndAReaderAtOnceSeeWholeEntriesOnly) {
  const DescriptorCache cache((dir_ / "cache").string());
  const std::string key = DescriptorCache::key(mesh_, 2000, options());
  const DescriptorRecord r = record(6);
  std::atomic<int> torn{0};
  auto writer = [&] {
    for (int i = 0; i < 40; ++i) cache.store(key, r);
  };
  auto reader = [&] {
    for (int i = 0; i < 200; ++i)
      if (auto d = cache.load(key, 2000, options()))
        if (!same_bytes(d->matrix, r.descriptor.matrix) || d->samples != r.descriptor.samples) ++torn;
  };
  std::thread a(writer), b(writer), c(reader);
  a.join();
  b.join();
  c.join();
  EXPECT_EQ(torn.load(), 0);
  // Whatever the interleaving, a sound entry is left and no temporary file.
  EXPECT_TRUE(cache.load(key, 2000, options()).has_value());
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_ / "cache")) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{key + ".isc", "secret"}));
}

TEST_F(DescriptorCacheTest, ANewCacheSweepsTheStaleTemporariesOfKilledRuns) {
  // A process id that no longer runs: a child that has ended.
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const fs::path folder = dir_ / "cache";
  fs::create_directories(folder);
  const std::string dead = std::to_string(gone), alive = std::to_string(::getpid());
  const auto put = [&](const std::string& name, std::chrono::minutes age) {
    write_text((folder / name).string(), "partial");
    fs::last_write_time(folder / name, fs::file_time_type::clock::now() - age);
  };
  using std::chrono::minutes;
  put(".0123456789abcdef.tmp-" + dead + "-0.isc", minutes(60));   // a killed run's: swept
  put(".0123456789abcdef.tmp-" + dead + "-1.isc", minutes(1));    // too fresh: a writer elsewhere?
  put(".0123456789abcdef.tmp-" + alive + "-2.isc", minutes(60));  // a running process's
  put("0123456789abcdef.isc", minutes(60));                       // an entry
  put(".notes.tmp-x-3.isc", minutes(60));                         // not a name isc makes
  const DescriptorCache cache(folder.string());
  std::set<std::string> left;
  for (const auto& e : fs::directory_iterator(folder)) left.insert(e.path().filename().string());
  EXPECT_EQ(left, (std::set<std::string>{".0123456789abcdef.tmp-" + dead + "-1.isc",
                                         ".0123456789abcdef.tmp-" + alive + "-2.isc", "0123456789abcdef.isc",
                                         ".notes.tmp-x-3.isc"}));
  // A folder that does not exist yet is no error.
  EXPECT_NO_THROW(DescriptorCache((dir_ / "none").string()));
}

TEST_F(DescriptorCacheTest, ReadDescriptorRejectsEditedNumbers) {
  const DescriptorRecord r = record(5);
  const fs::path path = dir_ / "d.yml";
  write_descriptor(path.string(), r);
  const DescriptorRecord back = read_descriptor(path.string());
  ASSERT_TRUE(same_bytes(back.descriptor.matrix, r.descriptor.matrix));
  const std::string text = read_text(path);

  auto expect_rejected = [&](const std::string& edited, const std::string& what) {
    const fs::path p = dir_ / "edited.yml";
    write_text(p, edited);
    try {
      read_descriptor(p.string());
      ADD_FAILURE() << what << ": no exception";
    } catch (const IoError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(p.string()), std::string::npos) << message;
      EXPECT_NE(message.find("checksum"), std::string::npos) << what << ": " << message;
    }
  };
  auto bump_digit = [](std::string s, std::size_t from) {
    const std::size_t at = s.find_first_of("0123456789", from);
    s[at] = s[at] == '9' ? '8' : static_cast<char>(s[at] + 1);
    return s;
  };
  // A matrix entry, at the start and deep inside the data.
  const std::size_t data = text.find("data: [", text.find("descriptor:"));
  ASSERT_NE(data, std::string::npos);
  expect_rejected(bump_digit(text, data + 7), "first matrix entry");
  expect_rejected(bump_digit(text, text.find(',', data + text.size() / 8) + 1), "a later matrix entry");
  // A sample vertex index.
  const std::size_t samples = text.find("samples:");
  ASSERT_NE(samples, std::string::npos);
  expect_rejected(bump_digit(text, samples + 8), "a sample index");
  // The resampling target.
  const std::size_t vertices = text.find("vertices: 2000");
  ASSERT_NE(vertices, std::string::npos);
  expect_rejected(bump_digit(text, vertices + 10), "vertices");
  // The unedited text still reads.
  write_text(dir_ / "edited.yml", text);
  EXPECT_NO_THROW(read_descriptor((dir_ / "edited.yml").string()));
}

TEST_F(DescriptorCacheTest, ReadDescriptorHoldsFilesToTheirOwnOptions) {
  // write_descriptor writes whatever it is given, with a sound checksum: what
  // a forger with tools/forge.py could make. read_descriptor must refuse it,
  // naming the file and the problem.
  auto expect_refused = [&](const DescriptorRecord& r, const std::string& part) {
    const fs::path p = dir_ / "forged.yml";
    write_descriptor(p.string(), r);
    try {
      read_descriptor(p.string());
      ADD_FAILURE() << part << ": no exception";
    } catch (const IoError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(p.string() + ": ", 0), 0u) << message;
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  };
  DescriptorRecord r = record(8);
  r.options.angular_bins = 5;  // 3 rings x 5 bins = 15 columns, the matrix has 12
  expect_refused(r, "50 x 15");
  r = record(8);
  r.options.angular_bins = 100000000;
  expect_refused(r, "angular bins");
  r = record(8);
  r.options.hks.count = -5;
  expect_refused(r, "HKS times");
  r = record(8);
  r.vertices = 2147483647;
  expect_refused(r, "'vertices'");
  r = record(8);
  r.vertices = 40;  // fewer than the 50 samples
  expect_refused(r, "50 samples on meshes of 40 vertices");
  r = record(8);
  r.descriptor.matrix.at<float>(3, 3) = std::numeric_limits<float>::quiet_NaN();
  expect_refused(r, "non-finite");
  EXPECT_NO_THROW({
    write_descriptor((dir_ / "sound.yml").string(), record(8));
    read_descriptor((dir_ / "sound.yml").string());
  });
}

}  // namespace
}  // namespace isc
