// libFuzzer target for one mesh reader: the file's bytes go straight to the
// in-memory reader (what read_mesh does after reading the file), then to
// check_mesh, which every subcommand runs first. The reader's IoError is a
// proper refusal. Anything else is a bug: a mesh returned with a face index
// that names no vertex, an exception from check_mesh on a mesh the reader
// accepted, a crash, a sanitizer report, a hang or an allocation beyond
// -rss_limit_mb. ISC_FUZZ_FORMAT picks the reader (0 OFF, 1 PLY,
// 2 OBJ, 3 STL), so each format gets its own binary and seed corpus.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "isc/core/exceptions.h"
#include "isc/io/detail/mesh_io_detail.h"
#include "isc/mesh/mesh_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace d = isc::mesh_io_detail;
  if (size == 0) return 0;  // read_mesh refuses an empty file before any reader runs
  const std::string path = "fuzz";
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  isc::TriMesh mesh;
  try {
#if ISC_FUZZ_FORMAT == 0
    mesh = d::read_off(path, bytes);
#elif ISC_FUZZ_FORMAT == 1
    mesh = d::read_ply(path, bytes);
#elif ISC_FUZZ_FORMAT == 2
    mesh = d::read_obj(path, bytes);
#else
    mesh = d::read_stl(path, bytes);
#endif
  } catch (const isc::IoError&) {
    return 0;
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (Eigen::Index c = 0; c < mesh.F.cols(); ++c)
      if (mesh.F(f, c) < 0 || mesh.F(f, c) >= mesh.V.rows()) {
        std::fprintf(stderr, "reader returned face %ld with index %d of %ld vertices\n", static_cast<long>(f),
                     static_cast<int>(mesh.F(f, c)), static_cast<long>(mesh.V.rows()));
        std::abort();
      }
  isc::check_mesh(mesh);  // a report on any such mesh; an exception escapes as a bug
  return 0;
}
