#pragma once
// Functions on a mesh and the operators the functional-map energy compares
// between two shapes, each reduced to a k-dimensional Laplacian basis
// (spectral_shape.h): probe functions (the wave kernel signature), the
// multiplication operator of a function (Nogneng & Ovsjanikov 2017) and the
// orientation operator of its gradient (Ren, Poulenard, Wonka, Ovsjanikov
// 2018), which tells a map from its mirror image.

#include <Eigen/Core>

#include "isc/core/mesh.h"
#include "isc/fmap/spectral_shape.h"

namespace isc {

struct ProbeOptions {
  /// Log-energies of the wave kernel signature (wks.h; the authors' 100).
  int energies = 100;
  /// Keep every stride-th energy, starting with the first: 100 / 5 = 20
  /// probes, as in pyFM's and the BCICP authors' examples.
  int stride = 5;
  /// Eigenpairs the signature is summed over (the authors' 100); at most
  /// the shape's.
  int eigenpairs = 100;
};

/// The probe functions of a shape, #V by ⌈energies / stride⌉: the wave
/// kernel signature at every stride-th energy, each column scaled to unit
/// L² norm (fᵀ diag(mass) f = 1), so that every probe weighs the same in
/// the energy. Throws InvalidInput for bad options, SolverError and
/// InvalidInput as wave_kernel_signature() does.
Eigen::MatrixXd probe_functions(const SpectralShape& shape, const ProbeOptions& options = {});

/// Per face, ⟨n × ∇f, ∇g⟩ = n · (∇f × ∇g) for piecewise-linear f and g
/// (one value per vertex): with corners c0, c1, c2 in counter-clockwise
/// order seen along n, it is Σ_c g_c (f_{c−1} − f_{c+1}) / (2 area). Exact
/// for linear functions on a flat mesh: f = x, g = y gives 1 on faces that
/// face +z, −1 on faces that face −z. Antisymmetric in f and g.
Eigen::VectorXd face_orientation(const TriMesh& mesh, const Eigen::VectorXd& f, const Eigen::VectorXd& g);

/// The k by k matrix of g ↦ f·g in the first k basis functions:
/// Φᵀ diag(mass) diag(f) Φ. Symmetric.
Eigen::MatrixXd multiplication_operator(const SpectralShape& shape, const Eigen::VectorXd& f, int k);

/// The k by k matrix of g ↦ ⟨n × ∇f, ∇g⟩ in the first k basis functions:
/// entry (i, j) = Σ_faces area · mean(φ_i over the face) ·
/// face_orientation(f, φ_j). It changes sign with the mesh's orientation,
/// so a map between two consistently oriented shapes that commutes with it
/// preserves orientation (left stays left).
Eigen::MatrixXd orientation_operator(const SpectralShape& shape, const Eigen::VectorXd& f, int k);

}  // namespace isc
