// The `--samples SET` specs of `squashpose limit` (PATH, vertices:L, grid:N,
// random:K:SEED). Oracles: an error is one line of bounded length (a spec
// with a newline once made two); a spec that parses reads back equal from
// specText; and a small generated set on a cube holds only samples on its
// faces, inside their domain, as many as the spec says.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "base/error.h"
#include "cage/cage_io.h"
#include "regression/sample_sets.h"

namespace {

namespace regression = squashpose::regression;

bool sameSpec(const regression::SampleSetSpec& a, const regression::SampleSetSpec& b) {
  return a.kind == b.kind && a.path == b.path && a.level == b.level && a.grid == b.grid && a.count == b.count &&
         a.seed == b.seed;
}

const squashpose::cage::Cage& cube() {
  static const squashpose::cage::Cage cage = squashpose::cage::parseObj(
      "v -1 -1 1\nv 1 -1 1\nv -1 1 1\nv 1 1 1\nv -1 1 -1\nv 1 1 -1\nv -1 -1 -1\nv 1 -1 -1\n"
      "f 1 2 4 3\nf 3 4 6 5\nf 5 6 8 7\nf 7 8 2 1\nf 2 8 6 4\nf 7 1 3 5\n",
      "cube.obj");
  return cage;
}

// Small enough to generate on every input: the fuzzer is after the parser.
bool small(const regression::SampleSetSpec& s) {
  using Kind = regression::SampleSetSpec::Kind;
  return (s.kind == Kind::Vertices && s.level <= 2) || (s.kind == Kind::Grid && s.grid <= 8) ||
         (s.kind == Kind::Random && s.count <= 1000);
}

void checkGenerated(const regression::SampleSetSpec& spec) {
  const regression::SampleSet set = regression::makeSampleSet(cube(), spec);
  using Kind = regression::SampleSetSpec::Kind;
  const std::size_t expected = spec.kind == Kind::Grid     ? 6u * static_cast<std::size_t>(spec.grid * spec.grid)
                               : spec.kind == Kind::Random ? static_cast<std::size_t>(spec.count)
                                                           : set.size();
  if (set.size() != expected || set.size() == 0) std::abort();
  for (const auto& s : set.samples)
    if (s.face < 0 || s.face >= 6 || !(s.u >= 0 && s.u <= 1) || !(s.v >= 0 && s.v <= 1)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const regression::SampleSetSpec spec = regression::parseSampleSetSpec(text);
    if (!sameSpec(regression::parseSampleSetSpec(regression::specText(spec)), spec)) {
      std::fprintf(stderr, "'%s' does not read back\n", regression::specText(spec).c_str());
      std::abort();
    }
    if (spec.kind != regression::SampleSetSpec::Kind::File && small(spec)) checkGenerated(spec);
  } catch (const squashpose::InputError& e) {
    const std::string_view message = e.what();
    if (message.find('\n') != std::string_view::npos || message.size() > 400) std::abort();
  }
  return 0;
}
