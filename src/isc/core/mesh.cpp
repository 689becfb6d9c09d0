#include "isc/core/mesh.h"

#include <Eigen/Geometry>

namespace isc {

double surface_area(const TriMesh& mesh) {
  double area = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d p = mesh.V.row(mesh.F(f, 0)), q = mesh.V.row(mesh.F(f, 1)), r = mesh.V.row(mesh.F(f, 2));
    area += 0.5 * (q - p).cross(r - p).norm();
  }
  return area;
}

}  // namespace isc
