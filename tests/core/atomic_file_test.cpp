#include "isc/core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "isc/core/exceptions.h"

namespace isc {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(ISC_TEST_TMP_DIR) / ("atomic_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::size_t count_files(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFile, WritesWholeFile) {
  const fs::path dir = scratch("whole");
  write_atomically((dir / "a.txt").string(), [](std::ostream& out) { out << "hello\n"; });
  std::ifstream in(dir / "a.txt");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "hello\n");
  EXPECT_EQ(count_files(dir), 1u);  // no temporary left behind
}

TEST(AtomicFile, FailedWriterLeavesNothingAndKeepsTheOldFile) {
  const fs::path dir = scratch("fail");
  const std::string path = (dir / "a.txt").string();
  write_atomically(path, [](std::ostream& out) { out << "old"; });
  EXPECT_THROW(write_atomically(path,
                                [](std::ostream& out) {
                                  out << "half";
                                  throw InvalidInput("stop");
                                }),
               InvalidInput);
  std::ifstream in(path);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "old");
  EXPECT_EQ(count_files(dir), 1u);
}

TEST(AtomicFile, UncommittedFileIsRemovedAndTempKeepsExtension) {
  const fs::path dir = scratch("uncommitted");
  std::string temp;
  {
    AtomicFile f((dir / "mesh.ply").string());
    temp = f.temp_path();
    EXPECT_EQ(fs::path(temp).extension(), ".ply");
    EXPECT_EQ(fs::path(temp).parent_path(), dir);
    std::ofstream(temp) << "x";
  }
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_FALSE(fs::exists(dir / "mesh.ply"));
}

TEST(AtomicFile, NamesOfTheLongestLegalLengthAreWritten) {
  // The temporary beside the target once added ~16 bytes to its name, so
  // names over about 240 bytes failed with "File name too long".
  const fs::path dir = scratch("long");
  const std::string e_acute = "\xc3\xa9";  // two bytes: the cut must not split it
  for (const std::string& name : {std::string(251, 'a') + ".png", std::string(247, 'b') + ".yml.gz",
                                  std::string(1, 'c') + std::string(254, 'x'), "." + std::string(254, 'g'), [&] {
                                    std::string accents;
                                    for (int i = 0; i < 125; ++i) accents += e_acute;
                                    return accents + ".txt";
                                  }()}) {
    ASSERT_LE(name.size(), 255u);
    const std::string path = (dir / name).string();
    write_atomically(path, [&](std::ostream& out) { out << name; });
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    EXPECT_EQ(s.str(), name) << name.size();
    AtomicFile file(path);
    const std::string temp = fs::path(file.temp_path()).filename().string();
    EXPECT_LE(temp.size(), 255u);
    for (std::size_t i = 0; i < temp.size(); ++i) {  // whole characters only
      if (static_cast<unsigned char>(temp[i]) == 0xA9) {
        EXPECT_EQ(static_cast<unsigned char>(temp[i - 1]), 0xC3);
      }
    }
    EXPECT_NE(static_cast<unsigned char>(temp.back()), 0xC3);
    EXPECT_EQ(fs::path(file.temp_path()).parent_path(), dir);
  }
  EXPECT_EQ(count_files(dir), 5u);  // no temporary left behind
}

TEST(AtomicFile, MissingFolderIsAnIoErrorNamingThePath) {
  const std::string path = (fs::path(ISC_TEST_TMP_DIR) / "no" / "such" / "dir" / "a.txt").string();
  try {
    write_atomically(path, [](std::ostream& out) { out << "x"; });
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot create file", 0), 0u) << e.what();
  }
  EXPECT_THROW(AtomicFile{path}, IoError);  // refused before anything is written
}

TEST(AtomicFile, AFolderInThePlaceOfTheFileIsRefusedBeforeWriting) {
  const fs::path dir = fs::path(ISC_TEST_TMP_DIR) / "atomic_folder_target";
  fs::remove_all(dir);
  fs::create_directories(dir / "out.csv");
  try {
    AtomicFile f((dir / "out.csv").string());
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "out.csv").string() + ": is a folder, not a file to write");
  }
  EXPECT_THROW(write_atomically((dir / "out.csv").string(), [](std::ostream& out) { out << "x"; }), IoError);
  EXPECT_TRUE(fs::is_directory(dir / "out.csv"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no temporary left
}

}  // namespace
}  // namespace isc
