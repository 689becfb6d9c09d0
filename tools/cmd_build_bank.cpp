// isc build-bank MANIFEST.csv -o BANK: class templates from labelled
// meshes, with every descriptor parameter, for classify and compare-metrics.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "batch.h"
#include "isc/classify/template_bank.h"
#include "isc/core/atomic_file.h"
#include "isc/descriptor/descriptor_io.h"
#include "isc/io/manifest.h"
#include "isc/pipeline/bank_assembly.h"
#include "isc/pipeline/output_check.h"
#include "isc/report/descriptor_png.h"
#include "progress.h"

namespace isc::cli {

namespace {

namespace fs = std::filesystem;

struct BuildBankOptions {
  std::string manifest;
  std::string output;
  BankSettings settings;  ///< as given: the points, when not, resolved for the descriptor
  std::string format = "auto";
  bool skip_failed = false;
  std::string png_dir;
  MeshOptions intake;
  DescriptorOptions descriptor;
  BatchOptions batch;
};

/// A class name as a file name, one to one: bytes that a file name cannot
/// hold or that shells and other systems trip on become %XX (as does '%'
/// itself), so "a/b" and "a b" stay apart ("a%2Fb", "a%20b").
std::string file_name_of(const std::string& name) {
  static const std::string unsafe = "/\\ :%*?\"<>|";
  std::string out;
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f || unsafe.find(c) != std::string::npos)
      out += "%" + hex_byte(byte, /*upper=*/true);
    else
      out += c;
  }
  return out;
}

/// "teddy" → "teddy.png"; with several templates per class "teddy-03.png".
/// Class names are escaped by file_name_of; different classes or templates
/// never share a name.
std::string png_name(const TemplateBank& bank, std::size_t t) {
  const Template& tpl = bank.templates[t];
  std::size_t index = 0, count = 0;
  for (std::size_t i = 0; i < bank.templates.size(); ++i)
    if (bank.templates[i].label == tpl.label) {
      if (i < t) ++index;
      ++count;
    }
  std::string name = file_name_of(bank.classes[static_cast<std::size_t>(tpl.label)]);
  // "-NN" at the end is the template number: a class whose name ends so
  // ("a-01") has that '-' escaped, so that it cannot take the name of
  // class "a"'s first picture.
  const std::size_t digits_from = name.find_last_not_of("0123456789");
  if (digits_from != std::string::npos && digits_from + 1 < name.size() && name[digits_from] == '-')
    name.replace(digits_from, 1, "%2D");
  if (count > 1) {
    const std::string digits = std::to_string(index + 1);
    name += "-" + std::string(digits.size() < 2 ? 2 - digits.size() : 0, '0') + digits;
  }
  return name + ".png";
}

/// The bank of the manifest's meshes, as build-bank's protocol has it
/// (bank_assembly.h), its failures in the command line's terms.
TemplateBank assembled_bank(const BuildBankOptions& o, const BankMembers& members, const DescriptorOptions& descriptor,
                            const BankSettings& settings) {
  try {
    check_bank_members(o.manifest, members, o.skip_failed);
  } catch (const EveryMeshFailed& e) {
    if (e.single) throw AlreadyReported(e.what());
    throw;
  } catch (const SomeMeshesFailed& e) {
    // The others' descriptors are in the cache, so a second run after a fix is quick.
    throw Error(failure_summary(o.manifest, e.failed, e.listed, "meshes",
                                "; no bank written (--skip-failed builds it from the others)"));
  }
  ProgressLine line;
  return assemble_bank(members, descriptor, o.intake.vertices, settings, o.batch.threads, line.callbacks());
}

void run_build_bank(const BuildBankOptions& o) {
  const DescriptorOptions descriptor = checked_descriptor_options(o.descriptor);
  const BankSettings settings = with_default_points(o.settings, o.batch.was_given("points"), descriptor);
  // A bad destination fails before any work, and no output replaces a mesh it reads.
  check_outputs({{"-o", o.output}}, inputs_with_members({}, {o.manifest}));
  if (!o.png_dir.empty()) check_output_folder(o.png_dir);
  const std::vector<ManifestEntry> entries = read_manifest(o.manifest);

  std::vector<std::string> paths;
  for (const auto& e : entries) paths.push_back(e.file);
  const BankMembers members =
      bank_members(entries, describe_meshes(paths, o.intake, descriptor, o.batch, settings.points));
  const TemplateBank bank = assembled_bank(o, members, descriptor, settings);
  if (!o.png_dir.empty()) {  // pictures first: the bank is the result a failure must not leave
    make_output_folder(o.png_dir);
    for (std::size_t t = 0; t < bank.templates.size(); ++t)
      write_descriptor_png((fs::path(o.png_dir) / png_name(bank, t)).string(), bank.templates[t].matrix);
  }
  write_bank(o.output, bank, o.format == "auto" ? bank_format_for(o.output) : from_string<BankFormat>(o.format));
  std::ostringstream line;
  line << "wrote " << o.output << " (" << members.classes.size() << " classes, " << bank.templates.size()
       << " templates, mode " << to_string(o.settings.mode) << ", from " << members.members.size() << " meshes)";
  report(line.str());
  if (!members.errors.empty())
    throw Error(failure_summary(o.manifest, members.errors.size(), entries.size(), "meshes",
                                "; the bank was built from the others"));
}

}  // namespace

Command make_build_bank_command(CLI::App& parent) {
  auto options = std::make_shared<BuildBankOptions>();
  CLI::App* app =
      parent.add_subcommand("build-bank", "Build a template bank from a labelled manifest (CSV: file,class)");
  app->add_option("manifest", options->manifest, "CSV with header file,class; paths relative to it")->required();
  app->add_option("-o,--output", options->output, "Bank file to write (e.g. BANK.iscbank; BANK.yml.gz for YAML)")
      ->required();
  add_enum_text_option<BankFormat>(*app, "--format", options->format,
                                   "File format; auto, the default, is yaml for a name ending .yml, .yml.gz, .yaml or "
                                   ".yaml.gz, else binary",
                                   {"auto"});
  add_parameter_options(*app, options->settings);
  app->add_option("--png", options->png_dir, "Also write each template as a picture into this folder");
  app->add_flag("--skip-failed", options->skip_failed,
                "When some meshes fail, build the bank from the others (still exit status 1); without it, no bank "
                "is written unless every mesh worked");
  add_mesh_options(*app, options->intake);
  add_descriptor_options(*app, options->descriptor);
  add_batch_options(*app, options->batch);
  return {app, [options, app] {
            options->batch.given = given_options(*app);
            run_build_bank(*options);
          }};
}

}  // namespace isc::cli
