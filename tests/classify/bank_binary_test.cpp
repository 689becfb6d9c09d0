// The binary bank format: exact round trips in both formats, how the format
// is chosen and recognized, and refusal of damaged and forged files.

#include "isc/classify/detail/bank_binary.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>

#include "isc/classify/template_bank.h"
#include "isc/core/detail/hash.h"
#include "isc/core/exceptions.h"
#include "isc/descriptor/descriptor_io.h"
#include "isc/io/storage.h"
#include "support/files.h"
#include "support/refusals.h"
#include "support/same_bytes.h"

namespace isc {
// Named, not anonymous: the stage's test files are compiled as one unity
// source (tests/CMakeLists.txt), and other files define some of these names.
namespace bank_binary_test {

namespace fs = std::filesystem;

constexpr int kRows = 16, kCols = 8, kPoints = 5;

DescriptorOptions small_options() {
  DescriptorOptions o;
  o.samples = kRows;
  o.radii = {0.1, 0.2};  // 2 rings × 4 bins × 1 field
  return o;
}

/// Columns as describe() makes them: with 4 angular bins the |DFT| of the
/// third harmonic equals the first's, so columns 3 and 7 repeat 1 and 5.
cv::Mat descriptor_like(std::uint64_t seed, int rows) {
  cv::Mat m(rows, kCols, CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0.0, 1.0);
  m.col(1).copyTo(m.col(3));
  m.col(5).copyTo(m.col(7));
  return m;
}

/// A bank with everything a bank can hold: global descriptors, scales, the
/// unknown threshold and point sets; two classes of three.
TemplateBank full_bank() {
  std::vector<LabelledDescriptor> members;
  for (int i = 0; i < 6; ++i) {
    LabelledDescriptor m;
    m.matrix = descriptor_like(10 + static_cast<std::uint64_t>(i), kRows);
    m.label = i % 2;
    m.source = "meshes/" + std::to_string(i) + ".off";
    m.points = descriptor_like(100 + static_cast<std::uint64_t>(i), kPoints);
    cv::RNG rng(1000 + static_cast<std::uint64_t>(i));
    for (int k = 0; k < 30; ++k) m.global.shape_dna.push_back(static_cast<float>(rng.gaussian(1.0)));
    for (int k = 0; k < 64; ++k) m.global.harmonics.push_back(static_cast<float>(rng.uniform(0.0, 0.1)));
    members.push_back(m);
  }
  BankSettings settings;
  settings.points = kPoints;
  return build_bank({"cat", "horse"}, members, small_options(), 2000, settings);
}

using test::same_bytes;

void expect_same(const TemplateBank& a, const TemplateBank& b) {
  EXPECT_EQ(to_string(a.options), to_string(b.options));
  EXPECT_EQ(a.options.radii, b.options.radii);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.settings.mode, b.settings.mode);
  EXPECT_EQ(a.settings.normalization, b.settings.normalization);
  EXPECT_EQ(a.settings.points, b.settings.points);
  EXPECT_EQ(a.classes, b.classes);
  EXPECT_EQ(a.scales, b.scales);
  EXPECT_EQ(std::memcmp(&a.unknown_above, &b.unknown_above, sizeof(double)), 0);
  for (const auto* lists : {&a.templates, &a.point_sets}) {
    const auto& other = lists == &a.templates ? b.templates : b.point_sets;
    ASSERT_EQ(lists->size(), other.size());
    for (std::size_t t = 0; t < other.size(); ++t) {
      EXPECT_EQ((*lists)[t].label, other[t].label);
      EXPECT_EQ((*lists)[t].source, other[t].source);
      EXPECT_TRUE(same_bytes((*lists)[t].matrix, other[t].matrix)) << t;
      EXPECT_EQ((*lists)[t].global.shape_dna, other[t].global.shape_dna);
      EXPECT_EQ((*lists)[t].global.harmonics, other[t].global.harmonics);
    }
  }
}

class BankBinary : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_test_folder("bank_binary_"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static std::string read_bytes(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  static void write_bytes(const std::string& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
  }

  /// read_bank(p) throws IoError naming p and containing `part`.
  static void expect_refused(const std::string& p, const std::string& part = "") {
    test::expect_refused([&] { read_bank(p); }, p, part);
  }

  /// The payload of a binary bank file (inflated; its checksum checked).
  static std::string payload_of(const std::string& file) {
    std::uint64_t size = 0;
    std::memcpy(&size, file.data() + detail::kBinaryBankMagicSize + 4, 8);
    std::string payload(size, '\0');
    uLongf got = static_cast<uLongf>(size);
    const std::size_t head = detail::kBinaryBankMagicSize + 20;
    EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(payload.data()), &got,
                         reinterpret_cast<const Bytef*>(file.data() + head), static_cast<uLong>(file.size() - head)),
              Z_OK);
    return payload;
  }
  /// A file around `payload` with a sound size, checksum and stream: what
  /// a forger who knows the format writes.
  static std::string file_of(const std::string& payload) {
    std::string file(detail::kBinaryBankMagic, detail::kBinaryBankMagicSize);
    const std::uint32_t order = 0x01020304u;
    const std::uint64_t size = payload.size(), sum = Fnv1a64().add(payload.data(), payload.size()).value();
    file.append(reinterpret_cast<const char*>(&order), 4);
    file.append(reinterpret_cast<const char*>(&size), 8);
    file.append(reinterpret_cast<const char*>(&sum), 8);
    uLongf packed = compressBound(static_cast<uLong>(payload.size()));
    std::string stream(packed, '\0');
    compress(reinterpret_cast<Bytef*>(stream.data()), &packed, reinterpret_cast<const Bytef*>(payload.data()),
             static_cast<uLong>(payload.size()));
    stream.resize(packed);
    return file + stream;
  }

  fs::path dir_;
};

TEST_F(BankBinary, BothFormatsReadBackBitForBit) {
  const TemplateBank bank = full_bank();
  ASSERT_TRUE(bank.has_global());
  ASSERT_EQ(bank.point_sets.size(), 6u);
  write_bank(path("bank.iscbank"), bank);
  write_bank(path("bank.yml.gz"), bank);
  const TemplateBank binary = read_bank(path("bank.iscbank")), yaml = read_bank(path("bank.yml.gz"));
  expect_same(bank, binary);
  expect_same(bank, yaml);
  // Converting the YAML bank gives the same binary file, byte for byte.
  EXPECT_EQ(detail::encode_binary_bank(yaml), read_bytes(path("bank.iscbank")));
  // Read by content, not by name: a binary bank under a YAML name.
  write_bank(path("binary.yml.gz"), bank, BankFormat::Binary);
  expect_same(bank, read_bank(path("binary.yml.gz")));
  write_bank(path("yaml.iscbank"), bank, BankFormat::Yaml);
  expect_same(bank, read_bank(path("yaml.iscbank")));
  EXPECT_EQ(read_bytes(path("bank.iscbank")).substr(0, 12), "isc-bank-b3\n");
  EXPECT_EQ(read_bytes(path("yaml.iscbank")).substr(0, 10), "%YAML:1.0\n");
}

TEST_F(BankBinary, TheNameChoosesTheFormat) {
  for (const char* yaml : {"a.yml", "a.yml.gz", "dir/a.yaml", "a.yaml.gz"})
    EXPECT_EQ(bank_format_for(yaml), BankFormat::Yaml) << yaml;
  for (const char* binary : {"a.iscbank", "a", "a.gz", "a.yml.bak", "yml"})
    EXPECT_EQ(bank_format_for(binary), BankFormat::Binary) << binary;
  EXPECT_EQ(from_string<BankFormat>("yaml"), BankFormat::Yaml);
  EXPECT_EQ(to_string(BankFormat::Binary), "binary");
}

TEST_F(BankBinary, RepeatedColumnsAreStoredOnce) {
  // The payload's size (bytes 16-23 of the file, before compression).
  const auto payload_size = [](const std::string& file) {
    std::uint64_t size = 0;
    std::memcpy(&size, file.data() + 16, 8);
    return size;
  };
  TemplateBank bank = full_bank();
  const std::uint64_t with_repeats = payload_size(detail::encode_binary_bank(bank));
  // Every column a copy of the first: each template stores one column's
  // values instead of six (columns 3 and 7 repeated before).
  for (auto& t : bank.templates)
    for (int c = 1; c < kCols; ++c) t.matrix.col(0).copyTo(t.matrix.col(c));
  const std::string copies = detail::encode_binary_bank(bank);
  EXPECT_EQ(with_repeats - payload_size(copies), bank.templates.size() * 5 * kRows * sizeof(float));
  write_bytes(path("copies.iscbank"), copies);
  expect_same(bank, read_bank(path("copies.iscbank")));
  // And a bank whose repeats are broken by one bit reads back with that bit.
  bank = full_bank();
  std::uint32_t bits = 0;
  std::memcpy(&bits, &bank.templates[2].matrix.at<float>(4, 3), 4);
  bits ^= 1u;
  std::memcpy(&bank.templates[2].matrix.at<float>(4, 3), &bits, 4);
  write_bank(path("bit.iscbank"), bank);
  expect_same(bank, read_bank(path("bit.iscbank")));
}

TEST_F(BankBinary, DamagedFilesAreRefusedNamingTheFile) {
  write_bank(path("bank.iscbank"), full_bank());
  const std::string file = read_bytes(path("bank.iscbank"));
  // Every cut through the fixed head, and cuts through the stream.
  for (std::size_t cut : {0, 1, 11, 12, 15, 16, 23, 24, 31, 32, 40, 100, 1000})
    if (cut < file.size()) {
      write_bytes(path("cut.iscbank"), file.substr(0, cut));
      expect_refused(path("cut.iscbank"));
    }
  write_bytes(path("cut.iscbank"), file.substr(0, file.size() - 1));
  expect_refused(path("cut.iscbank"), "damaged or truncated");
  write_bytes(path("long.iscbank"), file + "x");
  expect_refused(path("long.iscbank"), "followed by other bytes");
  // One flipped bit anywhere in the byte-order mark, the sizes or the stream.
  for (std::size_t at : {12, 16, 17, 24, 40, 200, 2000})
    if (at < file.size()) {
      std::string flipped = file;
      flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
      write_bytes(path("flipped.iscbank"), flipped);
      expect_refused(path("flipped.iscbank"));
    }
  std::string other_order = file;
  std::reverse(other_order.begin() + 12, other_order.begin() + 16);
  write_bytes(path("order.iscbank"), other_order);
  expect_refused(path("order.iscbank"), "other byte order");
  // A size beyond the limit is refused before anything is allocated.
  std::string huge = file;
  const std::uint64_t size = std::uint64_t{1} << 40;
  std::memcpy(huge.data() + 16, &size, 8);
  write_bytes(path("huge.iscbank"), huge);
  expect_refused(path("huge.iscbank"), "more than the");
  // So is a size within that limit that the stream cannot inflate to: zlib
  // inflates at most 1032 bytes per byte. (A 1 GiB payload once was
  // allocated, and zeroed, before inflating the few kB that followed.)
  const std::uint64_t packed = file.size() - 32;
  for (const std::uint64_t claim : {kMaxStorageBytes, 1032 * packed + 1}) {
    std::memcpy(huge.data() + 16, &claim, 8);
    write_bytes(path("claim.iscbank"), huge);
    expect_refused(path("claim.iscbank"), "inflates to " + std::to_string(claim) + " bytes, more than its " +
                                              std::to_string(packed) + " compressed bytes can hold");
  }
  // A size its stream could reach but does not, more or less than the
  // stream holds: refused once the stream ends or passes it.
  std::uint64_t real = 0;
  std::memcpy(&real, file.data() + 16, 8);
  for (const std::uint64_t claim : {1032 * packed, real + 1, real - 1, std::uint64_t{1}}) {
    std::memcpy(huge.data() + 16, &claim, 8);
    write_bytes(path("claim.iscbank"), huge);
    expect_refused(path("claim.iscbank"), "its compressed data has another size");
  }
  // A sound stream of another payload: the checksum.
  std::string swapped = file;
  std::uint64_t sum = 0;
  std::memcpy(&sum, swapped.data() + 24, 8);
  sum ^= 1u;
  std::memcpy(swapped.data() + 24, &sum, 8);
  write_bytes(path("sum.iscbank"), swapped);
  expect_refused(path("sum.iscbank"), "checksum mismatch");
}

TEST_F(BankBinary, ForgedPayloadsAreRefusedNamingTheFile) {
  write_bank(path("bank.iscbank"), full_bank());
  const std::string payload = payload_of(read_bytes(path("bank.iscbank")));
  write_bytes(path("same.iscbank"), file_of(payload));
  ASSERT_NO_THROW(read_bank(path("same.iscbank")));
  std::uint32_t header = 0;
  std::memcpy(&header, payload.data(), 4);
  const std::size_t templates = 4 + header;  // the template count
  // `parsed`: the payload parser alone (the fuzzer's way in) refuses it
  // too; else it is read_bank's check of what the options imply.
  const auto forge = [&](const std::string& name, const std::string& forged, const std::string& part,
                         bool parsed = true) {
    write_bytes(path(name), file_of(forged));
    expect_refused(path(name), part);
    if (parsed) {
      EXPECT_THROW(detail::parse_binary_bank_payload(forged.data(), forged.size(), path(name)), IoError) << name;
    }
  };
  const auto put32 = [](std::string s, std::size_t at, std::int32_t v) {
    std::memcpy(s.data() + at, &v, 4);
    return s;
  };
  forge("count.iscbank", put32(payload, templates, 0x7fffffff), "more templates than the file holds");
  forge("none.iscbank", put32(payload, templates, 0), "malformed bank file");
  // The first template: label, source, then rows and columns.
  std::uint32_t source = 0;
  std::memcpy(&source, payload.data() + templates + 8, 4);
  const std::size_t rows = templates + 12 + source;
  forge("rows.iscbank", put32(payload, rows, 1 << 30), "a matrix of");
  forge("negative.iscbank", put32(payload, rows + 4, -8), "a matrix of");
  forge("forward.iscbank", put32(payload, rows + 8, 5), "refers to column 5");
  // A matrix of repeated columns far larger than the file: refused before
  // anything of its size is allocated. (Rows and columns each fit the file;
  // their product does not.)
  const auto side = static_cast<std::int32_t>(payload.size() / 4);
  ASSERT_GT(4.0 * side * side, 64.0 * static_cast<double>(payload.size()) + (1 << 20));
  forge("wide.iscbank", put32(put32(payload, rows, side), rows + 4, side), "expands beyond");
  forge("label.iscbank", put32(payload, templates + 4, 7), "class is out of range", false);
  forge("trailing.iscbank", payload + "x", "trailing bytes");
  forge("short.iscbank", payload.substr(0, payload.size() - 3), "malformed bank file");
  // The header is YAML: deep nesting never reaches OpenCV's recursive parser.
  std::string deep = "%YAML:1.0\n---\nformat: isc-bank-b3\nx: " + std::string(100, '[') + "\n";
  std::string nested = payload;
  const std::uint32_t length = static_cast<std::uint32_t>(deep.size());
  nested.replace(0, 4 + header, std::string(reinterpret_cast<const char*>(&length), 4) + deep);
  forge("nested.iscbank", nested, "nested more than");
  std::string retagged = payload;
  const std::size_t tag = retagged.find("isc-bank-b3");
  ASSERT_LT(tag, 4 + header);
  retagged.replace(tag, 11, "isc-bank-x1");
  forge("retagged.iscbank", retagged, "not an isc template bank");
}

// Each field a bank's checksum covers, changed in the file as an editor
// would change it (the file rewritten with that one change, its checksum
// left as it was): refused by the checksum, in both formats. The edits keep
// the bank consistent with itself, so that nothing but the checksum can
// tell: without it each edited bank would be read and believed (a halved
// unknown_above turns queries into "unknown").
TEST_F(BankBinary, EveryFieldEditedWithoutItsChecksumIsRefused) {
  const TemplateBank bank = full_bank();
  ASSERT_TRUE(bank.has_global());
  ASSERT_TRUE(std::isfinite(bank.unknown_above));
  const std::vector<std::pair<std::string, std::function<void(TemplateBank&)>>> edits = {
      {"unknown_above", [](TemplateBank& b) { b.unknown_above *= 0.5; }},
      {"a scale", [](TemplateBank& b) { b.scales[2][1] *= 1.5; }},
      {"a Shape-DNA value", [](TemplateBank& b) { b.point_sets[1].global.shape_dna[3] += 0.25f; }},
      {"a shell harmonic", [](TemplateBank& b) { b.point_sets[4].global.harmonics[10] *= 0.5f; }},
      {"no global descriptors",
       [](TemplateBank& b) {
         b.scales.clear();
         b.unknown_above = std::numeric_limits<double>::infinity();
         for (auto& t : b.point_sets) t.global = {};
       }},
      {"the mode", [](TemplateBank& b) { b.settings.mode = BankMode::Mean; }},
      {"the normalization", [](TemplateBank& b) { b.settings.normalization = ColumnNormalization::None; }},
      {"the resampling target", [](TemplateBank& b) { b.vertices = 2001; }},
      {"a descriptor option", [](TemplateBank& b) { b.options.eigenpairs += 1; }},
      {"a class name", [](TemplateBank& b) { b.classes[1] = "house"; }},
      {"the class order", [](TemplateBank& b) { std::swap(b.classes[0], b.classes[1]); }},
      {"a template's value", [](TemplateBank& b) { b.templates[2].matrix.at<float>(7, 4) += 0.125f; }},
      {"a template's class", [](TemplateBank& b) { b.templates[0].label = 1; }},
      {"a template's source", [](TemplateBank& b) { b.templates[3].source = "meshes/9.off"; }},
      {"a point row's value", [](TemplateBank& b) { b.point_sets[3].matrix.at<float>(2, 4) += 0.125f; }},
      {"a point set's class", [](TemplateBank& b) { b.point_sets[5].label = 0; }},
      {"a point set's source", [](TemplateBank& b) { b.point_sets[0].source = "meshes/9.off"; }},
      {"no point sets",
       [](TemplateBank& b) {
         b.settings.points = 0;
         b.point_sets.clear();
         b.scales.clear();
         b.unknown_above = std::numeric_limits<double>::infinity();
       }},
  };
  // The checksum's place: the YAML's last node, the binary head's bytes 24-31.
  const auto yaml_sum = [](const std::string& text) { return text.rfind("\nchecksum: "); };
  for (const std::string name : {"bank.yml", "bank.iscbank"}) {
    write_bank(path(name), bank);
    const std::string original = read_bytes(path(name));
    const bool yaml = name == "bank.yml";
    ASSERT_NE(yaml ? yaml_sum(original) : 0, std::string::npos);
    for (const auto& [what, edit] : edits) {
      SCOPED_TRACE(name + ": " + what);
      TemplateBank edited = bank;
      for (auto* list : {&edited.templates, &edited.point_sets})
        for (auto& t : *list) t.matrix = t.matrix.clone();
      edit(edited);
      const std::string p = path("edited_" + name);
      write_bank(p, edited);
      ASSERT_NO_THROW(read_bank(p));  // sound with its own checksum
      std::string file = read_bytes(p);
      ASSERT_NE(file, original);
      if (yaml) {
        const std::size_t at = yaml_sum(file), from = yaml_sum(original);
        ASSERT_NE(at, std::string::npos);
        file.replace(at, std::string::npos, original.substr(from));
      } else {
        file.replace(24, 8, original.substr(24, 8));
      }
      write_bytes(p, file);
      expect_refused(p, "checksum mismatch (the file was modified or damaged)");
    }
  }
}

}  // namespace bank_binary_test
}  // namespace isc
