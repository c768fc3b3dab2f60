#pragma once
// Sample files: CSV rows `face,u,v` naming points on the limit surface, as
// `squashpose limit --samples` reads them and `--write-samples` writes them.
#include <string>
#include <string_view>
#include <vector>

#include "subdiv/refiner.h"

namespace squashpose::regression {

using subdiv::SurfaceSample;

/// A set of samples and where each came from, so an error can name it.
struct SampleSet {
  std::string name;                    ///< the file, or the generated set ("grid:3")
  std::vector<SurfaceSample> samples;  ///< in order; the rows of every limit table
  std::vector<int> lines;              ///< read from a file: the 1-based line of each sample; else empty

  std::size_t size() const { return samples.size(); }
  /// "s.csv:12" for a sample read from a file, "grid:3: sample 7" otherwise.
  std::string where(std::size_t index) const;
};

/// Parses CSV text of rows `face,u,v` (face 0-based, u and v finite numbers).
/// An optional first line `face,u,v` is a header; blank lines are skipped;
/// spaces around fields and CRLF line ends are accepted. Any other row is an
/// InputError "NAME:LINE: ...". The result is named `name`.
SampleSet parseSampleFile(std::string_view text, const std::string& name);

/// The samples as a sample file: the header `face,u,v`, then one row per
/// sample with u and v in the shortest form that reads back to the same double,
/// so parseSampleFile(sampleFileText(s)) gives exactly s.
std::string sampleFileText(const std::vector<SurfaceSample>& samples);

}  // namespace squashpose::regression
