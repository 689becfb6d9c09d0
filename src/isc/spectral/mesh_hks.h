#pragma once
// The spectral pipeline on one mesh: its Laplace–Beltrami operator
// (laplacian.h), the low spectrum (spectrum.h) and the heat kernel
// signature (hks.h), in one call each.

#include <Eigen/Core>
#include <vector>

#include "isc/core/mesh.h"
#include "isc/core/parameter.h"
#include "isc/spectral/hks.h"
#include "isc/spectral/laplacian.h"
#include "isc/spectral/spectrum.h"

namespace isc {

struct MeshSpectrumOptions {
  LaplacianKind laplacian = LaplacianKind::IntrinsicCotan;
  SpectrumOptions spectrum;  ///< k eigenpairs, the solver and its settings
  /// mesh_hks only: cut the spectrum at the smallest k whose truncation
  /// error at the shortest time is below 1e-6 (spectrum_for_hks;
  /// spectrum.k is ignored), which needs times that do not depend on the
  /// spectrum.
  bool auto_eigenpairs = false;

  /// Throws InvalidInput for eigenpairs (unless automatic) out of its
  /// table's range.
  void validate() const;
};

/// One parameter of MeshSpectrumOptions (parameter.h).
template <typename T>
using SpectralParameter = Parameter<MeshSpectrumOptions, T>;

/// Calls visit(parameter) for each parameter of MeshSpectrumOptions, in the
/// command line's order. Eigenpairs has the automatic choice (where a
/// front end offers it: hks).
template <typename Visit>
void for_each_spectral_parameter(Visit&& visit) {
  using O = MeshSpectrumOptions;
  visit(SpectralParameter<LaplacianKind>{"laplacian", "laplacian", "Laplace-Beltrami operator", &O::laplacian});
  visit(SpectralParameter<int>{
      "eigenpairs", "eigenpairs", "Number of eigenpairs", nullptr, 1, kMaxEigenpairs, nullptr, "k", false,
      [](O& o) -> int& { return o.spectrum.k; }, &O::auto_eigenpairs,
      "the smallest k whose truncation error exp(-lambda_k t_min) at the shortest time is below 1e-6"});
  visit(SpectralParameter<EigenSolverKind>{"solver", "solver", "Eigensolver", nullptr, 1, 0, nullptr, nullptr, false,
                                           [](O& o) -> EigenSolverKind& { return o.spectrum.solver; }});
}

template <>
struct ParameterTable<MeshSpectrumOptions> {
  template <typename Visit>
  static void for_each(Visit&& visit) {
    for_each_spectral_parameter(visit);
  }
};

/// spectrum(laplacian(mesh, options.laplacian), options.spectrum): the
/// options.spectrum.k smallest eigenpairs of W φ = λ M φ. Throws what those
/// throw.
Spectrum mesh_spectrum(const TriMesh& mesh, const MeshSpectrumOptions& options);

struct MeshHks {
  Spectrum spectrum;          ///< the eigenpairs the signature was made from
  std::vector<double> times;  ///< the diffusion times (hks_times)
  Eigen::MatrixXd signature;  ///< #V by #times, normalized as the preset says (heat_kernel_signature)
};

/// The heat kernel signature of a mesh at the times `hks` gives. With
/// options.auto_eigenpairs the spectrum is cut at the smallest k whose
/// truncation error at the shortest time is below 1e-6 (spectrum_for_hks;
/// options.spectrum.k is ignored), which needs times that do not depend on
/// the spectrum: throws InvalidInput for the log preset then. Throws what
/// the stages throw.
MeshHks mesh_hks(const TriMesh& mesh, const MeshSpectrumOptions& options, const HksOptions& hks);

}  // namespace isc
