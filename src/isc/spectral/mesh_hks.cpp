#include "isc/spectral/mesh_hks.h"

#include <algorithm>
#include <string>

#include "isc/core/exceptions.h"

namespace isc {

void MeshSpectrumOptions::validate() const {
  if (!auto_eigenpairs && (spectrum.k < 1 || spectrum.k > kMaxEigenpairs))
    throw InvalidInput("eigenpairs " + std::to_string(spectrum.k) + " is not in [1, " + std::to_string(kMaxEigenpairs) +
                       "]");
}

Spectrum mesh_spectrum(const TriMesh& mesh, const MeshSpectrumOptions& options) {
  return spectrum(laplacian(mesh, options.laplacian), options.spectrum);
}

MeshHks mesh_hks(const TriMesh& mesh, const MeshSpectrumOptions& options, const HksOptions& hks) {
  MeshHks result;
  if (options.auto_eigenpairs) {
    if (hks.preset == HksPreset::Log)
      throw InvalidInput(
          "hks: an automatic k needs times that do not depend on the spectrum (seed or a list), not log");
    const std::vector<double> given = hks_times(Spectrum{}, hks);
    const double t_min = *std::min_element(given.begin(), given.end());
    result.spectrum = spectrum_for_hks(laplacian(mesh, options.laplacian), t_min, options.spectrum);
  } else {
    result.spectrum = mesh_spectrum(mesh, options);
  }
  result.times = hks_times(result.spectrum, hks);
  result.signature = heat_kernel_signature(result.spectrum, hks);
  return result;
}

}  // namespace isc
