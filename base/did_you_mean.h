#pragma once
// "did you mean" hints for misspelt names (scene keys, enum values, command
// options), so a typo is answered with the fix rather than a list to read.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace squashpose {

/// Levenshtein distance (insert, delete, substitute; case-sensitive).
int editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word`, if it is close enough to be the likely
/// intent: equal ignoring case, or at most max(1, |word| / 3) edits away
/// ("sigmaa" → "sigma", "lattce" → "lattice"). Ties go to the earliest candidate.
std::optional<std::string> didYouMean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace squashpose
