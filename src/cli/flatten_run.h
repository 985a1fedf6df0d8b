#pragma once
/// The part of `unfurl flatten` that `unfurl render` shares: the flattening options on the command
/// line, loading the input and running the method, timed.
#include <optional>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/input_source.h"
#include "core/cad/flatten_cad.h"
#include "core/curves/cut_along_curves.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/flattening.h"
#include "core/flatten/registry.h"

namespace unfurl::cli {

/// Valued and repeated flags of the flattening (method, grid, curves, thresholds, ...).
std::vector<std::string> flatten_valued_flags();
std::vector<std::string> flatten_repeated_flags();
/// Switches of the flattening: --quiet (no progress bar).
std::vector<std::string> flatten_switches();
/// Help lines for those flags, the method options generated from the registry.
std::string flatten_options_help();

struct FlattenRun {
  InputSource in;
  Flattening result;
  double time_ms = 0;
  std::optional<TriMesh> catmull;  ///< Catmull's mapping (mm) of the same grid, for comparison views
  std::vector<Problem> problems;   ///< what check_flattening found wrong with the result
  std::optional<CutResult> cut;    ///< --cuts: the mesh cut along the file's curves (result.mesh is cut->refined)
  std::string cuts_file;           ///< --cuts: the curves file
  /// CAD files: what became of each face (charts, outline) and the seams between faces; `result` is
  /// the flattening of all faces.
  std::optional<CadFlattening> cad;
};

/// Loads positional[0] and flattens it as the flags say (default method `default_method`; with --cuts,
/// the mesh cut along the file's curves, piece by piece: flatten_cut), with a
/// progress bar on stderr (progress_bar.h), then checks the result (check_flattening). Refuses
/// (InvalidInput) a run whose memory estimate exceeds the available memory, before sampling, and an
/// empty result, naming the input: there is nothing to write. A CAD file is flattened face by face
/// (flatten_cad; --face K: face K only).
FlattenRun run_flatten(const ParsedArgs& a, const std::string& command, const std::string& default_method);

/// One warning line on stderr per problem of the run: "unfurl: warning: INPUT: piece K: WHAT".
void warn_problems(const FlattenRun& run);

/// The exit code of a command that wrote its outputs: 3 when `strict` and the result has a problem
/// (--strict), else 0.
int result_exit_code(const FlattenRun& run, bool strict);

/// The method of a run with --cuts and no --method (the cut pieces have no parameter space for
/// catmull, the default otherwise).
extern const char* const kCutsDefaultMethod;

/// Help line of --strict.
extern const char* const kStrictHelp;

}  // namespace unfurl::cli
