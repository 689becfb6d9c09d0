#pragma once
// A mesh as the functional-map stage sees it: moved to its area-weighted
// centroid, scaled to unit area, with the low spectrum of its Laplacian.
// Working at unit area makes every quantity of the stage (eigenvalues,
// probe functions, operators, the maps themselves) the same for a moved or
// scaled copy of the mesh.

#include <Eigen/Core>

#include "isc/core/mesh.h"
#include "isc/spectral/laplacian.h"
#include "isc/spectral/spectrum.h"

namespace isc {

struct SpectralShapeOptions {
  /// The operator whose eigenfunctions are the functional basis.
  LaplacianKind laplacian = LaplacianKind::IntrinsicCotan;
  /// Eigenpairs computed (the constant included): the largest basis any
  /// later step uses (ZoomOut's last size), and at least the probes' 100.
  int eigenpairs = 150;
};

struct SpectralShape {
  TriMesh mesh;            ///< the mesh, centred at its area centroid and scaled to area 1
  Eigen::VectorXd mass;    ///< #V diagonal mass of `mesh` (sums to 1)
  Eigen::VectorXd values;  ///< eigenvalues, ascending (values[0] ≈ 0)
  /// #V by eigenpairs eigenfunctions, M-orthonormal (Φᵀ diag(mass) Φ = I);
  /// on a connected mesh the first is the constant 1 (to the solver's
  /// tolerance; spectrum() makes each largest-magnitude entry positive).
  Eigen::MatrixXd basis;
  Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();  ///< the centroid removed, in input units
  double scale = 1.0;                                      ///< the factor applied after centring: 1 / √area
};

/// Centres and scales `mesh`, builds its Laplacian and solves for
/// options.eigenpairs eigenpairs with Spectra. Throws InvalidInput for an
/// eigenpair count below 2 or not below #V, and what laplacian() and
/// spectrum() throw.
SpectralShape spectral_shape(const TriMesh& mesh, const SpectralShapeOptions& options = {});

}  // namespace isc
