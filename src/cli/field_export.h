#pragma once
/// `--face-fields FILE.csv` and `--vertex-fields FILE.csv` of `unfurl flatten` and `unfurl analyze`:
/// every scalar field the result has at that location (scalar_fields.h), as a CSV side file.
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/parse/output_file.h"
#include "core/analysis/scalar_fields.h"

namespace unfurl::cli {

/// The two flags, for parse_args.
std::vector<std::string> field_export_flags();
/// Help lines for them.
extern const char* const kFieldExportHelp;

/// Declares the files the flags ask for (.csv or -) in `outputs`.
void declare_field_outputs(const ParsedArgs& a, OutputSet& outputs);

/// Writes the files the flags ask for into `outputs` (declared first); returns one line per file
/// ("wrote F: fields ..."). Throws IoError naming a file that cannot be written.
std::vector<std::string> export_fields(const ParsedArgs& a, const FieldSource& src, OutputSet& outputs);

}  // namespace unfurl::cli
