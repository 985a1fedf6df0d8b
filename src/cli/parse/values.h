#pragma once
/// The values typed on the command line of `unfurl` and `unfurl-viewer`, parsed by the same code so
/// that both accept and refuse the same texts: numbers, integers, sizes (grids), surface parameters,
/// initial curves. Every refusal is a UsageError naming the option.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/flatten/grid/grid_piece.h"
#include "core/io/length_unit.h"

namespace unfurl::cli {

/// A finite decimal number ("-1.5", "2e3", "+4"): no hexadecimal ("0x10"), nan, inf, spaces or
/// trailing characters. Throws UsageError "<flag>: '<text>' is not a finite number".
double parse_number(const std::string& text, const std::string& flag);

/// A decimal integer in [lo, hi]. Throws UsageError "<flag>: '<text>' is not an integer in [lo, hi]".
int parse_integer(const std::string& text, const std::string& flag, int lo, int hi);

/// "AxB" (or "AXB") with both sides integers in [lo, hi]; throws UsageError naming the flag.
std::pair<int, int> parse_size(const std::string& text, const std::string& flag, int lo, int hi);

/// A sampling grid "NUxNV" with each side in [2, 20000]; throws UsageError naming the flag.
std::pair<int, int> parse_grid(const std::string& text, const std::string& flag = "--grid");

/// Two numbers "A,B" (e.g. --click X,Y); throws UsageError naming the flag.
std::pair<double, double> parse_number_pair(const std::string& text, const std::string& flag);

/// "k=v" pairs of --param into a map of numbers (each value as parse_number); throws UsageError for
/// a malformed pair or a name given twice.
std::map<std::string, double> parse_params(const std::vector<std::string>& items);

/// The unit of a mesh file's coordinates: mm, cm, m or in (core/io/length_unit.h). Throws UsageError
/// "<flag>: unknown unit '<text>' (did you mean X?; units: mm, cm, m, in)".
LengthUnit parse_length_unit(const std::string& text, const std::string& flag = "--units");

/// An initial curve "u=I", "v=J", optionally with an index range "v=J:FROM-TO"; returns false for
/// "auto". Throws UsageError naming `flag`.
bool parse_curve(const std::string& text, InitialCurve& out, const std::string& flag = "--curve");

}  // namespace unfurl::cli
