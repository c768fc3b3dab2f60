#pragma once
// The sets of limit-surface samples a regression check evaluates, named the
// way `squashpose limit --samples` names them: a `face,u,v` file, or a set made
// from the cage so that nobody writes samples by hand. (u, v) are always in
// the face's own parametrisation, as OpenSubdiv's Bfr defines it: [0,1]² for a
// quad, the unit triangle u, v >= 0, u + v <= 1 for a Loop triangle, and for an
// n-gon of a quad scheme n sub-faces, each a quad with its own [0,1]².
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cage/cage.h"
#include "regression/sample_file.h"

namespace squashpose::regression {

/// What `--samples` names.
struct SampleSetSpec {
  enum class Kind {
    File,      ///< "PATH": a face,u,v file
    Vertices,  ///< "vertices:L": where the level-L vertices lie on the limit surface
    Grid,      ///< "grid:N": N×N points on every face (on every sub-face of an n-gon)
    Random,    ///< "random:K:SEED": K random points, the same for the same seed
  };
  Kind kind = Kind::File;
  std::string path;        ///< File
  int level = 0;           ///< Vertices: 0..6
  int grid = 1;            ///< Grid: N, 1..kMaxGrid
  int count = 0;           ///< Random: K, 1..kMaxSamples
  std::uint64_t seed = 0;  ///< Random
};

inline constexpr int kMaxGrid = 1024;
/// No set is larger: more would take minutes per frame and gigabytes of text.
inline constexpr std::size_t kMaxSamples = 50'000'000;

/// The memory a limit run plans for `samples` samples over `frames` frames:
/// the set, the limit positions and normals, and their text. Generated sets
/// are checked against memoryLimit() (at one frame) before they are made.
std::uint64_t sampleRunBytes(std::uint64_t samples, std::uint64_t frames);

/// "vertices:3", "grid:4", "random:1000:7" name generated sets; any other text
/// is a file path. A malformed generated set ("grid:0", "random:10",
/// "vertices:7") is an InputError naming it and saying what is expected.
SampleSetSpec parseSampleSetSpec(std::string_view text);

/// The spec as text again: parseSampleSetSpec(specText(s)) == s.
std::string specText(const SampleSetSpec& spec);

/// The set `spec` names, for `cage`: read from the file (faces checked against
/// the cage, naming the line), or generated. Generated sets leave out faces
/// without limit surface (holes; boundary faces under interpolateboundary 0),
/// where `limit` has nothing to evaluate. A set larger than kMaxSamples is an
/// InputError.
SampleSet makeSampleSet(const cage::Cage& cage, const SampleSetSpec& spec);

/// The level-L vertices as samples, in the order `refine --level L --limit`
/// writes them, leaving out the vertices that lie on no output face (which
/// `refine` writes with a zero normal). Level 0..6.
std::vector<SurfaceSample> vertexSamples(const cage::Cage& cage, int level);

/// N×N points on each face with a limit surface, face by face: the centres of
/// the cells of an N×N grid over a quad's [0,1]² (row by row, u fastest); on a
/// Loop triangle the centroids of its N² sub-triangles; on an n-gon an N×N grid
/// on each of its n sub-faces. All strictly inside the face. N >= 1.
std::vector<SurfaceSample> gridSamples(const cage::Cage& cage, int n);

/// `count` points, each on a face drawn uniformly from the faces with a limit
/// surface, at a point drawn uniformly from that face's (u, v) domain (for an
/// n-gon: a sub-face drawn uniformly, then a point of it). The generator is
/// std::mt19937_64 seeded with `seed`, and the mapping from its outputs is the
/// project's own, so the set is the same on every platform and compiler.
std::vector<SurfaceSample> randomSamples(const cage::Cage& cage, std::size_t count, std::uint64_t seed);

/// The faces of `cage` that have a limit surface, in increasing order.
std::vector<int> facesWithLimitSurface(const cage::Cage& cage);

}  // namespace squashpose::regression
