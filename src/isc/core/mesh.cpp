#include "isc/core/mesh.h"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "isc/core/exceptions.h"

namespace isc {

double surface_area(const TriMesh& mesh) {
  double area = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d p = mesh.V.row(mesh.F(f, 0)), q = mesh.V.row(mesh.F(f, 1)), r = mesh.V.row(mesh.F(f, 2));
    area += 0.5 * (q - p).cross(r - p).norm();
  }
  return area;
}

void require_pipeline_mesh(const TriMesh& mesh, const std::string& stage, UnusedVertices unused) {
  const std::string prefix = stage + ": ";
  if (mesh.F.rows() == 0) throw InvalidInput(prefix + "the mesh has no faces");

  const Eigen::Index n = mesh.V.rows();
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(f, c);
      if (v < 0 || v >= n)
        throw InvalidInput(prefix + "face " + std::to_string(f) + " has index " + std::to_string(v) +
                           " out of range (" + std::to_string(n) + " vertices)");
      used[static_cast<std::size_t>(v)] = 1;
    }

  std::size_t nonfinite = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (!mesh.V.row(i).allFinite()) ++nonfinite;
  if (nonfinite > 0)
    throw InvalidInput(prefix + "the mesh has " + std::to_string(nonfinite) +
                       (nonfinite == 1 ? " vertex" : " vertices") + " with NaN or infinite coordinates");

  if (unused == UnusedVertices::Allow) return;
  Eigen::Index first = -1;
  std::size_t count = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (!used[static_cast<std::size_t>(i)] && count++ == 0) first = i;
  if (count == 1)
    throw InvalidInput(prefix + "vertex " + std::to_string(first) + " is used by no face (see repair_mesh)");
  if (count > 1)
    throw InvalidInput(prefix + "vertex " + std::to_string(first) + " and " + std::to_string(count - 1) +
                       (count == 2 ? " other vertex" : " other vertices") + " are used by no face (see repair_mesh)");
}

Eigen::RowVector3d working_origin(const Vertices& points) {
  if (points.rows() == 0) return Eigen::RowVector3d::Zero();
  const Eigen::RowVector3d lo = points.colwise().minCoeff(), hi = points.colwise().maxCoeff();
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 0.0) || !std::isfinite(extent)) return Eigen::RowVector3d::Zero();
  int exponent = 0;
  std::frexp(extent, &exponent);  // extent < 2^exponent
  const double grid = std::ldexp(1.0, exponent + 4);
  Eigen::RowVector3d origin;
  for (int a = 0; a < 3; ++a) origin[a] = grid * std::round((0.5 * lo[a] + 0.5 * hi[a]) / grid);
  return origin;
}

}  // namespace isc
