#include "regression/sample_sets.h"

#include <opensubdiv/bfr/parameterization.h>

#include <limits>
#include <random>

#include "base/error.h"
#include "base/number_text.h"
#include "base/text_quote.h"
#include "base/file_io.h"
#include "base/memory_limit.h"
#include "subdiv/refiner.h"

namespace squashpose::regression {
namespace {

namespace Bfr = OpenSubdiv::Bfr;
namespace Sdc = OpenSubdiv::Sdc;

Sdc::SchemeType sdcScheme(cage::Scheme scheme) {
  switch (scheme) {
    case cage::Scheme::CatmullClark:
      return Sdc::SCHEME_CATMARK;
    case cage::Scheme::Loop:
      return Sdc::SCHEME_LOOP;
    case cage::Scheme::Bilinear:
      return Sdc::SCHEME_BILINEAR;
  }
  return Sdc::SCHEME_CATMARK;
}

int faceSize(const cage::Cage& cage, int face) { return cage.faceVertexCounts[static_cast<std::size_t>(face)]; }

Bfr::Parameterization parameterization(const cage::Cage& cage, int face) {
  return Bfr::Parameterization(sdcScheme(cage.scheme), faceSize(cage, face));
}

// A point given in sub-face `sub`'s normalised [0,1]² of an n-gon, in the face's (u, v).
SurfaceSample onSubFace(const Bfr::Parameterization& param, int face, int sub, double s, double t) {
  const double st[2] = {s, t};
  double uv[2] = {s, t};
  param.ConvertNormalizedSubFaceToCoord(sub, st, uv);
  return {face, uv[0], uv[1]};
}

std::vector<std::string_view> splitColons(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = text.find(':', start);
    parts.push_back(text.substr(start, colon - start));
    if (colon == std::string_view::npos) return parts;
    start = colon + 1;
  }
}

[[noreturn]] void badSpec(std::string_view text, const std::string& expected) {
  throw InputError("samples " + quotedToken(text) + ": expected " + expected);
}

int boundedInt(std::string_view text, std::string_view whole, int min, int max, const std::string& expected) {
  const std::optional<long long> value = parseInteger(text, min, max);
  if (!value) badSpec(whole, expected);
  return static_cast<int>(*value);
}

// Refused before the set is made: over kMaxSamples, or over the memory limit
// with one frame of results (a shot's further frames are checked by limitOfShot).
void checkSize(std::size_t count, const std::string& name) {
  if (count > kMaxSamples)
    throw InputError("samples " + name + ": " + std::to_string(count) + " samples, more than the " +
                     std::to_string(kMaxSamples) + " one run evaluates");
  checkMemoryEstimate("samples " + name + " (" + std::to_string(count) + " samples)", sampleRunBytes(count, 1));
}

// Uniform draws from a standard engine, mapped the same way everywhere (the
// standard's distributions may differ between library implementations).
class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : engine_(seed) {}
  /// In [0, 1): the top 53 bits of one output.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// In [0, n), n >= 1, without modulo bias.
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() / n * n;
    std::uint64_t x = engine_();
    while (x >= limit) x = engine_();
    return x % n;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace

SampleSetSpec parseSampleSetSpec(std::string_view text) {
  SampleSetSpec spec;
  const std::vector<std::string_view> parts = splitColons(text);
  if (parts[0] == "vertices") {
    const std::string expected = "vertices:L with a level L of 0..6";
    if (parts.size() != 2) badSpec(text, expected);
    spec.kind = SampleSetSpec::Kind::Vertices;
    spec.level = boundedInt(parts[1], text, 0, 6, expected);
  } else if (parts[0] == "grid") {
    const std::string expected = "grid:N with N points per side, 1.." + std::to_string(kMaxGrid);
    if (parts.size() != 2) badSpec(text, expected);
    spec.kind = SampleSetSpec::Kind::Grid;
    spec.grid = boundedInt(parts[1], text, 1, kMaxGrid, expected);
  } else if (parts[0] == "random") {
    const std::string expected =
        "random:K:SEED with K samples, 1.." + std::to_string(kMaxSamples) + ", and an integer SEED >= 0";
    if (parts.size() != 3) badSpec(text, expected);
    spec.kind = SampleSetSpec::Kind::Random;
    spec.count = boundedInt(parts[1], text, 1, static_cast<int>(kMaxSamples), expected);
    const std::optional<unsigned long long> seed = parseUnsignedInteger(parts[2]);
    if (!seed) badSpec(text, expected);
    spec.seed = *seed;
  } else {
    spec.path = std::string(text);
  }
  return spec;
}

std::string specText(const SampleSetSpec& spec) {
  switch (spec.kind) {
    case SampleSetSpec::Kind::File:
      return spec.path;
    case SampleSetSpec::Kind::Vertices:
      return "vertices:" + std::to_string(spec.level);
    case SampleSetSpec::Kind::Grid:
      return "grid:" + std::to_string(spec.grid);
    case SampleSetSpec::Kind::Random:
      return "random:" + std::to_string(spec.count) + ":" + std::to_string(spec.seed);
  }
  return spec.path;
}

std::uint64_t sampleRunBytes(std::uint64_t samples, std::uint64_t frames) {
  // A sample and its line number (28 bytes); per frame its limit position and
  // normal (48) and their text, reserved at 150 bytes a row and copied once
  // more into the whole table's text.
  return saturatingMulAdd(samples, saturatingMulAdd(frames, 48 + 2 * 150, 28));
}

std::vector<int> facesWithLimitSurface(const cage::Cage& cage) {
  const subdiv::Refiner refiner(cage, {.level = 0, .limit = true});
  std::vector<bool> hole(static_cast<std::size_t>(cage.faceCount()), false);
  for (int f : cage.holes) hole[static_cast<std::size_t>(f)] = true;
  std::vector<SurfaceSample> probes;
  for (int f = 0; f < cage.faceCount(); ++f) {
    if (hole[static_cast<std::size_t>(f)]) continue;
    const Bfr::Parameterization param = parameterization(cage, f);
    probes.push_back(param.HasSubFaces() ? onSubFace(param, f, 0, 0.5, 0.5) : SurfaceSample{f, 1.0 / 3.0, 1.0 / 3.0});
  }
  // Holes are known from the tags; only boundary faces under interpolateboundary 0
  // are found by asking the refiner, one face at a time when the whole set fails.
  cage::Points3d p(static_cast<Eigen::Index>(probes.size()), 3), n(p.rows(), 3);
  try {
    refiner.evaluateLimitAt(cage.restPositions, probes, p, n);
    std::vector<int> faces;
    for (const SurfaceSample& s : probes) faces.push_back(s.face);
    return faces;
  } catch (const InputError&) {
  }
  std::vector<int> faces;
  cage::Points3d p1(1, 3), n1(1, 3);
  for (const SurfaceSample& s : probes) {
    try {
      refiner.evaluateLimitAt(cage.restPositions, {&s, 1}, p1, n1);
      faces.push_back(s.face);
    } catch (const InputError&) {
    }
  }
  return faces;
}

std::vector<SurfaceSample> vertexSamples(const cage::Cage& cage, int level) {
  if (level < 0 || level > 6)
    throw InputError("samples vertices:" + std::to_string(level) + ": expected a level of 0..6");
  const subdiv::Refiner refiner(cage, {.level = level, .limit = true});
  std::vector<SurfaceSample> samples = refiner.outputVertexSamples();
  std::erase_if(samples, [](const SurfaceSample& s) { return s.face < 0; });
  checkSize(samples.size(), "vertices:" + std::to_string(level));
  return samples;
}

std::vector<SurfaceSample> gridSamples(const cage::Cage& cage, int n) {
  if (n < 1 || n > kMaxGrid)
    throw InputError("samples grid:" + std::to_string(n) + ": expected N of 1.." + std::to_string(kMaxGrid));
  const std::vector<int> faces = facesWithLimitSurface(cage);
  std::size_t total = 0;
  for (int f : faces) {
    const Bfr::Parameterization param = parameterization(cage, f);
    total += static_cast<std::size_t>(n) * static_cast<std::size_t>(n) *
             static_cast<std::size_t>(param.HasSubFaces() ? faceSize(cage, f) : 1);
  }
  checkSize(total, "grid:" + std::to_string(n));
  std::vector<SurfaceSample> samples;
  samples.reserve(total);
  const double step = 1.0 / n;
  for (int f : faces) {
    const Bfr::Parameterization param = parameterization(cage, f);
    if (param.GetType() == Bfr::Parameterization::TRI) {
      // Row j of the N² sub-triangles: N - j pointing up, N - j - 1 pointing down.
      for (int j = 0; j < n; ++j)
        for (int i = 0; i + j < n; ++i) {
          samples.push_back({f, (i + 1.0 / 3.0) * step, (j + 1.0 / 3.0) * step});
          if (i + j + 1 < n) samples.push_back({f, (i + 2.0 / 3.0) * step, (j + 2.0 / 3.0) * step});
        }
      continue;
    }
    const int subFaces = param.HasSubFaces() ? faceSize(cage, f) : 1;
    for (int sub = 0; sub < subFaces; ++sub)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double s = (i + 0.5) * step, t = (j + 0.5) * step;
          samples.push_back(param.HasSubFaces() ? onSubFace(param, f, sub, s, t) : SurfaceSample{f, s, t});
        }
  }
  return samples;
}

std::vector<SurfaceSample> randomSamples(const cage::Cage& cage, std::size_t count, std::uint64_t seed) {
  checkSize(count, "random:" + std::to_string(count) + ":" + std::to_string(seed));
  const std::vector<int> faces = facesWithLimitSurface(cage);
  if (faces.empty()) throw InputError("samples random: the cage has no face with a limit surface");
  PortableRandom random(seed);
  std::vector<SurfaceSample> samples;
  samples.reserve(count);
  // Per sample, in this order: the face, the sub-face (n-gons only), u, v.
  for (std::size_t k = 0; k < count; ++k) {
    const int f = faces[random.below(faces.size())];
    const Bfr::Parameterization param = parameterization(cage, f);
    if (param.HasSubFaces()) {
      const int sub = static_cast<int>(random.below(static_cast<std::uint64_t>(faceSize(cage, f))));
      const double s = random.unit();
      samples.push_back(onSubFace(param, f, sub, s, random.unit()));
      continue;
    }
    double u = random.unit(), v = random.unit();
    if (param.GetType() == Bfr::Parameterization::TRI && u + v > 1.0) {
      u = 1.0 - u;  // folded over the diagonal: uniform on the triangle
      v = 1.0 - v;
    }
    samples.push_back({f, u, v});
  }
  return samples;
}

SampleSet makeSampleSet(const cage::Cage& cage, const SampleSetSpec& spec) {
  if (spec.kind == SampleSetSpec::Kind::File) {
    SampleSet set = parseSampleFile(readWholeFile(spec.path), spec.path);
    // Zero samples would pass any comparison: a file without rows is bad input.
    if (set.samples.empty()) throw InputError(spec.path + ": no samples (a samples file holds face,u,v rows)");
    for (std::size_t i = 0; i < set.size(); ++i)
      if (set.samples[i].face >= cage.faceCount())
        throw InputError(set.where(i) + ": face " + std::to_string(set.samples[i].face) +
                         " out of range (the cage has faces 0.." + std::to_string(cage.faceCount() - 1) + ")");
    checkSize(set.size(), spec.path);
    return set;
  }
  SampleSet set;
  set.name = specText(spec);
  switch (spec.kind) {
    case SampleSetSpec::Kind::Vertices:
      set.samples = vertexSamples(cage, spec.level);
      break;
    case SampleSetSpec::Kind::Grid:
      set.samples = gridSamples(cage, spec.grid);
      break;
    case SampleSetSpec::Kind::Random:
      set.samples = randomSamples(cage, static_cast<std::size_t>(spec.count), spec.seed);
      break;
    case SampleSetSpec::Kind::File:
      break;
  }
  if (set.samples.empty()) throw InputError("samples " + set.name + ": the cage has no face with a limit surface");
  return set;
}

}  // namespace squashpose::regression
