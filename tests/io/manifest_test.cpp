#include "isc/io/manifest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "isc/core/exceptions.h"

namespace isc {
namespace {

namespace fs = std::filesystem;

/// A fresh folder per test, with empty "mesh" files (read_manifest only checks
/// that they exist).
class Manifest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(ISC_TEST_TMP_DIR) / (std::string("manifest_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  void touch(const std::string& relative) const {
    const fs::path p = dir_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << "mesh";
  }

  /// Writes the manifest byte for byte (CRLF kept) and returns its path.
  std::string manifest(const std::string& text, const std::string& name = "list.csv") const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

  std::string in_dir(const std::string& relative) const { return (dir_ / relative).string(); }

  /// The IoError message of reading `text`; checks it starts "<path>:<line>: "
  /// and contains every one of `parts`.
  void expect_error(const std::string& text, int line, const std::vector<std::string>& parts) const {
    const std::string path = manifest(text);
    try {
      read_manifest(path);
      ADD_FAILURE() << "no exception for:\n" << text;
    } catch (const IoError& e) {
      const std::string what = e.what();
      const std::string prefix = path + ":" + std::to_string(line) + ": ";
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << "expected prefix '" << prefix << "' in: " << what;
      for (const auto& part : parts)
        EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' not in: " << what;
    }
  }

  fs::path dir_;
};

TEST_F(Manifest, ReadsRowsResolvedAgainstItsFolder) {
  touch("a.off");
  touch("b,1.off");
  touch("sub/c.off");
  touch("q\"uote.off");
  // CRLF, a blank line, a line of spaces, quoted fields with a comma and an
  // escaped quote, spaces around fields.
  const std::string path = manifest(
      "file,class\r\n"
      "a.off,cat\r\n"
      "\r\n"
      "\"b,1.off\",\"dog, big\"\r\n"
      "   \r\n"
      " sub/c.off , cat \r\n"
      "\"q\"\"uote.off\",bird\r\n");
  const auto entries = read_manifest(path);
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[0].file, in_dir("a.off"));
  EXPECT_EQ(entries[0].label, "cat");
  EXPECT_EQ(entries[0].line, 2);
  EXPECT_EQ(entries[1].file, in_dir("b,1.off"));
  EXPECT_EQ(entries[1].label, "dog, big");
  EXPECT_EQ(entries[1].line, 4);
  EXPECT_EQ(entries[2].file, in_dir("sub/c.off"));
  EXPECT_EQ(entries[2].label, "cat");
  EXPECT_EQ(entries[2].line, 6);
  EXPECT_EQ(entries[3].file, in_dir("q\"uote.off"));
  EXPECT_EQ(entries[3].label, "bird");
  EXPECT_EQ(entries[3].line, 7);
  for (const auto& e : entries) EXPECT_TRUE(fs::is_regular_file(e.file)) << e.file;
  EXPECT_EQ(manifest_classes(entries), (std::vector<std::string>{"cat", "dog, big", "bird"}));
}

TEST_F(Manifest, ColumnsInAnyOrderWithExtraColumns) {
  touch("a.off");
  touch("b.off");
  const std::string absolute = in_dir("b.off");
  // A BOM, columns in another order, extra columns (one with a quoted comma),
  // a row longer than the header, an absolute path kept as it is.
  const std::string path = manifest(
      "\xEF\xBB\xBFid,class,notes,file\n"
      "1,horse,\"pose 1, left\",a.off\n"
      "2,cat,,\"" +
      absolute + "\",surplus\n");
  const auto entries = read_manifest(path);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].file, in_dir("a.off"));
  EXPECT_EQ(entries[0].label, "horse");
  EXPECT_EQ(entries[1].file, absolute);
  EXPECT_EQ(entries[1].label, "cat");
  EXPECT_EQ(entries[1].line, 3);
}

TEST_F(Manifest, ClassesInOrderOfFirstAppearance) {
  std::vector<ManifestEntry> entries(6);
  const char* labels[] = {"dog", "cat", "dog", "bird", "cat", "ant"};
  for (std::size_t i = 0; i < entries.size(); ++i) entries[i].label = labels[i];
  EXPECT_EQ(manifest_classes(entries), (std::vector<std::string>{"dog", "cat", "bird", "ant"}));
  EXPECT_TRUE(manifest_classes({}).empty());
}

TEST_F(Manifest, MissingMeshFile) {
  touch("a.off");
  expect_error("file,class\na.off,cat\nnope.off,cat\n", 3, {"'nope.off'", "does not exist"});
}

TEST_F(Manifest, MissingClassColumn) { expect_error("file,label\na.off,cat\n", 1, {"missing 'class'"}); }

TEST_F(Manifest, MissingFileColumn) { expect_error("\n\npath,class\na.off,cat\n", 3, {"missing 'file'"}); }

TEST_F(Manifest, EmptyClass) {
  touch("a.off");
  touch("b.off");
  expect_error("file,class\na.off,cat\nb.off,\n", 3, {"empty class", "'b.off'"});
  expect_error("file,class\na.off,  \"\"  \n", 2, {"empty class", "'a.off'"});
}

TEST_F(Manifest, EmptyFileName) {
  touch("a.off");
  expect_error("file,class\na.off,cat\n  ,dog\n", 3, {"empty file name"});
}

TEST_F(Manifest, DuplicateRowNamesTheFirstLine) {
  touch("a.off");
  touch("b.off");
  // The same file under another spelling is still the same file.
  expect_error("file,class\na.off,cat\nb.off,dog\n\n./a.off,horse\n", 5, {"'./a.off'", "listed twice", "line 2"});
  // ... and so is it by its absolute path, or through a link or "..".
  expect_error("file,class\na.off,cat\n" + in_dir("a.off") + ",dog\n", 3, {"listed twice", "line 2"});
  fs::create_symlink("a.off", in_dir("link.off"));
  expect_error("file,class\na.off,cat\nlink.off,dog\n", 3, {"'link.off'", "listed twice", "line 2"});
  fs::create_directories(in_dir("sub"));
  expect_error("file,class\nsub/../a.off,cat\na.off,dog\n", 3, {"'a.off'", "listed twice", "line 2"});
}

TEST_F(Manifest, TooFewFields) {
  touch("a.off");
  expect_error("file,class,notes\na.off,cat,x\na.off\n", 3, {"expected 3 fields, found 1"});
}

TEST_F(Manifest, UnterminatedQuote) {
  touch("a.off");
  expect_error("file,class\na.off,cat\n\"b.off,dog\n", 3, {"unterminated quote"});
}

TEST_F(Manifest, NotAText) { expect_error(std::string("file,class\na.off,c\0at\n", 22), 2, {"not a text file"}); }

TEST_F(Manifest, EmptyFile) {
  expect_error("", 1, {"empty manifest"});
  expect_error("\r\n  \n", 1, {"empty manifest"});
}

TEST_F(Manifest, HeaderOnly) {
  expect_error("file,class\r\n\r\n", 1, {"lists no meshes"});
  expect_error("\nfile,class\n", 2, {"lists no meshes"});
}

TEST_F(Manifest, MissingManifest) {
  const std::string path = in_dir("absent.csv");
  try {
    read_manifest(path);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace isc
