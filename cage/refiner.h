#pragma once
// Refinement of a cage into its subdivision surface, split as OpenSubdiv splits
// Far from Osd: the constructor does all topology work once; evaluate() is
// called per frame with new cage positions and neither rebuilds nor allocates.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "cage/cage.h"

namespace squashpose::cage {

struct RefinerOptions {
  int level = 2;            ///< uniform refinement level, 0..6; default 2
  bool limit = false;       ///< true: limit-surface positions and limit normals at the
                            ///< level-L vertices; false: the level-L vertices themselves
                            ///< with normals averaged from the level-L faces. Default false.
  bool triangulate = false; ///< output faces as triangles (each quad split on a fixed
                            ///< diagonal) instead of the scheme's native faces. Default false.
  int adaptiveIsolation = 6;  ///< isolation level of the limit patches (and of the
                              ///< Bfr approximation they are checked against). Default 6.
};

/// A point on the limit surface given as a base face and (u,v) in that face's
/// parametrisation (Bfr's: a quad's (u,v) in [0,1]²; an n-gon's as Bfr defines it).
struct SurfaceSample {
  int face = 0;
  double u = 0.0;
  double v = 0.0;
};

class Refiner {
 public:
  /// Builds the topology tables for `cage` (its scheme and tags). Throws
  /// InputError if OpenSubdiv cannot refine it or options are out of range.
  Refiner(const Cage& cage, const RefinerOptions& options);
  ~Refiner();
  Refiner(Refiner&&) noexcept;
  Refiner& operator=(Refiner&&) noexcept;

  const RefinerOptions& options() const;
  int cageVertexCount() const;
  int outputVertexCount() const;  ///< rows of evaluate()'s outputs

  /// Output faces: vertices per face (all 3 or all 4 when triangulated / Loop /
  /// quad-only output), and their 0-based vertex indices into evaluate()'s output.
  int outputVerticesPerFace() const;
  const std::vector<int>& outputFaceIndices() const;

  /// cagePositions: cageVertexCount() by 3. positions, normals: must already be
  /// outputVertexCount() by 3 (they are written, never resized). Thread-safe for
  /// distinct outputs; allocation-free.
  void evaluate(const Eigen::Ref<const Points3d>& cagePositions,
                Eigen::Ref<Points3f> positions, Eigen::Ref<Points3f> normals) const;

  /// Limit position and unit normal at each sample. positions, normals: samples.size() by 3.
  /// Throws InputError for a face out of range or (u,v) outside the face.
  void evaluateLimitAt(const Eigen::Ref<const Points3d>& cagePositions,
                       std::span<const SurfaceSample> samples,
                       Eigen::Ref<Points3d> positions, Eigen::Ref<Points3d> normals) const;

  /// Bytes held by the precomputed tables (for reports and benchmarks).
  std::size_t tableBytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace squashpose::cage
