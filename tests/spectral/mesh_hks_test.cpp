#include "isc/spectral/mesh_hks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "isc/core/exceptions.h"
#include "support/shapes.h"

namespace isc {
namespace {

TEST(MeshHks, IsTheStagesComposed) {
  const TriMesh mesh = test::torus(24, 12);
  MeshSpectrumOptions options;
  options.spectrum.k = 40;
  const HksOptions hks = hks_options_from_string("log:16");
  const MeshHks result = mesh_hks(mesh, options, hks);
  const Spectrum s = spectrum(laplacian(mesh, options.laplacian), options.spectrum);
  EXPECT_EQ(result.spectrum.values, s.values);
  EXPECT_EQ(mesh_spectrum(mesh, options).values, s.values);
  EXPECT_EQ(result.times, hks_times(s, hks));
  EXPECT_EQ(result.signature, heat_kernel_signature(s, hks));
  EXPECT_EQ(result.signature.rows(), mesh.V.rows());
  EXPECT_EQ(result.signature.cols(), 16);
}

TEST(MeshHks, AutomaticKCutsAtTheTruncationBoundAndNeedsFixedTimes) {
  const TriMesh mesh = test::icosphere(3);
  MeshSpectrumOptions options;
  options.laplacian = LaplacianKind::Graph;
  options.auto_eigenpairs = true;
  const HksOptions seed = hks_options_from_string("seed");  // t = 100 .. 1000
  const MeshHks result = mesh_hks(mesh, options, seed);
  const Eigen::VectorXd& lambda = result.spectrum.values;
  ASSERT_GE(lambda.size(), 2);
  // The last eigenpair kept is the first whose term is negligible at t = 100.
  EXPECT_LT(std::exp(-lambda[lambda.size() - 1] * 100.0), 1e-6);
  EXPECT_GE(std::exp(-lambda[lambda.size() - 2] * 100.0), 1e-6);
  EXPECT_THROW(mesh_hks(mesh, options, hks_options_from_string("log")), InvalidInput);
}

}  // namespace
}  // namespace isc
