#pragma once
// What every `isc` subcommand shares: the options of mesh intake,
// descriptors and spectra as command-line options, warnings and one-line
// reports, and the checks of output paths.

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>

#include "isc/core/enum_table.h"
#include "isc/core/exceptions.h"
#include "isc/core/mesh.h"
#include "isc/core/parallel.h"
#include "isc/descriptor/descriptor.h"
#include "isc/mesh/intake.h"
#include "isc/spectral/hks.h"
#include "isc/spectral/laplacian.h"
#include "isc/spectral/mesh_hks.h"
#include "isc/spectral/spectrum.h"
#include "parameter_options.h"

namespace isc::cli {

/// A subcommand: its CLI11 node and what to run when it was chosen.
struct Command {
  CLI::App* app = nullptr;
  std::function<void()> run;
};

Command make_info_command(CLI::App& parent);
Command make_simplify_command(CLI::App& parent);
Command make_spectrum_command(CLI::App& parent);
Command make_hks_command(CLI::App& parent);
Command make_describe_command(CLI::App& parent);
Command make_build_bank_command(CLI::App& parent);
Command make_classify_command(CLI::App& parent);
Command make_compare_metrics_command(CLI::App& parent);
Command make_match_command(CLI::App& parent);
Command make_evaluate_matches_command(CLI::App& parent);
Command make_evaluate_retrieval_command(CLI::App& parent);

/// The intake options (isc/mesh/intake.h) as the commands that compute name them.
using MeshOptions = IntakeOptions;
/// An option per intake parameter (for_each_intake_parameter).
void add_mesh_options(CLI::App& app, MeshOptions& options, const Binding& binding = {});

/// Shows each repair made to `path` as a warning on stderr ("isc: warning:
/// <path>: <note>").
RepairNotes repair_warnings(const std::string& path);

/// intake_mesh with repair_warnings.
TriMesh prepare_mesh(const std::string& path, const MeshOptions& options);

/// A wrong combination of arguments found after parsing: exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A failure whose one line is already on stderr (a batch command given a
/// single input prints that input's error as it happens): exit status 1
/// without a second line repeating it.
struct AlreadyReported : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// --laplacian, -k/--eigenpairs and --solver (for_each_spectral_parameter);
/// `automatic`: -k also takes "auto" (the smallest k whose HKS truncation
/// error at the shortest time is below 1e-6).
void add_spectral_options(CLI::App& app, MeshSpectrumOptions& options, bool automatic = false);

/// An option per descriptor parameter (for_each_parameter in
/// isc/descriptor/descriptor_options.h: its flag, help and range), each
/// setting its member of `options` as it is parsed; the defaults shown are
/// `options`' values.
void add_descriptor_options(CLI::App& app, DescriptorOptions& options);
/// options.validate(), its InvalidInput a UsageError whose message names
/// each parameter of the table as its flag ("--select-at 50 is beyond
/// --zoomout-to 40").
template <typename Options>
const Options& checked_options(const Options& options) {
  try {
    options.validate();
  } catch (const InvalidInput& e) {
    throw UsageError(flags_named<Options>(e.what()));
  }
  return options;
}

/// --threads for the charts of one mesh (0: one per core).
void add_chart_threads_option(CLI::App& app, int& threads);
/// `options` once validated; a bad combination is a UsageError.
DescriptorOptions checked_descriptor_options(const DescriptorOptions& options);

/// An option that takes one of E's names (isc/core/enum_table.h) and sets
/// `value`: the choices are checked, the help is `intro` followed by each
/// name and its meaning, the default is `value`'s name. `extra` names more
/// choices for an option that is stored elsewhere (see add_enum_text_option).
template <typename E>
CLI::Option* add_enum_option(CLI::App& app, const std::string& flag, E& value, const std::string& intro) {
  CLI::Option* option = app.add_option_function<std::string>(
      flag, [&value](const std::string& name) { value = from_string<E>(name); }, intro + ": " + enum_help<E>());
  return option->check(CLI::IsMember(enum_names<E>()))->default_str(to_string(value));
}

/// An option that takes one of E's names or one of `extra` (such as "all"),
/// kept as text in `value`.
template <typename E>
CLI::Option* add_enum_text_option(CLI::App& app, const std::string& flag, std::string& value, const std::string& intro,
                                  const std::vector<std::string>& extra) {
  std::vector<std::string> names = enum_names<E>();
  names.insert(names.end(), extra.begin(), extra.end());
  std::string help = intro + ": " + enum_help<E>();
  for (const std::string& name : extra) help += ", " + name;
  return app.add_option(flag, value, help)->check(CLI::IsMember(names))->capture_default_str();
}

/// True when stderr is a terminal (progress is shown only then).
bool stderr_is_terminal();

/// A CLI11 check: the value is written in decimal digits only ("256", not
/// "0x100" or "-1", which CLI11 would read as 256 and as a huge number).
CLI::Validator whole_number();

/// A CLI11 check: the value is no NaN or infinity ("nan", "inf", "1e999"),
/// which would pass every range check (NaN compares false) and fail, or
/// mislead, only after the computation.
CLI::Validator finite_number();

/// A CLI11 check: the value is not empty: `--shard ''` (an unset $K/$N)
/// must not mean "no sharding", nor `-o ''` "no output".
CLI::Validator nonempty_value();

/// Adds nonempty_value() to every option that takes a value, whole_number()
/// to every integer one and finite_number() to every floating one, in every
/// subcommand of `app` (main calls it once all are declared). The --threads
/// options also check whole_number() before their range, so that "-1" is
/// said not to be a number rather than out of range.
void check_option_values(CLI::App& app);

/// Throws CLI::ValidationError (a usage error) for a list option given an
/// empty item: `--basis 6,,8`, `--radii 0.1,0.2,`. CLI11 drops empty items
/// as it splits a list, before any check sees them, so main calls this on
/// the arguments before parsing them.
void refuse_empty_list_items(const CLI::App& app, int argc, const char* const* argv);

/// A rate as a percentage with one decimal ("17.1%").
std::string percent(double rate);

/// A CSV field, quoted when it needs to be.
std::string csv(const std::string& s);

/// `byte` as two hexadecimal digits ("1b", or "1B" with `upper`).
std::string hex_byte(unsigned char byte, bool upper = false);

/// The message on one line: line breaks and other control characters (as in
/// a file name, or a library's several-line text) become escapes, "\\n",
/// "\\x1b", so that every report is exactly one line of plain text.
std::string one_line(const std::string& message);

/// Prints "isc: <message>" on stderr, on one line (one_line).
void report(const std::string& message);

/// Prints `j` on stdout, indented by 2, and a newline. Strings that are not
/// valid UTF-8 (file or class names in another encoding) have each bad
/// byte replaced by U+FFFD instead of failing the whole report.
void print_json(const nlohmann::json& j);

/// Prints "isc: warning: <message>" on stderr, on one line.
void warn(const std::string& message);

/// isc::check_outputs (isc/pipeline/output_check.h: each non-empty path
/// writable, IoError; none an input, none named twice) with its conflicts
/// a UsageError. `outputs`: {option name, path}; `inputs` as
/// inputs_with_members gives them for commands that read manifests.
void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs,
                   const std::vector<std::string>& inputs = {});

}  // namespace isc::cli
