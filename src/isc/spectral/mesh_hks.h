#pragma once
// The spectral pipeline on one mesh: its Laplace–Beltrami operator
// (laplacian.h), the low spectrum (spectrum.h) and the heat kernel
// signature (hks.h), in one call each.

#include <Eigen/Core>
#include <vector>

#include "isc/core/mesh.h"
#include "isc/spectral/hks.h"
#include "isc/spectral/laplacian.h"
#include "isc/spectral/spectrum.h"

namespace isc {

struct MeshSpectrumOptions {
  LaplacianKind laplacian = LaplacianKind::IntrinsicCotan;
  SpectrumOptions spectrum;  ///< k eigenpairs, the solver and its settings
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
/// `auto_k` the spectrum is cut at the smallest k whose truncation error at
/// the shortest time is below 1e-6 (spectrum_for_hks; options.spectrum.k is
/// ignored), which needs times that do not depend on the spectrum: throws
/// InvalidInput for the log preset then. Throws what the stages throw.
MeshHks mesh_hks(const TriMesh& mesh, const MeshSpectrumOptions& options, const HksOptions& hks, bool auto_k = false);

}  // namespace isc
