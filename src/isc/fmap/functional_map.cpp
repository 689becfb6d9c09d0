#include "isc/fmap/functional_map.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <cmath>
#include <string>
#include <vector>

#include "isc/core/cancel.h"
#include "isc/core/exceptions.h"

namespace isc {

namespace {

/// H += w (normal matrix of ‖P C − C Q‖²) over vec(C), column-major:
/// I⊗PᵀP + QQᵀ⊗I − Qᵀ⊗Pᵀ − Q⊗P.
void add_sylvester(Eigen::MatrixXd& H, const Eigen::MatrixXd& P, const Eigen::MatrixXd& Q, double w) {
  const Eigen::Index k = P.rows();
  const Eigen::MatrixXd PtP = P.transpose() * P, QQt = Q * Q.transpose();
  for (Eigen::Index j = 0; j < k; ++j)
    for (Eigen::Index jj = 0; jj < k; ++jj) {
      auto block = H.block(j * k, jj * k, k, k);
      // Q⊗P + its transpose Qᵀ⊗Pᵀ: block (j, jj) is Q(j, jj) P + Q(jj, j) Pᵀ.
      block.noalias() -= w * (Q(j, jj) * P + Q(jj, j) * P.transpose());
      if (j == jj) block.noalias() += w * PtP;
      block.diagonal().array() += w * QQt(j, jj);
    }
}

}  // namespace

Eigen::MatrixXd functional_map(const SpectralShape& a, const SpectralShape& b, const Eigen::MatrixXd& probes_a,
                               const Eigen::MatrixXd& probes_b, const FunctionalMapOptions& options) {
  const int k = options.basis;
  if (k < 2 || k > a.basis.cols() || k > b.basis.cols())
    throw InvalidInput("functional map: basis size " + std::to_string(k) + " out of range (the shapes have " +
                       std::to_string(a.basis.cols()) + " and " + std::to_string(b.basis.cols()) + " basis functions)");
  if (probes_a.rows() != a.basis.rows() || probes_b.rows() != b.basis.rows() || probes_a.cols() != probes_b.cols() ||
      probes_a.cols() == 0)
    throw InvalidInput("functional map: probe functions do not fit the shapes (" + std::to_string(probes_a.rows()) +
                       " by " + std::to_string(probes_a.cols()) + " and " + std::to_string(probes_b.rows()) + " by " +
                       std::to_string(probes_b.cols()) + ")");
  const Eigen::Index n = static_cast<Eigen::Index>(k) * k;
  const auto phi_a = a.basis.leftCols(k), phi_b = b.basis.leftCols(k);
  const Eigen::MatrixXd Fa = phi_a.transpose() * a.mass.asDiagonal() * probes_a;
  const Eigen::MatrixXd Fb = phi_b.transpose() * b.mass.asDiagonal() * probes_b;

  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  // Probes: ‖C Fb − Fa‖² → (Fb Fbᵀ ⊗ I) vec C = vec(Fa Fbᵀ).
  const Eigen::MatrixXd FbFbt = Fb * Fb.transpose(), FaFbt = Fa * Fb.transpose();
  for (Eigen::Index j = 0; j < k; ++j)
    for (Eigen::Index jj = 0; jj < k; ++jj)
      H.block(j * k, jj * k, k, k).diagonal().array() += options.descriptor_weight * FbFbt(j, jj);
  rhs += options.descriptor_weight * Eigen::Map<const Eigen::VectorXd>(FaFbt.data(), n);

  // Laplacian commutativity, normalized as the BCICP authors do.
  Eigen::MatrixXd delta(k, k);
  for (Eigen::Index j = 0; j < k; ++j)
    for (Eigen::Index i = 0; i < k; ++i) delta(i, j) = std::pow(a.values[i] - b.values[j], 2);
  const double delta_norm = delta.squaredNorm();
  if (delta_norm > 0.0) delta /= delta_norm;
  for (Eigen::Index j = 0; j < k; ++j)
    for (Eigen::Index i = 0; i < k; ++i) H(i + j * k, i + j * k) += options.laplacian_weight * delta(i, j);

  // The operator terms, per probe.
  std::vector<Eigen::MatrixXd> Xa, Xb, Oa, Ob;
  double multiplication_size = 0.0, orientation_size = 0.0;
  for (Eigen::Index p = 0; p < probes_a.cols(); ++p) {
    check_cancelled();
    Xa.push_back(multiplication_operator(a, probes_a.col(p), k));
    Xb.push_back(multiplication_operator(b, probes_b.col(p), k));
    multiplication_size += Xa.back().squaredNorm() + Xb.back().squaredNorm();
    if (options.orientation_weight != 0.0) {
      Oa.push_back(orientation_operator(a, probes_a.col(p), k));
      Ob.push_back(orientation_operator(b, probes_b.col(p), k));
      orientation_size += Oa.back().squaredNorm() + Ob.back().squaredNorm();
    }
  }
  for (std::size_t p = 0; p < Xa.size(); ++p) add_sylvester(H, Xa[p], Xb[p], options.multiplication_weight);
  if (!Oa.empty() && orientation_size > 0.0) {
    const double alpha = multiplication_size / orientation_size;
    for (std::size_t p = 0; p < Oa.size(); ++p) add_sylvester(H, Oa[p], Ob[p], options.orientation_weight * alpha);
  }

  // Fix the first column: the constant on B maps to the constant on A
  // (both bases start with it; its sign is the product of theirs).
  Eigen::VectorXd fixed = Eigen::VectorXd::Zero(k);
  fixed[0] = (phi_a(0, 0) * phi_b(0, 0) < 0.0 ? -1.0 : 1.0) * std::sqrt(b.mass.sum() / a.mass.sum());
  const Eigen::Index m = n - k;
  Eigen::MatrixXd Hff = H.bottomRightCorner(m, m);
  const Eigen::VectorXd r = rhs.tail(m) - H.bottomLeftCorner(m, k) * fixed;
  // The energy can be flat in some directions (two identical shapes: a
  // probe-blind eigenfunction pair with equal eigenvalues), which leaves
  // the system semi-definite; a ridge of 1e-9 of its mean diagonal makes
  // it definite and picks the smallest such C, shifting nothing else
  // measurably.
  Hff.diagonal().array() += 1e-9 * Hff.diagonal().mean();
  const Eigen::LLT<Eigen::MatrixXd> solver(Hff);
  if (solver.info() != Eigen::Success) throw SolverError("functional map: the normal equations cannot be factored");
  const Eigen::VectorXd x = solver.solve(r);
  if (!x.allFinite()) throw SolverError("functional map: the solution is not finite");
  Eigen::MatrixXd C(k, k);
  C.col(0) = fixed;
  C.rightCols(k - 1) = Eigen::Map<const Eigen::MatrixXd>(x.data(), k, k - 1);
  if (options.orthogonal) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
    C = svd.matrixU() * svd.matrixV().transpose();
  }
  return C;
}

}  // namespace isc
