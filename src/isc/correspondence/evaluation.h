#pragma once
// Scoring point correspondence where the truth is known: meshes of a class
// that share one vertex numbering (TOSCA poses), so that vertex i of A truly
// corresponds to vertex i of B. Each match a → b of A's points to B's is
// scored by the geodesic distance on (resampled) B from b to a's true
// partner, over √area(B), beside the chance level: the same matches with
// B's partners shuffled.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "isc/core/mesh.h"
#include "isc/descriptor/descriptor.h"
#include "isc/mesh/intake.h"

namespace isc {

/// A mesh described per point, each descriptor row carried back to a vertex
/// of the file it was read from.
struct PointShape {
  std::string path;
  TriMesh input;          ///< the file as read (its vertex ids are the ones reported)
  TriMesh mesh;           ///< after intake (repaired, resampled): what was described
  Descriptor descriptor;  ///< per-point rows (point_descriptor); descriptor.samples[r]: vertex of `mesh`
  /// Per row r: the input vertex nearest (Euclidean) to the row's vertex of
  /// `mesh`, an id valid in the file. Exact with --vertices 0 on a clean mesh.
  std::vector<int> input_ids;
};

/// Reads `path`, takes it in (intake_mesh, repairs passed to `notes`),
/// describes it per point (point_descriptor with `every_vertex`, charts on
/// `threads` threads) and maps the rows to input ids. Errors begin with
/// "<path>: ".
PointShape describe_points(const std::string& path, const IntakeOptions& intake, const DescriptorOptions& options,
                           bool every_vertex, int threads, const RepairNotes& notes = {});

/// Every unordered pair (i, j), i < j, of entries with the same label, in
/// row order (i, then j): the pairs a labelled set of shared-numbering
/// classes is evaluated on.
std::vector<std::pair<std::size_t, std::size_t>> same_class_pairs(const std::vector<std::string>& labels);

/// The geodesic errors of one pair, one per match of A's rows to B's
/// (match_points), in its cheapest-first order.
struct PairScore {
  std::vector<double> errors;  ///< distance on B from the match to the true partner, over √area(B)
  std::vector<double> chance;  ///< the same with B's matched points shuffled (seeded_permutation(seed))
};

/// The scores of matches on one mesh B (vertices of B, one true partner
/// per match): geodesic_errors by the heat method, and the chance level,
/// the same with `matched` shuffled by seeded_permutation(seed). Throws
/// what geodesic_errors throws.
PairScore score_matches(const TriMesh& b, const std::vector<int>& matched, const std::vector<int>& truth,
                        unsigned long long seed);

/// Matches A's rows to B's and scores each match: the true partner of A's
/// row is its input id in B, carried to B's nearest vertex of `mesh`;
/// distances by the heat method on B. Deterministic. Throws InvalidInput
/// naming both files when their inputs differ in vertex count (the classes
/// must share their numbering), and what match_points throws.
PairScore score_pair(const PointShape& a, const PointShape& b, unsigned long long seed);

}  // namespace isc
