// The `face,u,v` sample files of `squashpose limit`. Oracle: every row parsed
// names a line of the text, in increasing order, and has finite u and v.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "base/error.h"
#include "cli/samples_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto rows = squashpose::cli::parseSamplesCsv(text, "fuzz.csv");
    int previous = 0;
    for (const auto& row : rows) {
      if (row.line <= previous || !std::isfinite(row.sample.u) || !std::isfinite(row.sample.v)) {
        std::fprintf(stderr, "row at line %d after line %d, u %g v %g\n", row.line, previous, row.sample.u,
                     row.sample.v);
        std::abort();
      }
      previous = row.line;
    }
  } catch (const squashpose::InputError& e) {
    if (std::string_view(e.what()).find('\n') != std::string_view::npos) std::abort();
  }
  return 0;
}
