#include "cli/cli_args.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/error.h"

namespace unfurl::cli {

namespace {
bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}
}  // namespace

bool ParsedArgs::has(const std::string& flag) const {
  return values.count(flag) || lists.count(flag) || contains(set_switches, flag);
}

std::optional<std::string> ParsedArgs::value(const std::string& flag) const {
  auto it = values.find(flag);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> ParsedArgs::list(const std::string& flag) const {
  auto it = lists.find(flag);
  return it == lists.end() ? std::vector<std::string>{} : it->second;
}

ParsedArgs parse_args(const std::vector<std::string>& args, const OptionSpec& spec, const std::string& command) {
  ParsedArgs out;
  for (size_t k = 0; k < args.size(); ++k) {
    std::string a = args[k];
    if (a == "--help" || a == "-h") {
      out.help = true;
      continue;
    }
    if (a.size() < 2 || a[0] != '-' || a == "-") {
      out.positional.push_back(a);
      continue;
    }
    std::optional<std::string> inline_value;
    if (auto eq = a.find('='); eq != std::string::npos && a.rfind("--", 0) == 0) {
      inline_value = a.substr(eq + 1);
      a = a.substr(0, eq);
    }
    if (contains(spec.switches, a)) {
      if (inline_value) throw UsageError(command + ": option " + a + " takes no value");
      out.set_switches.push_back(a);
      continue;
    }
    const bool repeated = contains(spec.repeated, a);
    if (!repeated && !contains(spec.valued, a)) throw UsageError(command + ": unknown option " + a);
    std::string value;
    if (inline_value) {
      value = *inline_value;
    } else {
      if (k + 1 >= args.size()) throw UsageError(command + ": option " + a + " needs a value");
      value = args[++k];
    }
    if (repeated) {
      out.lists[a].push_back(value);
    } else {
      if (out.values.count(a)) throw UsageError(command + ": option " + a + " given twice");
      out.values[a] = value;
    }
  }
  return out;
}

double parse_number(const std::string& text, const std::string& flag) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE || !std::isfinite(v))
    throw UsageError(flag + ": '" + text + "' is not a finite number");
  return v;
}

std::pair<int, int> parse_grid(const std::string& text, const std::string& flag) {
  const auto x = text.find_first_of("xX");
  auto side = [&](const std::string& s) {
    if (s.empty() || s.size() > 6 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      throw UsageError(flag + ": '" + text + "' is not of the form NUxNV (e.g. 33x17)");
    const int n = std::stoi(s);
    if (n < 2 || n > 20000) throw UsageError(flag + ": '" + text + "': each side must be from 2 to 20000");
    return n;
  };
  if (x == std::string::npos) throw UsageError(flag + ": '" + text + "' is not of the form NUxNV (e.g. 33x17)");
  return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

bool parse_curve(const std::string& text, InitialCurve& out) {
  if (text == "auto") return false;
  try {
    out = parse_initial_curve(text);
  } catch (const InvalidInput& e) {
    throw UsageError(std::string("--curve: ") + e.what() + " (or auto)");
  }
  return true;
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

}  // namespace unfurl::cli
