#include "cli/cli_args.h"

#include <algorithm>

#include "cli/parse/did_you_mean.h"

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
    if (!repeated && !contains(spec.valued, a)) {
      std::vector<std::string> known = {"--help"};
      for (const auto* list : {&spec.valued, &spec.repeated, &spec.switches}) known.insert(known.end(), list->begin(), list->end());
      throw UsageError(command + ": unknown option " + a + did_you_mean(a, known));
    }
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

}  // namespace unfurl::cli
