#pragma once
/// The known name nearest to a misspelt one, for "did you mean" in errors (surfaces, methods,
/// fields, flags, formula names). The core's own, so that the formula parser and the command line
/// suggest alike.
#include <optional>
#include <string>
#include <vector>

namespace unfurl {

/// Levenshtein distance between a and b (insertions, deletions, substitutions; each costs 1).
int edit_distance(const std::string& a, const std::string& b);

/// The candidate nearest to `name`: within max(2, |name| / 3) edits, or having `name` as a prefix
/// (at least 2 characters); ties go to the first candidate. nullopt when none is near.
std::optional<std::string> closest_name(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace unfurl
