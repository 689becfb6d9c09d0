#include "isc/spectral/spectrum.h"

#include <Spectra/SymEigsSolver.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <utility>
#include <vector>

#include "isc/core/cancel.h"
#include "isc/core/exceptions.h"

namespace isc {

namespace {

/// y = ((A − σI) / unit)⁻ᵖ x for a symmetric sparse A: a sparse Cholesky
/// (LDLᵀ, AMD ordering) of (A − σI) / unit, applied p times per product.
/// Spectra's own SparseSymShiftSolve uses a general LU, which is slower for
/// this symmetric system.
///
/// Why a power: the cost of the solve is dominated by the Lanczos
/// re-orthogonalization and Spectra's dense tridiagonal work, both of which
/// grow with the number of Lanczos steps, while one sparse solve costs a
/// tenth of one re-orthogonalization at k = 300. Raising the shift-invert
/// operator to the power p multiplies the relative gap between λ_k and
/// λ_{k+1} (the rate that decides how many steps are needed) by about p, at
/// the cost of p triangular-solve pairs per step.
///
/// Why `unit`: Spectra's convergence test floors |θ| at ε^(2/3) ≈ 4e-11, so
/// the transformed values ((λ − σ) / unit)⁻ᵖ of the wanted eigenvalues must
/// stay far above that; dividing by an estimate of λ_k keeps them near 1 for
/// any mesh scale.
class ShiftInvertPower {
 public:
  using Scalar = double;
  ShiftInvertPower(const Eigen::SparseMatrix<double>& A, double sigma, double unit, int power)
      : n_(A.rows()), power_(power), tmp_(A.rows()) {
    Eigen::SparseMatrix<double> I(A.rows(), A.cols());
    I.setIdentity();
    const Eigen::SparseMatrix<double> shifted = (A - sigma * I) / unit;
    solver_.compute(shifted);
    if (solver_.info() != Eigen::Success)
      throw SolverError("spectrum: sparse Cholesky factorization of the shifted operator failed");
  }

  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }

  void perform_op(const double* x_in, double* y_out) const {
    check_cancelled();  // Spectra's every step
    Eigen::Map<const Eigen::VectorXd> x(x_in, n_);
    Eigen::Map<Eigen::VectorXd> y(y_out, n_);
    y.noalias() = solver_.solve(x);
    for (int i = 1; i < power_; ++i) {
      tmp_ = y;
      y.noalias() = solver_.solve(tmp_);
    }
  }

 private:
  Eigen::Index n_;
  int power_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
  mutable Eigen::VectorXd tmp_;
};

/// Flips each column so that its entry of largest magnitude is positive
/// (the first such entry on ties), making the output independent of the
/// solver's arbitrary sign choice.
void fix_signs(Eigen::MatrixXd& vectors) {
  for (Eigen::Index j = 0; j < vectors.cols(); ++j) {
    Eigen::Index arg = 0;
    double best = -1.0;
    for (Eigen::Index i = 0; i < vectors.rows(); ++i) {
      const double a = std::abs(vectors(i, j));
      if (a > best) {
        best = a;
        arg = i;
      }
    }
    if (vectors(arg, j) < 0.0) vectors.col(j) = -vectors.col(j);
  }
}

/// `scale`: the operator's mean eigenvalue, trace(M⁻¹ W) / n. A computed
/// eigenvalue counts as negative below −1e-8 × max(λ_k, scale): relative to
/// the spectrum found, but never to λ_k alone, which is the round-off-sized
/// zero eigenvalue itself when k = 1.
void check_result(const Spectrum& s, LaplacianKind kind, double scale) {
  if (!s.values.allFinite() || !s.vectors.allFinite())
    throw SolverError("spectrum: solver returned NaN or infinite values");
  const double top = std::max({std::abs(s.values.maxCoeff()), scale, 1e-300});
  const double low = s.values.minCoeff();
  if (low < -1e-8 * top) {
    std::ostringstream msg;
    msg << "spectrum: the " << to_string(kind) << " operator has a negative eigenvalue (" << low
        << ") on this mesh: it is not positive semi-definite here"
        << (kind == LaplacianKind::Cotan ? "; use the intrinsic Delaunay Laplacian ('idt')" : "");
    throw SolverError(msg.str());
  }
}

/// Throws InvalidInput unless W is square, M has one positive, finite entry
/// per row of W, and 1 <= k <= the most eigenpairs the solver can return.
void validate(const Laplacian& laplacian, const SpectrumOptions& options) {
  const Eigen::Index n = laplacian.W.rows();
  const int k = options.k;
  if (n == 0 || laplacian.W.cols() != n || laplacian.M.size() != n)
    throw InvalidInput("spectrum: operator and mass sizes do not match");
  if ((laplacian.M.array() <= 0.0).any() || !laplacian.M.allFinite())
    throw InvalidInput("spectrum: mass matrix has a non-positive or non-finite entry");
  if (options.solver == EigenSolverKind::Dense && n > kMaxDenseVertices)
    throw InvalidInput("spectrum: the dense solver takes at most " + std::to_string(kMaxDenseVertices) +
                       " vertices (O(n^3): this mesh of " + std::to_string(n) +
                       " would take minutes); use the spectra solver or resample to fewer vertices");
  if (options.solver == EigenSolverKind::Spectra && static_cast<long long>(n) * k > kMaxSpectraWork)
    throw InvalidInput(
        "spectrum: " + std::to_string(n) + " vertices x " + std::to_string(k) + " eigenpairs is " +
        std::to_string(static_cast<long long>(n) * k) + ", more than the " + std::to_string(kMaxSpectraWork) +
        " the spectra solver takes (its memory grows as their product, its time faster; beyond it "
        "minutes and gigabytes): resample to fewer vertices (vertices) or ask for fewer eigenpairs (eigenpairs)");
  const Eigen::Index k_max = options.solver == EigenSolverKind::Spectra ? n - 1 : n;
  if (k < 1 || k > k_max)
    throw InvalidInput("spectrum: k = " + std::to_string(k) + " is out of range: a mesh of " + std::to_string(n) +
                       " vertices allows 1 to " + std::to_string(k_max) + " eigenpairs with the " +
                       to_string(options.solver) + " solver");
}

/// The symmetric form A = M^−1/2 W M^−1/2 (same eigenvalues, ψ = M^1/2 φ),
/// made exactly symmetric and compressed.
Eigen::SparseMatrix<double> symmetric_form(const Laplacian& laplacian, const Eigen::VectorXd& m_inv_sqrt) {
  Eigen::SparseMatrix<double> A = m_inv_sqrt.asDiagonal() * laplacian.W * m_inv_sqrt.asDiagonal();
  A = 0.5 * (A + Eigen::SparseMatrix<double>(A.transpose()));  // exact symmetry
  A.makeCompressed();
  return A;
}

/// The k smallest eigenpairs of A, ascending, by a dense decomposition.
/// Throws SolverError if it does not converge.
Spectrum dense_eigenpairs(const Eigen::SparseMatrix<double>& A, int k) {
  Spectrum result;
  const Eigen::MatrixXd dense = Eigen::MatrixXd(A);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(dense);
  if (solver.info() != Eigen::Success) throw SolverError("spectrum: dense eigensolver did not converge");
  result.values = solver.eigenvalues().head(k);
  result.vectors = solver.eigenvectors().leftCols(k);
  return result;
}

/// One shift-invert Lanczos solve for k eigenpairs of A with shift sigma and
/// the given unit (see ShiftInvertPower). Returns Spectra's status; on
/// success, result holds the eigenvectors ψ and their Rayleigh quotients ψᵀAψ.
Spectra::CompInfo lanczos_pass(const Eigen::SparseMatrix<double>& A, int k, Eigen::Index ncv, double sigma, double unit,
                               const SpectrumOptions& options, Spectrum& result) {
  constexpr int kPower = 4;
  ShiftInvertPower op(A, sigma, unit, kPower);
  Spectra::SymEigsSolver<ShiftInvertPower> solver(op, k, ncv);
  solver.init();
  // Largest magnitude: an even power keeps every value positive, and
  // nearest σ stays the rule (a negative eigenvalue close to zero is
  // found, then refused by check_result).
  solver.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.tolerance,
                 Spectra::SortRule::LargestMagn);
  const Spectra::CompInfo info = solver.info();
  if (info != Spectra::CompInfo::Successful) return info;
  result.vectors = solver.eigenvectors();
  if (result.vectors.cols() != k) throw SolverError("spectrum: Spectra returned too few eigenpairs");
  // Rayleigh quotients ψᵀAψ (ψ orthonormal): accurate to the square of
  // the vector error, and independent of the power and the shift.
  // One column at a time: no second #V × k matrix to allocate.
  result.values.resize(k);
  Eigen::VectorXd Av(A.rows());
  for (Eigen::Index j = 0; j < k; ++j) {
    Av.noalias() = A * result.vectors.col(j);
    result.values[j] = result.vectors.col(j).dot(Av);
  }
  return info;
}

/// How far the mean of A's diagonal may lie above its median before
/// weyl_unit() takes the median: a few vertices of almost no area (the
/// polar rings of a sliver sphere) then dominate the mean. On the 262 SHREC
/// 2007 and TOSCA dev meshes (idt operator) the ratio is at most 177 as given
/// and 315 resampled to 2000 vertices (both SHREC 353, a mech part, whose
/// Lanczos then takes 26 restarts instead of the usual 1 or 2; the median of
/// the ratios is 1.06 and 1.18); on a sphere whose polar rings lie 1e-4 rad from
/// the poles, 4·10⁵.
constexpr double kMaxMeanToMedianDiagonal = 1000.0;

/// The scale of λ_k, from Weyl's law (λ_k grows linearly in k on a
/// surface): the mean diagonal of A, a λ_max-like scale, times k / n. It
/// sets the shift and normalizes the operator; it need not be accurate, but
/// one far too large leaves the wanted eigenvalues bunched together under
/// the operator, and Lanczos restarting for minutes (a sliver sphere of
/// 2102 vertices: over 1000 restarts instead of 1). Where the mean is more
/// than kMaxMeanToMedianDiagonal times the median, the median stands in
/// for it; elsewhere (every mesh measured) the mean is kept, so the
/// eigenpairs stay the same bits.
double weyl_unit(const Eigen::SparseMatrix<double>& A, int k) {
  const Eigen::Index n = A.rows();
  // The mean as an expression, as it always was: summed in the same order.
  double scale = A.diagonal().cwiseAbs().mean();
  const Eigen::VectorXd diagonal = A.diagonal().cwiseAbs();
  std::vector<double> sorted(diagonal.data(), diagonal.data() + n);
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  const double median = sorted[static_cast<std::size_t>(n / 2)];
  if (median > 0.0 && scale > kMaxMeanToMedianDiagonal * median) scale = median;
  return std::max(scale * static_cast<double>(k) / static_cast<double>(n), 1e-300);
}

/// The k smallest eigenpairs of A by shift-invert Lanczos, in Spectra's
/// order (see sort_ascending). Throws InvalidInput for bad options,
/// SolverError if the factorization or the iteration fails.
Spectrum shift_invert_eigenpairs(const Eigen::SparseMatrix<double>& A, const SpectrumOptions& options) {
  const Eigen::Index n = A.rows();
  const int k = options.k;
  if (options.tolerance <= 0.0 || options.max_iterations < 1)
    throw InvalidInput("spectrum: tolerance must be > 0 and max_iterations >= 1");
  // 1.5 k: with the 4th power (lanczos_pass), the first Lanczos pass of 1.5 k–1.6 k
  // steps already converges on 2000-vertex meshes for k = 50 to 300
  // (BENCHMARKS.md); if it does not, Spectra restarts, which costs 10–25%.
  Eigen::Index ncv = options.ncv > 0 ? options.ncv : std::max<Eigen::Index>(k + k / 2, k + 32);
  ncv = std::min(ncv, n);
  if (ncv <= k) throw InvalidInput("spectrum: ncv = " + std::to_string(ncv) + " must exceed k = " + std::to_string(k));
  double unit = weyl_unit(A, k);
  Spectrum result;
  Spectra::CompInfo info = Spectra::CompInfo::NotComputed;
  // A second pass only if the estimate was far too small (see
  // ShiftInvertPower: the wanted values would approach Spectra's floor).
  for (int pass = 0; pass < 2; ++pass) {
    // A shift below zero, a twentieth of the λ_k scale: A − σI stays
    // positive definite, the wanted (smallest) eigenvalues are the largest
    // of the operator, and the operator's range (λ_k − σ)ᵖ / (0 − σ)ᵖ stays
    // moderate (10⁵ to 10⁷ on the meshes measured) however small λ_1 is.
    const double sigma = -0.05 * unit;
    info = lanczos_pass(A, k, ncv, sigma, unit, options, result);
    if (info != Spectra::CompInfo::Successful) break;
    const double top = (result.values.array() - sigma).abs().maxCoeff();
    if (pass == 0 && top > 20.0 * unit && std::isfinite(top)) {
      unit = top;
      continue;
    }
    break;
  }
  if (info != Spectra::CompInfo::Successful)
    throw SolverError("spectrum: Spectra did not converge to " + std::to_string(k) + " eigenpairs within " +
                      std::to_string(options.max_iterations) + " restarts (ncv = " + std::to_string(ncv) + ")");
  return result;
}

/// Puts the eigenpairs in ascending order of eigenvalue (stable on ties, so
/// deterministic).
void sort_ascending(Spectrum& result) {
  const auto k = result.values.size();
  // Spectra's order (decreasing operator value) is already ascending unless
  // an eigenvalue lies below σ, so the copy is usually skipped.
  if (std::is_sorted(result.values.data(), result.values.data() + k)) return;
  std::vector<Eigen::Index> order(static_cast<std::size_t>(k));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return result.values[a] < result.values[b]; });
  Spectrum sorted;
  sorted.values.resize(k);
  sorted.vectors.resize(result.vectors.rows(), k);
  for (Eigen::Index j = 0; j < k; ++j) {
    sorted.values[j] = result.values[order[static_cast<std::size_t>(j)]];
    sorted.vectors.col(j) = result.vectors.col(order[static_cast<std::size_t>(j)]);
  }
  result = std::move(sorted);
}

}  // namespace

Spectrum spectrum(const Laplacian& laplacian, const SpectrumOptions& options) {
  validate(laplacian, options);
  const Eigen::VectorXd m_inv_sqrt = laplacian.M.cwiseSqrt().cwiseInverse();
  const Eigen::SparseMatrix<double> A = symmetric_form(laplacian, m_inv_sqrt);
  Spectrum result;
  if (options.solver == EigenSolverKind::Dense) {
    result = dense_eigenpairs(A, options.k);
  } else {
    result = shift_invert_eigenpairs(A, options);
    sort_ascending(result);
  }
  result.vectors = m_inv_sqrt.asDiagonal() * result.vectors;
  fix_signs(result.vectors);
  check_result(result, laplacian.kind, (A.diagonal().array().abs()).mean());
  return result;
}

}  // namespace isc
