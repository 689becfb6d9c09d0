#include "isc/mesh/intake.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "isc/core/exceptions.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"
#include "isc/mesh/resample.h"
#include "support/files.h"
#include "support/shapes.h"

namespace isc {
namespace {

bool same_mesh(const TriMesh& a, const TriMesh& b) { return a.V == b.V && a.F == b.F; }

TEST(Intake, IsReadRepairResampleInOneCall) {
  const std::string path = test::write_test_mesh("intake", "two_spheres.off", test::two_spheres());
  IntakeOptions options;
  options.vertices = 100;
  std::vector<std::string> notes;
  const TriMesh mesh = intake_mesh(path, options, [&](const std::string& note) { notes.push_back(note); });
  // The same stages called one by one give the same mesh, bit for bit.
  const RepairResult repaired = repair_mesh(read_mesh(path));
  ResampleOptions resampling;
  resampling.vertices = 100;
  EXPECT_TRUE(same_mesh(mesh, resample(repaired.mesh, resampling)));
  EXPECT_EQ(mesh.V.rows(), 100);
  EXPECT_EQ(notes, repaired.notes);
  ASSERT_FALSE(notes.empty()) << "two components: the smaller one is dropped, and said";
  EXPECT_EQ(notes[0].find(path), std::string::npos) << "notes come without the file name: " << notes[0];
}

TEST(Intake, OfAMeshInMemoryIsThatOfItsFile) {
  const std::string path = test::write_test_mesh("intake", "memory.off", test::two_spheres());
  IntakeOptions options;
  options.vertices = 120;
  std::vector<std::string> from_file, from_memory;
  const TriMesh a = intake_mesh(path, options, [&](const std::string& note) { from_file.push_back(note); });
  const TriMesh b =
      intake_mesh(read_mesh(path), options, [&](const std::string& note) { from_memory.push_back(note); });
  EXPECT_TRUE(same_mesh(a, b));
  EXPECT_EQ(from_file, from_memory);
  options.max_input_vertices = 10;
  try {
    intake_mesh(read_mesh(path), options);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "204 vertices, more than the maximum of 10 (max_input_vertices)");
  }
}

TEST(Intake, VerticesZeroKeepsTheRepairedMesh) {
  const TriMesh sphere = test::icosphere(2);
  const std::string path = test::write_test_mesh("intake", "sphere.off", sphere);
  IntakeOptions options;
  options.vertices = 0;
  std::vector<std::string> notes;
  const TriMesh mesh = intake_mesh(path, options, [&](const std::string& note) { notes.push_back(note); });
  EXPECT_EQ(mesh.V.rows(), sphere.V.rows());
  EXPECT_EQ(mesh.F.rows(), sphere.F.rows());
  EXPECT_TRUE(notes.empty()) << "a clean mesh needs no repair";
}

TEST(Intake, RefusesLargeInputsAndStrictRefusesProblemsNamingTheFile) {
  const std::string path = test::write_test_mesh("intake", "strict.off", test::two_spheres());
  IntakeOptions small;
  small.max_input_vertices = 203;  // two_spheres has 162 + 42 = 204
  try {
    intake_mesh(path, small);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), path + ": 204 vertices, more than the maximum of 203 (max_input_vertices)");
  }
  small.max_input_vertices = 204;
  small.vertices = 0;
  EXPECT_NO_THROW(intake_mesh(path, small));
  IntakeOptions strict;
  strict.strict = true;
  try {
    intake_mesh(path, strict);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find(path, 1), std::string::npos) << "the file is named once: " << e.what();
  }
  EXPECT_THROW(intake_mesh(path + ".missing", IntakeOptions{}), IoError);
}

}  // namespace
}  // namespace isc
