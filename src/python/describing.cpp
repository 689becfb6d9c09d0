#include "describing.h"

#include "isc/descriptor/descriptor_cache.h"

namespace isc::python {

void add_cache(Keywords& keywords, std::optional<std::string>& cache) {
  keywords.add("cache", [&cache](const py::handle& v) {
    if (v.is_none())
      cache.reset();
    else
      cache = path_argument(v, "cache");
  });
}

void add_describe_keywords(Keywords& keywords, DescribeArguments& arguments) {
  keywords.add_descriptor(arguments.descriptor);
  keywords.add_intake(arguments.intake);
  keywords.add_threads(arguments.threads);
  add_cache(keywords, arguments.cache);
}

FileDescriptor describe_argument(const MeshArgument& mesh, const DescribeArguments& a, const RepairNotes& notes) {
  if (!mesh.from_file()) {
    if (a.cache) throw UsageError("cache: descriptors of arrays are not cached (the cache is keyed on a file's bytes)");
    return describe_mesh(mesh.mesh, a.intake, a.descriptor, a.threads, notes);
  }
  std::optional<DescriptorCache> cache;
  if (a.cache) cache.emplace(*a.cache);
  return describe_file(mesh.path, a.intake, a.descriptor, cache ? &*cache : nullptr, a.threads, notes);
}

}  // namespace isc::python
