#include "isc/correspondence/evaluation.h"

#include "isc/core/exceptions.h"
#include "isc/correspondence/correspondence.h"
#include "isc/geodesic/geodesic.h"
#include "isc/io/mesh_io.h"

namespace isc {

PointShape describe_points(const std::string& path, const IntakeOptions& intake, const DescriptorOptions& options,
                           bool every_vertex, int threads, const RepairNotes& notes) {
  PointShape shape;
  shape.path = path;
  with_file(path, "reading it", [&] { shape.input = read_mesh(path); });
  shape.mesh = intake_mesh(path, intake, notes);
  with_file(path, "computing its point descriptors", [&] {
    shape.descriptor = point_descriptor(shape.mesh, options, every_vertex, threads);
    Vertices points(static_cast<Eigen::Index>(shape.descriptor.samples.size()), 3);
    for (std::size_t r = 0; r < shape.descriptor.samples.size(); ++r)
      points.row(static_cast<Eigen::Index>(r)) = shape.mesh.V.row(shape.descriptor.samples[r]);
    shape.input_ids = nearest_vertices(points, shape.input.V);
  });
  return shape;
}

std::vector<std::pair<std::size_t, std::size_t>> same_class_pairs(const std::vector<std::string>& labels) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < labels.size(); ++i)
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      if (labels[i] == labels[j]) pairs.emplace_back(i, j);
  return pairs;
}

PairScore score_pair(const PointShape& a, const PointShape& b, unsigned long long seed) {
  // Shared numbering means one vertex count: checked both ways, not only
  // when A's ids happen to run past B's end.
  if (a.input.V.rows() != b.input.V.rows())
    throw InvalidInput(b.path + ": has " + std::to_string(b.input.V.rows()) + " vertices and " + a.path + " " +
                       std::to_string(a.input.V.rows()) + " (classes must share their vertex numbering)");
  const PointMatching matching = match_points(a.descriptor.matrix, b.descriptor.matrix, 1);
  std::vector<int> matched, truth_input;
  for (const auto& m : matching.matches) {
    const int t = a.input_ids[static_cast<std::size_t>(m.a)];
    if (t >= b.input.V.rows())
      throw InvalidInput(b.path + ": has " + std::to_string(b.input.V.rows()) + " vertices, so no partner for vertex " +
                         std::to_string(t) + " of " + a.path + " (classes must share their vertex numbering)");
    matched.push_back(b.descriptor.samples[static_cast<std::size_t>(m.b)]);
    truth_input.push_back(t);
  }
  Vertices truth_points(static_cast<Eigen::Index>(truth_input.size()), 3);
  for (std::size_t i = 0; i < truth_input.size(); ++i)
    truth_points.row(static_cast<Eigen::Index>(i)) = b.input.V.row(truth_input[i]);
  const std::vector<int> truth = nearest_vertices(truth_points, b.mesh.V);
  return score_matches(b.mesh, matched, truth, seed);
}

PairScore score_matches(const TriMesh& b, const std::vector<int>& matched, const std::vector<int>& truth,
                        unsigned long long seed) {
  const GeodesicSolver geodesics(b, GeodesicMethod::Heat);
  PairScore score;
  score.errors = geodesic_errors(b, geodesics, matched, truth);
  const std::vector<int> perm = seeded_permutation(static_cast<int>(matched.size()), seed);
  std::vector<int> shuffled(matched.size());
  for (std::size_t i = 0; i < matched.size(); ++i) shuffled[i] = matched[static_cast<std::size_t>(perm[i])];
  score.chance = geodesic_errors(b, geodesics, shuffled, truth);
  return score;
}

}  // namespace isc
