#include "cli/parse/pattern_values.h"

#include "cli/parse/usage_error.h"
#include "cli/parse/values.h"

namespace unfurl::cli {

namespace {
double number_at_least(const std::string& text, const std::string& flag, double lo, bool strict) {
  const double v = parse_number(text, flag);
  if (strict ? !(v > lo) : !(v >= lo))
    throw UsageError(flag + ": " + text + " must be " + (strict ? "above " : "at least ") + std::to_string(static_cast<int>(lo)));
  return v;
}
}  // namespace

double parse_seam_allowance(const std::string& text) { return number_at_least(text, "--seam-allowance", 0, false); }
double parse_notch_spacing(const std::string& text) { return number_at_least(text, "--notch-spacing", 0, true); }
double parse_grain(const std::string& text) { return parse_number(text, "--grain"); }
double parse_sheet_width(const std::string& text) { return number_at_least(text, "--sheet-width", 0, true); }
double parse_spacing(const std::string& text) { return number_at_least(text, "--spacing", 0, false); }

std::string parse_page(const std::string& text) {
  if (text != "a4" && text != "letter") throw UsageError("--page: '" + text + "' is not a4|letter");
  return text;
}

}  // namespace unfurl::cli
