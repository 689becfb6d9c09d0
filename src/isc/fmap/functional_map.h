#pragma once
// A functional map from probe functions (Ovsjanikov et al. 2012): the
// k by k matrix C that carries functions on shape B to functions on shape
// A in their Laplacian bases, C = Φ_A⁺ Π Φ_B for the pointwise map Π of
// A's vertices to B's. It minimizes, over C with its first column fixed
// (the constant maps to the constant),
//
//   w_d ‖C F_B − F_A‖²                              probes preserved
// + w_m Σ_p ‖X_A^p C − C X_B^p‖²                    their multiplication operators commute
// + w_l Σ_ij C_ij² (λ_A,i − λ_B,j)² / ‖Δ‖²_F           Laplacians commute (isometry)
// + w_o α Σ_p ‖O_A^p C − C O_B^p‖²                  orientation preserved
//
// (F: the probes' coefficients, X^p and O^p: the multiplication and
// orientation operators of probe p, operators.h), the energy of Ren et al.
// 2018 with Nogneng & Ovsjanikov's commutativity. α = Σ_p ‖X^p‖² / Σ_p ‖O^p‖²
// (Frobenius, both shapes) puts the two operator terms on one scale. (The
// BCICP authors balance the terms' values at C = I instead, which is 0/0
// for two identical shapes.) The energy is quadratic, so C is the solution of one
// (k² − k)-unknown linear system (normal equations, LDLᵀ): exact and
// deterministic, no iteration.

#include <Eigen/Core>

#include "isc/fmap/operators.h"
#include "isc/fmap/spectral_shape.h"

namespace isc {

struct FunctionalMapOptions {
  /// k, the basis size on each shape (the 30–50; 2 or more).
  int basis = 30;
  ProbeOptions probes;                 ///< the probe functions (the same on both shapes)
  double descriptor_weight = 0.1;      ///< w_d (the BCICP authors' a)
  double multiplication_weight = 1.0;  ///< w_m (their b)
  double laplacian_weight = 0.1;       ///< w_l (their c)
  /// w_o, in units of α. 0 drops the term: left and right of a symmetric
  /// shape are then told apart by chance.
  double orientation_weight = 1.0;
  /// Project the solution onto the orthogonal matrices (see above).
  bool orthogonal = true;
};

/// The k by k map C of functions on B to functions on A from each shape's
/// probe functions (probe_functions(); the same options on both). Throws
/// InvalidInput for a basis size out of range or probe matrices that do
/// not fit their shapes, SolverError when the system cannot be solved.
Eigen::MatrixXd functional_map(const SpectralShape& a, const SpectralShape& b, const Eigen::MatrixXd& probes_a,
                               const Eigen::MatrixXd& probes_b, const FunctionalMapOptions& options = {});

}  // namespace isc
