#include "core/flatten/grid/initial_curve.h"

#include <algorithm>

#include "core/error.h"

namespace unfurl {

namespace {

int parse_index(const std::string& s, const std::string& text) {
  if (s.empty() || s.size() > 6 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    throw InvalidInput(error_message(text, "is not of the form u=I, v=J or v=J:FROM-TO"));
  return std::stoi(s);
}

}  // namespace

InitialCurve parse_initial_curve(const std::string& text) {
  if (text.size() < 3 || (text[0] != 'u' && text[0] != 'v') || text[1] != '=')
    throw InvalidInput(error_message(text, "is not of the form u=I, v=J or v=J:FROM-TO"));
  InitialCurve out;
  out.family = text[0] == 'u' ? InitialCurve::Family::U : InitialCurve::Family::V;
  const std::string rest = text.substr(2);
  const auto colon = rest.find(':');
  out.index = parse_index(rest.substr(0, colon), text);
  if (colon != std::string::npos) {
    const std::string range = rest.substr(colon + 1);
    const auto dash = range.find('-');
    if (dash == std::string::npos) throw InvalidInput(error_message(text, "the range must be FROM-TO, e.g. v=5:10-40"));
    out.from = parse_index(range.substr(0, dash), text);
    const std::string to = range.substr(dash + 1);
    out.to = to == "end" ? -1 : parse_index(to, text);
  }
  return out;
}

}  // namespace unfurl
