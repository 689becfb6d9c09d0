#pragma once
// The report's geodesic polar chart around a sample vertex ("modified inward
// shooting"): R radial rings by geodesic distance from the centre, each cut
// into A angular bins by landmarks on the rings' borders.
//
// Construction, for a centre c with geodesic distance field d and radii
// r_1 < … < r_R (mesh units):
//   1. Ring i holds the vertices with r_{i−1} < d ≤ r_i (r_0 = −∞, so the
//      innermost ring is a disc); the chart is d ≤ r_R. The border of ring i
//      is the set of vertices with d ≤ r_i that have a neighbour with d > r_i.
//   2. On the outermost border, landmark N is the vertex with the largest
//      key (the field function; ties: smaller d, then lower index). Further
//      landmarks are chosen farthest-first: each is the border vertex
//      farthest from those already chosen (for A = 4: S, then E and W).
//      Distances between chart vertices are geodesic distances inside the
//      chart, by first-order fast marching on the triangles (Kimmel &
//      Sethian 1998), which has no grid bias, unlike shortest edge paths.
//   3. The landmarks are put in cyclic order by their angle around c in the
//      tangent plane at c (normal: area-weighted vertex normal), starting at
//      N: for A = 4 that is N, E, S, W. (|DFT| over the bins, see
//      descriptor.h, makes the result independent of where the cycle starts
//      and of its direction.)
//   4. Each inner ring's landmark a is its border vertex nearest to the
//      outer ring's landmark a.
//   5. Every vertex of ring i belongs to the bin of its nearest landmark of
//      ring i (fast marching from all of them at once, inside the chart).
// A bin that receives no vertex takes the field value at its landmark, so
// bins are never empty and never NaN.

#include <Eigen/Core>
#include <vector>

#include "isc/core/mesh.h"

namespace isc {

struct PolarChart {
  int center = -1;
  int rings = 0;         ///< R
  int angular_bins = 0;  ///< A
  /// R·A landmark vertices, index ring·A + a (ring 0 innermost; a in cyclic
  /// order starting at N). A ring whose border has fewer than A vertices
  /// repeats landmarks.
  std::vector<int> landmarks;
  /// #V: the bin ring·A + a of each vertex, or −1 for vertices outside the
  /// chart (or not reachable inside it).
  std::vector<int> bin;

  /// Mean of each field over each bin: (R·A) by T for #V by T fields. An
  /// empty bin takes the field value at its landmark.
  Eigen::MatrixXd bin_means(const Eigen::MatrixXd& fields) const;
};

/// Builds polar charts on one mesh; the edge graph and vertex normals are
/// computed once. chart() is const and safe to call from several threads.
class PolarChartBuilder {
 public:
  /// Requires a mesh require_pipeline_mesh() accepts (faces, indices in
  /// range, finite coordinates, no unused vertex); throws InvalidInput
  /// ("polar chart: ...") otherwise.
  explicit PolarChartBuilder(const TriMesh& mesh);

  /// The chart around `center`. distance: #V geodesic distances from the
  /// centre; key: #V values that pick landmark N (the field function);
  /// radii: R increasing outer radii in mesh units; angular_bins: A ≥ 1.
  /// Throws InvalidInput for sizes that do not match, radii that are not
  /// positive and increasing, and a chart that covers the whole shape (no
  /// vertex farther than r_R: the radii are larger than the shape).
  PolarChart chart(int center, const Eigen::VectorXd& distance, const Eigen::VectorXd& key,
                   const std::vector<double>& radii, int angular_bins) const;

 private:
  Vertices V_;
  std::vector<int> offsets_;     // CSR adjacency: neighbours of v are
  std::vector<int> neighbours_;  //   neighbours_[offsets_[v] .. offsets_[v+1])
  /// One face around a vertex v as the march reads it when v is frozen:
  /// its two other corners (in the face's corner order), the lengths of
  /// their edges, and, for the front through v and the one corner reaching
  /// the other, that corner's place in the triangle laid out on edge v–other
  /// (triangle_update in chart.cpp), worked out once.
  struct FaceAround {
    int target[2];        ///< the other two corners, in corner order
    double to_target[2];  ///< |v − target[i]|
    double between;       ///< |target[0] − target[1]|
    double x[2], y[2];    ///< target[i] laid out with v at 0 and target[1 − i] on the +x axis
  };
  std::vector<int> around_offsets_;  // CSR incidence: the faces around v are
  std::vector<FaceAround> around_;   //   around_[around_offsets_[v] .. around_offsets_[v+1])

  /// The march's per-vertex arrays (chart.cpp), made once per chart and
  /// reset between its marches at the vertices a march reached only.
  struct MarchState;
  /// Fast marching inside the chart `state` was made for, from `sources`:
  /// state.dist[v] the geodesic distance to the nearest source,
  /// state.label[v] that source's index (+inf and −1 where the march did
  /// not reach). Stops once every vertex of `needed` is final (frozen):
  /// values there, and at every vertex frozen before, are those of the full
  /// march; elsewhere they may be tentative or unset.
  void march(MarchState& state, const std::vector<int>& sources, const std::vector<int>& needed) const;
  Eigen::Matrix<double, Eigen::Dynamic, 3> normals_;
};

}  // namespace isc
