#include "isc/descriptor/describe_file.h"

#include <optional>

#include "isc/core/exceptions.h"

namespace isc {

std::string point_rows_unavailable(const DescriptorOptions& options, int points) {
  if (points < 0 || points > options.samples)
    return "points must be between 0 and the number of samples (" + std::to_string(options.samples) + ")";
  if (points > 0 && sampling_form(options).order != RowOrder::Sampling)
    return "points needs the sampling or sorted row order (the canonical order reorders the samples)";
  return "";
}

cv::Mat matching_rows(const cv::Mat& sampling_rows, int points) {
  if (points == 0) return cv::Mat();
  if (sampling_rows.type() != CV_32FC1 || points < 0 || points > sampling_rows.rows)
    throw InvalidInput("matching rows: " + std::to_string(points) + " rows asked of a descriptor of " +
                       std::to_string(sampling_rows.rows));
  cv::Mat half, rows;
  sampling_rows.rowRange(0, points).convertTo(half, CV_16F);
  half.convertTo(rows, CV_32F);
  return rows;
}

FileDescriptor describe_file(const std::string& path, const IntakeOptions& intake, const DescriptorOptions& options,
                             const DescriptorCache* cache, int threads, const RepairNotes& notes,
                             const std::function<void(const std::string&)>& store_failed) {
  const DescriptorOptions base = sampling_form(options);
  FileDescriptor result;
  std::string key;
  if (cache != nullptr) {
    key = DescriptorCache::key(path, intake.vertices, base, intake_key_text(intake));
    std::vector<std::string> repairs;
    if (std::optional<Descriptor> hit = cache->load(key, intake.vertices, base, &repairs)) {
      result.descriptor = std::move(*hit);
      result.from_cache = true;
      // The mesh was repaired when the entry was made: said again, as a run
      // without the cache would say it.
      if (notes)
        for (const std::string& note : repairs) notes(note);
    }
  }
  if (!result.from_cache) {
    DescriptorRecord record;
    // A resampling target too large to describe is refused before it is made.
    if (intake.vertices != 0) with_file(path, [&] { check_describe_cost(intake.vertices, base); });
    const TriMesh mesh = intake_mesh(path, intake, [&](const std::string& note) {
      record.repairs.push_back(note);
      if (notes) notes(note);
    });
    with_file(path, "computing its descriptor", [&] { record.descriptor = describe(mesh, base, threads); });
    record.options = base;
    record.vertices = intake.vertices;
    record.source = path;
    if (cache != nullptr) {
      try {
        cache->store(key, record);
      } catch (const IoError& e) {
        if (store_failed) store_failed(e.what());
      }
    }
    result.descriptor = std::move(record.descriptor);
  }
  result.sampling_rows = result.descriptor.matrix;
  result.descriptor.matrix = from_sampling_form(result.sampling_rows, options);
  return result;
}

FileDescriptor describe_mesh(const TriMesh& raw, const IntakeOptions& intake, const DescriptorOptions& options,
                             int threads, const RepairNotes& notes) {
  FileDescriptor result;
  if (intake.vertices != 0) check_describe_cost(intake.vertices, sampling_form(options));
  result.descriptor = describe(intake_mesh(raw, intake, notes), sampling_form(options), threads);
  result.sampling_rows = result.descriptor.matrix;
  result.descriptor.matrix = from_sampling_form(result.sampling_rows, options);
  return result;
}

}  // namespace isc
