#pragma once
/// Suggestions for misspelt names (surfaces, methods, fields, flags, commands): the known name
/// nearest in edit distance, when it is near enough to be a likely typo.
#include <optional>
#include <string>
#include <vector>

namespace unfurl::cli {

/// Levenshtein distance between a and b (insertions, deletions, substitutions; each costs 1).
int edit_distance(const std::string& a, const std::string& b);

/// The candidate nearest to `name`: within max(2, |name| / 3) edits, or having `name` as a prefix
/// (at least 2 characters); ties go to the first candidate. nullopt when none is near.
std::optional<std::string> closest_name(const std::string& name, const std::vector<std::string>& candidates);

/// " (did you mean X?)" for the closest candidate, or "" when none is near.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

/// Throws UsageError "<flag>: unknown <what> '<name>' (did you mean X?; <what>s: a, b, c)" unless
/// name is one of candidates.
void require_known(const std::string& flag, const std::string& what, const std::string& name,
                   const std::vector<std::string>& candidates);

}  // namespace unfurl::cli
