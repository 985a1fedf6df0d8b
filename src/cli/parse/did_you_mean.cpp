#include "cli/parse/did_you_mean.h"

#include <algorithm>

#include "cli/parse/usage_error.h"

namespace unfurl::cli {

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  const auto c = closest_name(name, candidates);
  return c ? " (did you mean " + *c + "?)" : std::string();
}

void require_known(const std::string& flag, const std::string& what, const std::string& name,
                   const std::vector<std::string>& candidates) {
  if (std::find(candidates.begin(), candidates.end(), name) != candidates.end()) return;
  std::string list;
  for (const std::string& c : candidates) list += (list.empty() ? "" : ", ") + c;
  const auto c = closest_name(name, candidates);
  throw UsageError(flag + ": unknown " + what + " '" + name + "' (" + (c ? "did you mean " + *c + "?; " : "") + what +
                   "s: " + list + ")");
}

}  // namespace unfurl::cli
