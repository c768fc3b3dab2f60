#pragma once
// Measuring in a process of its own: the benchmark runs its executable again
// in a mode that does one thing and prints numbers, so that what it measures
// (a set-up's page faults, a peak of resident memory) is not flattered by
// memory an earlier measurement left mapped.
#include <cstdint>
#include <string>
#include <vector>

namespace squashpose::bench {

/// The largest resident set of this process so far (getrusage's ru_maxrss), bytes.
std::uint64_t peakResidentBytes();

/// Runs this executable again with `arguments` (already quoted as the shell
/// wants) and returns the numbers it prints. Throws std::runtime_error if it fails.
std::vector<double> runSelf(const std::string& arguments);

}  // namespace squashpose::bench
