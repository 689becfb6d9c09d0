#include "isc/fmap/operators.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "isc/core/exceptions.h"
#include "isc/spectral/wks.h"

namespace isc {

namespace {

void require_basis(const SpectralShape& shape, int k, const char* what) {
  if (k < 1 || k > shape.basis.cols())
    throw InvalidInput(std::string(what) + ": basis size " + std::to_string(k) + " out of range (the shape has " +
                       std::to_string(shape.basis.cols()) + " basis functions)");
}

void require_function(const TriMesh& mesh, const Eigen::VectorXd& f, const char* what) {
  if (f.size() != mesh.V.rows())
    throw InvalidInput(std::string(what) + ": a function of " + std::to_string(f.size()) + " values on a mesh of " +
                       std::to_string(mesh.V.rows()) + " vertices");
}

/// Rows: faces; entries (f, c): the weight of corner c's value of g in
/// face_orientation(f, g), i.e. (f_{c−1} − f_{c+1}) / (2 area).
Eigen::MatrixXd corner_weights(const TriMesh& mesh, const Eigen::VectorXd& f) {
  Eigen::MatrixXd w(mesh.F.rows(), 3);
  for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
    const Eigen::RowVector3d p = mesh.V.row(mesh.F(t, 0)), q = mesh.V.row(mesh.F(t, 1)), r = mesh.V.row(mesh.F(t, 2));
    const double twice_area = (q - p).cross(r - p).norm();
    for (int c = 0; c < 3; ++c) {
      const double before = f[mesh.F(t, (c + 2) % 3)], after = f[mesh.F(t, (c + 1) % 3)];
      w(t, c) = twice_area > 0.0 ? (before - after) / twice_area : 0.0;
    }
  }
  return w;
}

}  // namespace

Eigen::MatrixXd probe_functions(const SpectralShape& shape, const ProbeOptions& options) {
  if (options.stride < 1) throw InvalidInput("probe functions: the stride must be at least 1");
  if (options.eigenpairs < 3 || options.eigenpairs > shape.basis.cols())
    throw InvalidInput("probe functions: " + std::to_string(options.eigenpairs) + " eigenpairs asked of a shape with " +
                       std::to_string(shape.basis.cols()) + " (need 3 or more)");
  Spectrum spectrum;
  spectrum.values = shape.values.head(options.eigenpairs);
  spectrum.vectors = shape.basis.leftCols(options.eigenpairs);
  WksOptions wks;
  wks.energies = options.energies;
  const Eigen::MatrixXd all = wave_kernel_signature(spectrum, wks);
  const Eigen::Index count = (all.cols() + options.stride - 1) / options.stride;
  Eigen::MatrixXd probes(all.rows(), count);
  for (Eigen::Index c = 0; c < count; ++c) {
    const Eigen::VectorXd column = all.col(c * options.stride);
    const double norm = std::sqrt(column.dot(shape.mass.asDiagonal() * column));
    if (!(norm > 0.0)) throw SolverError("probe functions: wave kernel signature " + std::to_string(c) + " is zero");
    probes.col(c) = column / norm;
  }
  return probes;
}

Eigen::VectorXd face_orientation(const TriMesh& mesh, const Eigen::VectorXd& f, const Eigen::VectorXd& g) {
  require_function(mesh, f, "face orientation");
  require_function(mesh, g, "face orientation");
  const Eigen::MatrixXd w = corner_weights(mesh, f);
  Eigen::VectorXd out(mesh.F.rows());
  for (Eigen::Index t = 0; t < mesh.F.rows(); ++t)
    out[t] = w(t, 0) * g[mesh.F(t, 0)] + w(t, 1) * g[mesh.F(t, 1)] + w(t, 2) * g[mesh.F(t, 2)];
  return out;
}

Eigen::MatrixXd multiplication_operator(const SpectralShape& shape, const Eigen::VectorXd& f, int k) {
  require_basis(shape, k, "multiplication operator");
  require_function(shape.mesh, f, "multiplication operator");
  const auto phi = shape.basis.leftCols(k);
  return phi.transpose() * (shape.mass.cwiseProduct(f)).asDiagonal() * phi;
}

Eigen::MatrixXd orientation_operator(const SpectralShape& shape, const Eigen::VectorXd& f, int k) {
  require_basis(shape, k, "orientation operator");
  require_function(shape.mesh, f, "orientation operator");
  const TriMesh& mesh = shape.mesh;
  const auto phi = shape.basis.leftCols(k);
  const Eigen::MatrixXd w = corner_weights(mesh, f);
  // mean[t] = area · mean of φ over face t; bracket[t] = face_orientation(f, φ).
  Eigen::MatrixXd mean(mesh.F.rows(), k), bracket(mesh.F.rows(), k);
  for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
    const Eigen::RowVector3d p = mesh.V.row(mesh.F(t, 0)), q = mesh.V.row(mesh.F(t, 1)), r = mesh.V.row(mesh.F(t, 2));
    const double area = 0.5 * (q - p).cross(r - p).norm();
    const auto a = phi.row(mesh.F(t, 0)), b = phi.row(mesh.F(t, 1)), c = phi.row(mesh.F(t, 2));
    mean.row(t) = (area / 3.0) * (a + b + c);
    bracket.row(t) = w(t, 0) * a + w(t, 1) * b + w(t, 2) * c;
  }
  return mean.transpose() * bracket;
}

}  // namespace isc
