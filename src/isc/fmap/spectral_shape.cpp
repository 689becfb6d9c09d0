#include "isc/fmap/spectral_shape.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "isc/core/exceptions.h"

namespace isc {

SpectralShape spectral_shape(const TriMesh& mesh, const SpectralShapeOptions& options) {
  require_pipeline_mesh(mesh, "spectral shape");
  const auto n = static_cast<int>(mesh.V.rows());
  if (options.eigenpairs < 2 || options.eigenpairs >= n)
    throw InvalidInput("spectral shape: " + std::to_string(options.eigenpairs) + " eigenpairs asked of a mesh of " +
                       std::to_string(n) + " vertices (need 2 to #V - 1)");
  SpectralShape shape;
  // Area-weighted centroid: the mean of face centroids weighted by area,
  // which does not depend on how finely the surface is triangulated.
  double area = 0.0;
  Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::RowVector3d p = mesh.V.row(mesh.F(f, 0)), q = mesh.V.row(mesh.F(f, 1)), r = mesh.V.row(mesh.F(f, 2));
    const double a = 0.5 * (q - p).cross(r - p).norm();
    area += a;
    centre += a * (p + q + r) / 3.0;
  }
  if (!(area > 0.0) || !std::isfinite(area)) throw InvalidInput("spectral shape: the mesh has no area");
  centre /= area;
  shape.centre = centre;
  shape.scale = 1.0 / std::sqrt(area);
  shape.mesh.F = mesh.F;
  shape.mesh.V = (mesh.V.rowwise() - centre) * shape.scale;

  const Laplacian operator_ = laplacian(shape.mesh, options.laplacian);
  SpectrumOptions spectrum_options;
  spectrum_options.k = options.eigenpairs;
  Spectrum spectrum_ = spectrum(operator_, spectrum_options);
  shape.mass = operator_.M;
  shape.values = std::move(spectrum_.values);
  shape.basis = std::move(spectrum_.vectors);
  return shape;
}

}  // namespace isc
