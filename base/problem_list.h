#pragma once
// The one cap on lists of problems and warnings, as docs/commands.md promises:
// at most kMaxListedProblems, then a count of the rest. Lists are capped where
// they are made, so a scene with 5,000 coincident instances costs 20 messages,
// not 12 million.
#include <cstddef>
#include <string>
#include <vector>

namespace squashpose {

/// Enough to fix in one pass, few enough to read.
inline constexpr std::size_t kMaxListedProblems = 20;

/// "... and 17 more NOUN" for a list of `total` of which kMaxListedProblems
/// were shown; "" when all were.
inline std::string moreProblemsText(std::size_t total, const std::string& noun) {
  if (total <= kMaxListedProblems) return "";
  return "... and " + std::to_string(total - kMaxListedProblems) + " more " + noun;
}

/// Appends `item` to `list` while it holds fewer than kMaxListedProblems;
/// counts it in `total` either way. A caller appends moreProblemsText(total)
/// when it is done.
inline void listProblem(std::vector<std::string>& list, std::size_t& total, std::string item) {
  if (total++ < kMaxListedProblems) list.push_back(std::move(item));
}

}  // namespace squashpose
