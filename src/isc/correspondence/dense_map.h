#pragma once
// Dense correspondence by functional maps: each shape resampled (intake),
// its Laplacian basis at unit area and probe functions (fmap/); functional
// maps from the probes with the orientation term at several basis sizes,
// each refined by ZoomOut to a common size, the one that best commutes with
// the Laplacians kept and refined further; the pointwise map carried back
// to every vertex of the input meshes.
//
// Why several sizes: which initial size gives a map free of local flips
// (a front leg matched to a hind leg) varies from pair to pair, and
// measured on the shared TOSCA poses no single size is best for all. A map
// that is an isometry commutes with the Laplacians, so the commutativity
// defect Σ_ij C_ij² (λ_A,i − λ_B,j)² after refinement picks among them
// without any ground truth (docs/RESULTS.md has the figures).

#include <string>
#include <vector>

#include "isc/core/mesh.h"
#include "isc/core/parameter.h"
#include "isc/correspondence/evaluation.h"
#include "isc/fmap/functional_map.h"
#include "isc/fmap/spectral_shape.h"
#include "isc/fmap/zoomout.h"
#include "isc/mesh/intake.h"

namespace isc {

struct DenseMatchOptions {
  SpectralShapeOptions spectral;  ///< basis: 150 eigenpairs (or more, see dense_shape) of the idt Laplacian
  /// The initial maps' settings: 20 WKS probes, the weights (fmap.basis is
  /// replaced by each of `bases`).
  FunctionalMapOptions fmap;
  /// Basis sizes of the initial maps tried, each at least 2 and at most
  /// select_at.
  std::vector<int> bases = {6, 8, 10, 12, 15, 20, 30};
  /// The size every candidate is refined to before they are compared.
  int select_at = 40;
  ZoomOutOptions zoomout;  ///< the kept candidate's refinement: to 120 in steps of 5

  /// Throws InvalidInput naming the first bad parameter: each out of its
  /// table's range (below), no basis sizes, select-at beyond zoomout-to, a
  /// basis size beyond select-at.
  void validate() const;
};

/// The largest basis size any step takes: far beyond the authors' 100–200
/// (every size costs a nearest-neighbour search in that many dimensions).
constexpr int kMaxDenseBasis = 1000;
/// The largest orientation weight (the authors' is 1).
constexpr int kMaxOrientationWeight = 1'000'000;

/// One parameter of DenseMatchOptions (parameter.h): T is int, double or
/// std::vector<int> (the basis sizes, each in the range). Its key is its
/// name in to_string().
template <typename T>
using DenseMatchParameter = Parameter<DenseMatchOptions, T>;

/// Calls visit(parameter) for each parameter of DenseMatchOptions, in the
/// command line's order.
template <typename Visit>
void for_each_dense_match_parameter(Visit&& visit) {
  using O = DenseMatchOptions;
  visit(DenseMatchParameter<std::vector<int>>{
      "basis", "basis",
      "basis sizes of the initial functional maps tried (comma-separated); each is refined to --select-at and the one "
      "that best commutes with the Laplacians is kept",
      &O::bases, 2, kMaxDenseBasis});
  visit(DenseMatchParameter<int>{"select-at", "select-at",
                                 "basis size at which the candidate maps are compared (at least every --basis)",
                                 &O::select_at, 2, kMaxDenseBasis});
  visit(DenseMatchParameter<int>{
      "zoomout-to", "zoomout-to", "basis size ZoomOut refines the map up to (at most the shapes' eigenpairs)", nullptr,
      2, kMaxDenseBasis, nullptr, nullptr, false, [](O& o) -> int& { return o.zoomout.to; }});
  visit(DenseMatchParameter<int>{"zoomout-step", "zoomout-step", "eigenfunctions ZoomOut adds per step", nullptr, 1,
                                 kMaxDenseBasis, nullptr, nullptr, false, [](O& o) -> int& { return o.zoomout.step; }});
  visit(DenseMatchParameter<double>{
      "orientation-weight", "orientation-weight",
      "weight of the orientation-preserving term, relative to the probes' commutativity (0: off; left and right of a "
      "symmetric shape are then told apart by chance)",
      nullptr, 0, kMaxOrientationWeight, nullptr, nullptr, false,
      [](O& o) -> double& { return o.fmap.orientation_weight; }});
}

template <>
struct ParameterTable<DenseMatchOptions> {
  template <typename Visit>
  static void for_each(Visit&& visit) {
    for_each_dense_match_parameter(visit);
  }
};

/// The parameters on one line, "basis=6,8,... select-at=40 probes=wks:20/1
/// zoomout-to=120 zoomout-step=5 orientation-weight=1" (the probes, fixed,
/// after select-at): what reports show.
std::string to_string(const DenseMatchOptions& options);

/// One shape ready for dense matching.
struct DenseShape {
  std::string path;                ///< for messages
  TriMesh input;                   ///< as read: the vertex ids of the output
  TriMesh mesh;                    ///< after intake (repaired, resampled): what is matched
  SpectralShape spectral;          ///< of `mesh`
  Eigen::MatrixXd probes;          ///< probe_functions(spectral)
  std::vector<int> mesh_of_input;  ///< per input vertex, the nearest vertex of `mesh` (Euclidean)
  std::vector<int> input_of_mesh;  ///< per vertex of `mesh`, the nearest input vertex
};

/// The shape of an input mesh and its intake result (the same surface),
/// with as many eigenpairs as the steps use (the largest of
/// options.spectral.eigenpairs, zoomout.to and the probes'), but at most
/// n − 1 on a mesh of n vertices (and its probes at most that many). Throws what spectral_shape() and
/// probe_functions() throw.
DenseShape dense_shape(TriMesh input, TriMesh mesh, const DenseMatchOptions& options = {});

/// Reads `path`, takes it in (intake_mesh, repairs to `notes`) and makes
/// its dense shape. Errors begin with "<path>: ".
DenseShape read_dense_shape(const std::string& path, const IntakeOptions& intake, const DenseMatchOptions& options = {},
                            const RepairNotes& notes = {});

struct DenseMap {
  /// Per input vertex i of A: the input vertex of B it maps to (i's nearest
  /// vertex of A's mesh, mapped, then that vertex's nearest input vertex).
  std::vector<int> target;
  /// Per input vertex of A: the spectral-embedding distance of its mesh
  /// vertex's pair (PointMap::distance; lower: surer).
  std::vector<double> cost;
  PointMap points;       ///< the map between the two resampled meshes
  Eigen::MatrixXd fmap;  ///< the final (ZoomOut) functional map, B to A
  int basis = 0;         ///< the initial basis size kept
  /// Per entry of options.bases, its commutativity defect at select_at.
  std::vector<double> defects;
};

/// Σ_ij C_ij² (λ_A,i − λ_B,j)² of a square map C: 0 for a map that commutes
/// with the Laplacians (an isometry).
double laplacian_defect(const Eigen::MatrixXd& C, const SpectralShape& a, const SpectralShape& b);

/// A's vertices mapped to B's: for each of options.bases a functional_map,
/// refined by zoomout to select_at; the candidate of least
/// laplacian_defect (ties: the earlier) refined by zoomout to
/// options.zoomout.to; carried to the inputs. Sizes beyond the smaller
/// basis of the two shapes (a small mesh) are reduced to it. Threads (0: one per core)
/// share the candidates; the result does not depend on their number.
/// Throws InvalidInput for bad sizes; messages name A's file.
DenseMap dense_match(const DenseShape& a, const DenseShape& b, const DenseMatchOptions& options = {}, int threads = 1);

/// The geodesic errors of a dense map where the truth is the shared
/// numbering (vertex i of A is vertex i of B). With `samples` > 0 only
/// that many input vertices of A, drawn without replacement with `seed`,
/// are scored, else every one. The error of i is the heat-method distance
/// on B's mesh between the mesh vertices nearest target[i] and nearest i,
/// over √area(B's mesh); chance: the same with the targets shuffled
/// (seeded_permutation(seed)). Throws InvalidInput naming both files when
/// the inputs differ in vertex count.
PairScore score_dense_map(const DenseShape& a, const DenseShape& b, const DenseMap& map, std::size_t samples,
                          unsigned long long seed);

}  // namespace isc
