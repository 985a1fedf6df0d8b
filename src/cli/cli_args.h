#pragma once
/// Command-line parsing for the `unfurl` tool: a UsageError (exit code 2) for anything the user typed
/// wrong, with a one-line message naming the option and the reason.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/flatten/grid/grid_piece.h"

namespace unfurl::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Options of one subcommand: which flags take a value, which may repeat, which are switches.
struct OptionSpec {
  std::vector<std::string> valued;    ///< e.g. "--grid", "--out"
  std::vector<std::string> repeated;  ///< valued flags that may repeat, e.g. "--param"
  std::vector<std::string> switches;  ///< flags without a value, e.g. "--json"
};

/// Parsed arguments: positionals in order, last value of each valued flag, all values of repeated ones.
struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;
  std::map<std::string, std::vector<std::string>> lists;
  std::vector<std::string> set_switches;
  bool help = false;

  bool has(const std::string& flag) const;
  std::optional<std::string> value(const std::string& flag) const;
  std::vector<std::string> list(const std::string& flag) const;
};

/// Parses `args` (without the program and command names). `--help`/`-h` sets help.
/// Throws UsageError for unknown flags, missing values or a flag given twice.
ParsedArgs parse_args(const std::vector<std::string>& args, const OptionSpec& spec, const std::string& command);

/// "NUxNV" with each side in [2, 20000]; throws UsageError naming the option otherwise.
std::pair<int, int> parse_grid(const std::string& text, const std::string& flag = "--grid");
/// A finite decimal number; throws UsageError naming the option otherwise.
double parse_number(const std::string& text, const std::string& flag);
/// An initial curve "u=I", "v=J", optionally with an index range "v=J:FROM-TO"; throws UsageError.
/// Returns false for "auto".
bool parse_curve(const std::string& text, InitialCurve& out);

/// "k=v" pairs of --param into a map of numbers.
std::map<std::string, double> parse_params(const std::vector<std::string>& items);

}  // namespace unfurl::cli
