#include "isc/pipeline/output_check.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/files.h"

namespace isc {
namespace {

namespace fs = std::filesystem;

struct OutputCheck : ::testing::Test {
  void SetUp() override {
    dir = test::fresh_test_folder("output_check_");
    input = (dir / "mesh.off").string();
    std::ofstream(input) << "OFF\n0 0 0\n";
  }
  /// The conflict check_outputs throws, or "" when none.
  static std::string conflict(const std::vector<std::pair<std::string, std::string>>& outputs,
                              const std::vector<std::string>& inputs) {
    try {
      check_outputs(outputs, inputs);
    } catch (const OutputConflict& e) {
      return std::string(e.kind == OutputConflict::Kind::IsInput ? "input " : "twice ") + e.name + "|" + e.other + "|" +
             e.path + "|" + e.what();
    }
    return "";
  }
  fs::path dir;
  std::string input;
};

TEST_F(OutputCheck, AnOutputThatIsAnInputByAnyPathIsRefused) {
  const std::string out = (dir / "out.csv").string();
  EXPECT_EQ(conflict({{"-o", out}}, {input}), "");
  EXPECT_EQ(conflict({{"-o", input}}, {input}),
            "input -o||" + input + "|-o " + input + " is an input: it would be overwritten");
  const std::string dotted = (dir / "." / "mesh.off").string();
  EXPECT_EQ(conflict({{"out", dotted}}, {input}).rfind("input out||", 0), 0u);
  fs::create_symlink(input, dir / "link.off");
  EXPECT_EQ(conflict({{"-o", (dir / "link.off").string()}}, {input}).rfind("input ", 0), 0u) << "a symbolic link";
  fs::create_hard_link(input, dir / "hard.off");
  EXPECT_EQ(conflict({{"-o", (dir / "hard.off").string()}}, {input}).rfind("input ", 0), 0u) << "a hard link";
  EXPECT_EQ(conflict({{"-o", ""}}, {input}), "") << "an empty path is no output";
}

TEST_F(OutputCheck, TwoOutputsNamingOneFileAreRefusedByBothNames) {
  const std::string out = (dir / "out.png").string();
  EXPECT_EQ(conflict({{"--distances", out}, {"--plot", (dir / "." / "out.png").string()}}, {}),
            "twice --plot|--distances|" + (dir / "." / "out.png").string() +
                "|--distances and --plot name the same file " + (dir / "." / "out.png").string());
}

TEST_F(OutputCheck, AnUnwritableOutputIsAnIoErrorAfterTheInputCheck) {
  EXPECT_THROW(check_outputs({{"-o", dir.string()}}, {}), IoError) << "a folder";
  EXPECT_THROW(check_outputs({{"-o", (dir / "no" / "such.csv").string()}}, {}), IoError);
}

TEST_F(OutputCheck, InputsWithMembersListsTheManifestsMeshes) {
  const std::string manifest = (dir / "m.csv").string();
  std::ofstream(manifest) << "file,class\nmesh.off,a\n";
  EXPECT_EQ(inputs_with_members({"bank"}, {manifest, ""}),
            (std::vector<std::string>{"bank", manifest, (dir / "mesh.off").string()}));
  const std::string missing = (dir / "missing.csv").string();
  EXPECT_EQ(inputs_with_members({}, {missing}), (std::vector<std::string>{missing})) << "unreadable: itself only";
}

}  // namespace
}  // namespace isc
