#pragma once
// The low spectrum of a Laplacian: the k smallest eigenpairs of the
// generalized problem W φ = λ M φ (laplacian.h), with M diagonal.

#include <Eigen/Core>
#include <string>

#include "isc/core/enum_table.h"
#include "isc/spectral/laplacian.h"

namespace isc {

enum class EigenSolverKind {
  /// Spectra's Lanczos on the 4th power of the shift-invert operator,
  /// ((A − σI) / u)⁻⁴ with u a Weyl-law estimate of λ_k and σ = −u / 20,
  /// for the symmetric form A = M^−1/2 W M^−1/2 (same eigenvalues;
  /// φ = M^−1/2 ψ); the eigenvalues are the Rayleigh quotients ψᵀAψ.
  Spectra,
  /// Eigen's dense self-adjoint decomposition of the full matrix (the
  /// report's approach; O(n³), for validation).
  Dense,
};
template <>
struct EnumTable<EigenSolverKind> {
  static constexpr const char* what = "eigensolver";
  static constexpr EnumEntry<EigenSolverKind> entries[] = {
      {EigenSolverKind::Spectra, "spectra", "shift-invert Lanczos"},
      {EigenSolverKind::Dense, "dense", "full decomposition"},
  };
};

/// The most vertices the dense solver takes: it is O(n³) in time and
/// stores n² doubles, about 20 s and 72 MB at this size on one core
/// (6.5 s at 2000, BENCHMARKS.md), minutes beyond it.
constexpr int kMaxDenseVertices = 3000;

/// The most vertices × eigenpairs the spectra solver takes: its Lanczos
/// basis holds 1.5 k vectors of #V doubles (12 bytes per unit: 180 MB at
/// the limit, 50,000 vertices at the default 300 eigenpairs), and its
/// orthogonalization grows as #V k² (a 655,362-vertex sphere at k = 300:
/// over ten minutes and 2.4 GB).
constexpr long long kMaxSpectraWork = 15'000'000;

/// The most eigenpairs any option may ask for, far beyond any useful
/// setting (Kokkinos et al. use 300), so that no option or file asks for a
/// computation that would never end.
constexpr int kMaxEigenpairs = 100000;

struct SpectrumOptions {
  /// Number of eigenpairs; must be between 1 and #V − 1 for Spectra and at
  /// most #V for dense (Kokkinos et al. use 300).
  int k = 300;
  EigenSolverKind solver = EigenSolverKind::Spectra;
  /// Spectra: Krylov subspace size; 0 picks min(#V, max(1.5 k, k + 32)).
  int ncv = 0;
  /// Spectra: relative tolerance on the Ritz values (of the operator above).
  double tolerance = 1e-10;
  /// Spectra: restarts before the solve is declared failed.
  int max_iterations = 1000;
};

struct Spectrum {
  Eigen::VectorXd values;  ///< k eigenvalues, ascending
  Eigen::MatrixXd
      vectors;  ///< #V by k eigenvectors, M-orthonormal (φᵀ M φ = I), each with its largest-magnitude entry positive
};

/// Solves for the k smallest eigenpairs. Deterministic (fixed start vector).
/// Throws InvalidInput for k out of range, the dense solver on more than
/// kMaxDenseVertices vertices, the spectra solver on more than
/// kMaxSpectraWork vertices × eigenpairs, SolverError if the factorization
/// or the iteration fails, or if an eigenvalue is not finite or is clearly
/// negative (the operator is not positive semi-definite: try "idt").
Spectrum spectrum(const Laplacian& laplacian, const SpectrumOptions& options = {});

}  // namespace isc
