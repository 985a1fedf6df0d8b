#pragma once
/// Suggestions for misspelt names (surfaces, methods, fields, flags, commands): the known name
/// nearest in edit distance, when it is near enough to be a likely typo.
#include <optional>
#include <string>
#include <vector>

#include "core/closest_name.h"

namespace unfurl::cli {

/// edit_distance and closest_name are the core's (core/closest_name.h), shared with the formula parser.
using unfurl::closest_name;
using unfurl::edit_distance;

/// " (did you mean X?)" for the closest candidate, or "" when none is near.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

/// Throws UsageError "<flag>: unknown <what> '<name>' (did you mean X?; <what>s: a, b, c)" unless
/// name is one of candidates.
void require_known(const std::string& flag, const std::string& what, const std::string& name,
                   const std::vector<std::string>& candidates);

}  // namespace unfurl::cli
