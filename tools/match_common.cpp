#include "match_common.h"

#include "isc/correspondence/correspondence.h"
#include "isc/io/mesh_io.h"

namespace isc::cli {

PointShape describe_points(const std::string& path, const MeshOptions& intake, const DescriptorOptions& options,
                           bool every_vertex, int threads) {
  PointShape shape;
  shape.path = path;
  with_file(path, [&] { shape.input = read_mesh(path); });
  shape.mesh = prepare_mesh(path, intake);
  with_file(path, [&] {
    shape.descriptor = point_descriptor(shape.mesh, options, every_vertex, threads);
    Vertices points(static_cast<Eigen::Index>(shape.descriptor.samples.size()), 3);
    for (std::size_t r = 0; r < shape.descriptor.samples.size(); ++r)
      points.row(static_cast<Eigen::Index>(r)) = shape.mesh.V.row(shape.descriptor.samples[r]);
    shape.input_ids = nearest_vertices(points, shape.input.V);
  });
  return shape;
}

void add_point_descriptor_options(CLI::App& app, DescriptorOptions& options, bool& dense) {
  options.order = RowOrder::Sampling;
  add_descriptor_options(app, options);
  app.add_flag("--dense", dense,
               "One descriptor row per vertex of the resampled mesh instead of --samples farthest-point samples");
}

DescriptorOptions to_point_descriptor_options(const DescriptorOptions& options) {
  if (options.order == RowOrder::ColumnSorted)
    throw UsageError("matching needs one descriptor row per point: --order sampling or canonical, not sorted");
  return checked_descriptor_options(options);
}

}  // namespace isc::cli
