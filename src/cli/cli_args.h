#pragma once
/// Command-line parsing for the `unfurl` tool: a UsageError (exit code 2) for anything the user typed
/// wrong, with a one-line message naming the option and the reason.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/parse/usage_error.h"
#include "cli/parse/values.h"

namespace unfurl::cli {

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
/// Throws UsageError for unknown flags (suggesting the nearest known one), missing values or a flag
/// given twice. Numbers, grids, parameters and curves: cli/parse/values.h (shared with the viewer).
ParsedArgs parse_args(const std::vector<std::string>& args, const OptionSpec& spec, const std::string& command);

}  // namespace unfurl::cli
