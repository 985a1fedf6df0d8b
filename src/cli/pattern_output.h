#pragma once
/// The pattern side of `unfurl flatten`: --pattern FILE (SVG, PDF or DXF by extension) with its
/// allowance, grain, notch and page options, and the nesting on a sheet (--sheet-width), which
/// becomes the layout of every output of the run.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/parse/output_file.h"
#include "core/flatten/flattening.h"
#include "core/pattern/nest_pieces.h"
#include "core/pattern/pattern.h"
#include "core/pattern/pattern_layout.h"

namespace unfurl::cli {

/// Valued flags: --pattern, --seam-allowance, --grain, --notch-spacing, --page, --sheet-width, --spacing.
std::vector<std::string> pattern_valued_flags();
/// Help lines of the pattern's flags, and of the nesting's (--sheet-width, --spacing).
extern const char* const kPatternHelp;
extern const char* const kNestHelp;
/// The flags `unfurl render` takes to nest before it draws: --sheet-width, --spacing,
/// --seam-allowance, --grain.
std::vector<std::string> nest_valued_flags();
/// The nesting's switch, in `unfurl flatten` and `unfurl render`: --mirror-pieces.
std::vector<std::string> nest_switches();

/// Declares --pattern in `outputs` and checks the pattern flags' values before any work: UsageError
/// for a value that is no number or out of range, a page size other than a4|letter, --page with a
/// pattern that is not a PDF, pattern options without --pattern or --sheet-width, and --spacing or
/// --mirror-pieces without --sheet-width.
void declare_pattern_output(const ParsedArgs& a, OutputSet& outputs);

/// The layout the flags ask for the pattern (pattern_layout.h): --sheet-width (with --spacing and
/// --mirror-pieces), --seam-allowance, --grain.
PatternLayoutOptions pattern_layout_options(const ParsedArgs& a);

/// Makes the pattern of `f` and writes it to --pattern's file when given; returns the pattern (also
/// for the report's seams) when --pattern or --report asks for it.
std::optional<Pattern> pattern_if_asked(const ParsedArgs& a, const Flattening& f, OutputSet& outputs);

/// The report's "seams": one object per seam, {pieces: [a, b] (indices), names, flat_length_mm:
/// [on a, on b], length_3d_mm, difference_mm (|a - b|), closed}.
nlohmann::json seams_json(const Pattern& p);
/// The report's "nesting": {sheet_width_mm, sheet_length_mm, spacing_mm, material_used_percent,
/// overlapping_pairs, mirrored_pieces}.
nlohmann::json nesting_json(const NestResult& r, double spacing_mm);
/// How many pieces the nesting placed mirrored (0 without --mirror-pieces).
int mirrored_pieces(const NestResult& r);

/// The report's "pattern_pieces": one object per piece, {name, flat_area_mm2 (its triangles),
/// cut_area_mm2 (inside the cut line), sewing_perimeter_mm (the outer loop), mirrored (placed
/// mirrored by --mirror-pieces)}.
nlohmann::json pattern_pieces_json(const Pattern& p);
/// --spacing, or the nesting's default.
double nest_spacing(const ParsedArgs& a);

/// The pattern options of the flags (defaults where not given).
PatternOptions pattern_options(const ParsedArgs& a);

}  // namespace unfurl::cli
