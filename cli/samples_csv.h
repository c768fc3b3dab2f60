#pragma once
// The `face,u,v` sample files of `squashpose limit`.
#include <string>
#include <string_view>
#include <vector>

#include "cage/refiner.h"

namespace squashpose::cli {

struct SampleRow {
  cage::SurfaceSample sample;
  int line = 0;  ///< 1-based line in the file, for messages
};

/// Parses CSV text of rows `face,u,v` (face 0-based, u and v numbers). An
/// optional first line `face,u,v` is a header; blank lines are skipped; spaces
/// around fields and CRLF line ends are accepted. Any other row is an
/// InputError "NAME:LINE: ...".
std::vector<SampleRow> parseSamplesCsv(std::string_view text, const std::string& name);

}  // namespace squashpose::cli
