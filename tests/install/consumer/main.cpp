// Uses the installed library through its one public header: prints the
// version, then checks a mesh (CGAL inside libisc) and solves the graph
// Laplacian of an octahedron, whose spectrum is exactly 0, 4, 4, 4, 6, 6.
#include <isc/isc.h>

#include <cmath>
#include <cstdio>

int main() {
  isc::TriMesh octahedron;
  octahedron.V.resize(6, 3);
  octahedron.V << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  octahedron.F.resize(8, 3);
  octahedron.F << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  std::printf("isc %s\n", isc::version().c_str());
  try {
    const isc::MeshReport report = isc::check_mesh(octahedron);
    if (report.components != 1 || report.boundary_edges != 0) {
      std::printf("check_mesh: %zu components, %zu boundary edges\n", report.components, report.boundary_edges);
      return 1;
    }
    isc::SpectrumOptions options;
    options.k = 6;
    options.solver = isc::EigenSolverKind::Dense;
    const isc::Spectrum s = isc::spectrum(isc::laplacian(octahedron, isc::LaplacianKind::Graph), options);
    const double expected[] = {0, 4, 4, 4, 6, 6};
    for (int i = 0; i < 6; ++i) {
      std::printf("lambda_%d = %.12f\n", i, s.values[i]);
      if (std::abs(s.values[i] - expected[i]) > 1e-9) return 1;
    }
  } catch (const isc::Error& e) {
    std::printf("isc error: %s\n", e.what());
    return 1;
  }
  std::printf("octahedron spectrum: ok\n");
  return 0;
}
