// Benchmark: the low spectrum of a resampled real mesh, isc's Spectra solve
// against variants of its settings and the dense full decomposition, on the
// same matrices in one run. Exports the matrices (Matrix Market) so that
// bench/scipy_eigsh.py can time SciPy's ARPACK on exactly the same problem.
//
//   spectrum_bench MESH [--vertices 2000] [-k 300] [--laplacian cotan]
//                  [--repeat 5] [--export DIR] [--no-dense] [--default-only]

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <vector>

#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"
#include "isc/mesh/resample.h"
#include "isc/spectral/hks.h"
#include "isc/spectral/laplacian.h"
#include "isc/spectral/spectrum.h"

namespace {

double median_seconds(int repeat, const std::function<void()>& f) {
  std::vector<double> t;
  for (int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

void write_mtx(const std::string& path, const Eigen::SparseMatrix<double>& A) {
  std::ofstream out(path);
  out << "%%MatrixMarket matrix coordinate real general\n"
      << A.rows() << ' ' << A.cols() << ' ' << A.nonZeros() << '\n';
  out.precision(17);
  for (Eigen::Index k = 0; k < A.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
      out << it.row() + 1 << ' ' << it.col() + 1 << ' ' << it.value() << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Spectrum benchmark"};
  std::string path, export_dir, kind = "cotan";
  std::size_t vertices = 2000;
  int k = 300, repeat = 5;
  bool no_dense = false, default_only = false;
  app.add_option("mesh", path)->required();
  app.add_option("--vertices", vertices);
  app.add_option("-k", k);
  app.add_option("--laplacian", kind);
  app.add_option("--repeat", repeat);
  app.add_option("--export", export_dir);
  app.add_flag("--no-dense", no_dense);
  app.add_flag("--default-only", default_only, "time only isc's default settings (for interleaved runs against SciPy)");
  CLI11_PARSE(app, argc, argv);

  try {
    const isc::TriMesh mesh = isc::resample(isc::repair_mesh(isc::read_mesh(path)).mesh, {vertices});
    const isc::Laplacian L = isc::laplacian(mesh, isc::from_string<isc::LaplacianKind>(kind));
    std::printf("mesh %s: %ld vertices, %s Laplacian, k = %d, median of %d runs\n", path.c_str(),
                static_cast<long>(mesh.V.rows()), kind.c_str(), k, repeat);
    if (!export_dir.empty()) {
      write_mtx(export_dir + "/W.mtx", L.W);
      Eigen::SparseMatrix<double> M(L.M.size(), L.M.size());
      for (Eigen::Index i = 0; i < L.M.size(); ++i) M.insert(i, i) = L.M[i];
      write_mtx(export_dir + "/M.mtx", M);
    }

    isc::SpectrumOptions base;
    base.k = k;
    isc::Spectrum reference;
    struct Variant {
      const char* name;
      int ncv;
      double tol;
    };
    const Variant variants[] = {
        {"isc default (ncv 1.5k, tol 1e-10)", 0, 1e-10},
        {"ncv = 1.3 k", k + 3 * k / 10, 1e-10},
        {"ncv = 1.7 k", k + 7 * k / 10, 1e-10},
        {"ncv = 2 k + 1", 2 * k + 1, 1e-10},
        {"tol 1e-8", 0, 1e-8},
    };
    std::printf("%-36s %10s %14s\n", "solver", "median s", "max |dλ|/λmax");
    if (!no_dense) {
      isc::SpectrumOptions dense = base;
      dense.solver = isc::EigenSolverKind::Dense;
      const double t = median_seconds(std::min(repeat, 3), [&] { reference = isc::spectrum(L, dense); });
      std::printf("%-36s %10.3f %14s\n", "dense (Eigen SelfAdjointEigenSolver)", t, "reference");
    }
    for (const auto& v : variants) {
      if (default_only && &v != &variants[0]) break;
      isc::SpectrumOptions o = base;
      o.ncv = std::min<int>(v.ncv, static_cast<int>(mesh.V.rows()));
      o.tolerance = v.tol;
      isc::Spectrum s;
      const double t = median_seconds(repeat, [&] { s = isc::spectrum(L, o); });
      double err = 0.0;
      if (reference.values.size() == s.values.size())
        err = (s.values - reference.values).cwiseAbs().maxCoeff() / reference.values.maxCoeff();
      std::printf("%-36s %10.3f %14.2e\n", v.name, t, err);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spectrum_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
