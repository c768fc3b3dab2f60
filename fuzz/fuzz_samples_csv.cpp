// The `face,u,v` sample files of `squashpose limit`. Oracles: every sample
// parsed names a line of the text, in increasing order, with finite u and v;
// and writing the set and reading it back gives exactly the same samples (the
// writer promises a round trip).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "base/error.h"
#include "regression/sample_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  namespace regression = squashpose::regression;
  try {
    const regression::SampleSet set = regression::parseSampleFile(text, "fuzz.csv");
    int previous = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
      const auto& s = set.samples[i];
      const int line = set.lines[i];
      if (line <= previous || !std::isfinite(s.u) || !std::isfinite(s.v)) {
        std::fprintf(stderr, "sample at line %d after line %d, u %g v %g\n", line, previous, s.u, s.v);
        std::abort();
      }
      previous = line;
    }
    const regression::SampleSet again =
        regression::parseSampleFile(regression::sampleFileText(set.samples), "again.csv");
    if (again.size() != set.size()) std::abort();
    for (std::size_t i = 0; i < set.size(); ++i)
      if (again.samples[i].face != set.samples[i].face || again.samples[i].u != set.samples[i].u ||
          again.samples[i].v != set.samples[i].v)
        std::abort();
  } catch (const squashpose::InputError& e) {
    if (std::string_view(e.what()).find('\n') != std::string_view::npos) std::abort();
  }
  return 0;
}
