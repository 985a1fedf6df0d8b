#pragma once
/// The values of the pattern and nesting flags (--seam-allowance, --notch-spacing, --grain,
/// --sheet-width, --spacing, --page), parsed alike by `unfurl flatten` and `unfurl-viewer`, so that
/// both refuse the same texts with the same line.
#include <string>

namespace unfurl::cli {

/// --seam-allowance MM: a decimal number, at least 0. Throws UsageError naming the flag and the text.
double parse_seam_allowance(const std::string& text);
/// --notch-spacing MM: above 0.
double parse_notch_spacing(const std::string& text);
/// --grain DEG: any finite decimal number.
double parse_grain(const std::string& text);
/// --sheet-width MM: above 0.
double parse_sheet_width(const std::string& text);
/// --spacing MM: at least 0.
double parse_spacing(const std::string& text);
/// --page: "a4" or "letter", returned as given; UsageError otherwise.
std::string parse_page(const std::string& text);

}  // namespace unfurl::cli
