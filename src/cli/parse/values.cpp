#include "cli/parse/values.h"

#include <algorithm>
#include <cmath>

#include "cli/parse/did_you_mean.h"
#include "cli/parse/usage_error.h"
#include "core/error.h"
#include "core/io/text_tokens.h"

namespace unfurl::cli {

namespace {
bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}
}  // namespace

LengthUnit parse_length_unit(const std::string& text, const std::string& flag) {
  if (const auto u = length_unit_from_name(text)) return *u;
  require_known(flag, "unit", text, length_unit_names());
  throw UsageError(flag + ": unknown unit '" + text + "'");  // not reached: require_known threw
}

double parse_number(const std::string& text, const std::string& flag) {
  double v = 0;
  // from_chars (general format) takes no "0x" prefix; nan and inf are refused below.
  if (!text::parse_double(text, v) || !std::isfinite(v))
    throw UsageError(flag + ": '" + text + "' is not a finite number");
  return v;
}

int parse_integer(const std::string& text, const std::string& flag, int lo, int hi) {
  const std::string digits = !text.empty() && (text[0] == '-' || text[0] == '+') ? text.substr(1) : text;
  long long v = 0;
  if (!all_digits(digits) || digits.size() > 12 || !text::parse_integer(text, v) || v < lo || v > hi)
    throw UsageError(flag + ": '" + text + "' is not an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return static_cast<int>(v);
}

std::pair<int, int> parse_size(const std::string& text, const std::string& flag, int lo, int hi) {
  const auto x = text.find_first_of("xX");
  const std::string form = flag == "--grid" ? "NUxNV (e.g. 33x17)" : "WxH (e.g. 640x480)";
  if (x == std::string::npos || !all_digits(text.substr(0, x)) || !all_digits(text.substr(x + 1)))
    throw UsageError(flag + ": '" + text + "' is not of the form " + form);
  auto side = [&](const std::string& s) {
    if (s.size() > 9 || std::stol(s) < lo || std::stol(s) > hi)
      throw UsageError(flag + ": '" + text + "': each side must be from " + std::to_string(lo) + " to " +
                       std::to_string(hi));
    return std::stoi(s);
  };
  return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

std::pair<int, int> parse_grid(const std::string& text, const std::string& flag) {
  return parse_size(text, flag, 2, 20000);
}

std::pair<double, double> parse_number_pair(const std::string& text, const std::string& flag) {
  const auto comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    throw UsageError(flag + ": '" + text + "' is not of the form A,B");
  return {parse_number(text.substr(0, comma), flag), parse_number(text.substr(comma + 1), flag)};
}

std::map<std::string, double> parse_params(const std::vector<std::string>& items) {
  std::map<std::string, double> out;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--param: '" + item + "' is not of the form name=value");
    const std::string key = item.substr(0, eq);
    if (out.count(key)) throw UsageError("--param: " + key + " given twice");
    out[key] = parse_number(item.substr(eq + 1), "--param " + key);
  }
  return out;
}

bool parse_curve(const std::string& text, InitialCurve& out, const std::string& flag) {
  if (text == "auto") return false;
  try {
    out = parse_initial_curve(text);
  } catch (const InvalidInput& e) {
    throw UsageError(flag + ": " + e.what() + (flag == "--curve" ? " (or auto)" : ""));
  }
  return true;
}

}  // namespace unfurl::cli
