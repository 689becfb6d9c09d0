#include "isc/spectrum.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "isc/exceptions.h"

namespace isc {

std::string to_string(EigenSolverKind kind) {
  return kind == EigenSolverKind::Spectra ? "spectra" : "dense";
}

EigenSolverKind eigen_solver_from_string(const std::string& name) {
  if (name == "spectra") return EigenSolverKind::Spectra;
  if (name == "dense") return EigenSolverKind::Dense;
  throw InvalidInput("unknown eigensolver '" + name + "' (expected spectra or dense)");
}

namespace {

/// y = (A − σI)⁻¹ x for a symmetric positive semi-definite sparse A and
/// σ < 0, by a sparse Cholesky (LDLᵀ) factorization reused for every product.
/// Spectra's own SparseSymShiftSolve uses a general LU, which is slower for
/// this symmetric positive definite system.
class ShiftInvertCholesky {
 public:
  using Scalar = double;
  explicit ShiftInvertCholesky(const Eigen::SparseMatrix<double>& A) : A_(A) {}

  Eigen::Index rows() const { return A_.rows(); }
  Eigen::Index cols() const { return A_.cols(); }

  void set_shift(const double& sigma) {
    Eigen::SparseMatrix<double> I(A_.rows(), A_.cols());
    I.setIdentity();
    const Eigen::SparseMatrix<double> shifted = A_ - sigma * I;
    solver_.compute(shifted);
    if (solver_.info() != Eigen::Success)
      throw SolverError("spectrum: sparse Cholesky factorization of the shifted operator failed");
  }

  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, A_.rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, A_.rows());
    y.noalias() = solver_.solve(x);
  }

 private:
  const Eigen::SparseMatrix<double>& A_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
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

void check_result(const Spectrum& s, LaplacianKind kind) {
  if (!s.values.allFinite() || !s.vectors.allFinite())
    throw SolverError("spectrum: solver returned NaN or infinite values");
  const double top = std::max(std::abs(s.values.maxCoeff()), 1e-300);
  const double low = s.values.minCoeff();
  if (low < -1e-8 * top) {
    std::ostringstream msg;
    msg << "spectrum: the " << to_string(kind) << " operator has a negative eigenvalue (" << low
        << ") on this mesh: it is not positive semi-definite here"
        << (kind == LaplacianKind::Cotan ? "; use the intrinsic Delaunay Laplacian ('idt')" : "");
    throw SolverError(msg.str());
  }
}

}  // namespace

Spectrum spectrum(const Laplacian& laplacian, const SpectrumOptions& options) {
  const Eigen::Index n = laplacian.W.rows();
  const int k = options.k;
  if (n == 0 || laplacian.W.cols() != n || laplacian.M.size() != n)
    throw InvalidInput("spectrum: operator and mass sizes do not match");
  if ((laplacian.M.array() <= 0.0).any() || !laplacian.M.allFinite())
    throw InvalidInput("spectrum: mass matrix has a non-positive or non-finite entry");
  const Eigen::Index k_max = options.solver == EigenSolverKind::Spectra ? n - 1 : n;
  if (k < 1 || k > k_max)
    throw InvalidInput("spectrum: k = " + std::to_string(k) + " is out of range: a mesh of " +
                       std::to_string(n) + " vertices allows 1 to " + std::to_string(k_max) +
                       " eigenpairs with the " + to_string(options.solver) + " solver");

  // Symmetric form A = M^−1/2 W M^−1/2: same eigenvalues, ψ = M^1/2 φ.
  const Eigen::VectorXd m_inv_sqrt = laplacian.M.cwiseSqrt().cwiseInverse();
  Eigen::SparseMatrix<double> A = m_inv_sqrt.asDiagonal() * laplacian.W * m_inv_sqrt.asDiagonal();
  A = 0.5 * (A + Eigen::SparseMatrix<double>(A.transpose()));  // exact symmetry
  A.makeCompressed();

  Spectrum result;
  if (options.solver == EigenSolverKind::Dense) {
    const Eigen::MatrixXd dense = Eigen::MatrixXd(A);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(dense);
    if (solver.info() != Eigen::Success) throw SolverError("spectrum: dense eigensolver did not converge");
    result.values = solver.eigenvalues().head(k);
    result.vectors = solver.eigenvectors().leftCols(k);
  } else {
    if (options.tolerance <= 0.0 || options.max_iterations < 1)
      throw InvalidInput("spectrum: tolerance must be > 0 and max_iterations >= 1");
    // 1.5 k measured fastest on 2000-vertex meshes with k = 300 (BENCHMARKS.md):
    // fewer restarts than k + 100, less orthogonalization than 2 k + 1.
    Eigen::Index ncv = options.ncv > 0 ? options.ncv : std::max<Eigen::Index>(k + k / 2, k + 32);
    ncv = std::min(ncv, n);
    if (ncv <= k)
      throw InvalidInput("spectrum: ncv = " + std::to_string(ncv) + " must exceed k = " + std::to_string(k));
    // A small shift below zero makes A − σI positive definite while keeping
    // the wanted (smallest) eigenvalues the largest of (A − σI)⁻¹.
    const double scale = A.diagonal().cwiseAbs().mean();
    const double sigma = -1e-6 * std::max(scale, 1e-300);
    ShiftInvertCholesky op(A);
    Spectra::SymEigsShiftSolver<ShiftInvertCholesky> solver(op, k, ncv, sigma);
    solver.init();
    solver.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.tolerance,
                   Spectra::SortRule::SmallestAlge);
    if (solver.info() != Spectra::CompInfo::Successful)
      throw SolverError("spectrum: Spectra did not converge to " + std::to_string(k) + " eigenpairs within " +
                        std::to_string(options.max_iterations) + " restarts (ncv = " + std::to_string(ncv) +
                        ")");
    result.values = solver.eigenvalues();
    result.vectors = solver.eigenvectors();
    if (result.values.size() != k) throw SolverError("spectrum: Spectra returned too few eigenpairs");
  }
  result.vectors = m_inv_sqrt.asDiagonal() * result.vectors;
  fix_signs(result.vectors);
  check_result(result, laplacian.kind);
  return result;
}

}  // namespace isc
