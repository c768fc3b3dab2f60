#pragma once
// Refinement of a cage into its subdivision surface, split as OpenSubdiv splits
// Far from Osd: the constructor does all topology work once; evaluate() is
// called per frame with new cage positions and neither rebuilds nor allocates.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cage/cage.h"

namespace squashpose::subdiv {

struct RefinerOptions {
  int level = 2;              ///< uniform refinement level, 0..6; default 2
  bool limit = false;         ///< true: limit-surface positions and limit normals at the
                              ///< level-L vertices; false: the level-L vertices themselves
                              ///< with normals averaged from the level-L faces. Default false.
  bool triangulate = false;   ///< output faces as triangles (each quad split on a fixed
                              ///< diagonal) instead of the scheme's native faces. Default false.
  int adaptiveIsolation = 6;  ///< isolation level of the limit patches (and of the
                              ///< Bfr approximation they are checked against), 0..10. Default 6.
  int threads = 2;            ///< threads evaluate() uses, counting the caller, 1..64.
                              ///< Output bytes do not depend on it. Default 2.
};

/// A point on the limit surface given as a base face and (u,v) in that face's
/// parametrisation (Bfr's: a quad's (u,v) in [0,1]²; an n-gon's as Bfr defines it).
struct SurfaceSample {
  int face = 0;
  double u = 0.0;
  double v = 0.0;
};

/// Element counts of a uniform refinement, in closed form from the cage (what
/// Far::TopologyRefiner::RefineUniform will create, before it runs).
struct RefinementCounts {
  std::uint64_t vertices = 0, edges = 0, faces = 0;  ///< at the last level
  std::uint64_t allLevels = 0;                       ///< vertices + edges + faces summed over levels 0..L
};
RefinementCounts countRefinement(const cage::Cage& cage, int level);

/// Peak memory the Refiner for `cage` and `options` is estimated to take while
/// it is built and evaluated (OpenSubdiv's refined levels, the tables, one
/// evaluate()'s outputs), from countRefinement: a closed form of the cage's
/// faces, vertices and the level, known before anything is allocated. The
/// constructor refuses (MemoryLimitError) an estimate over memoryLimit().
std::uint64_t estimateRefinerBytes(const cage::Cage& cage, const RefinerOptions& options);

/// The build of the refinement's vector kernels this process runs: "baseline",
/// "avx2" or "avx512", the best the CPU runs unless SQUASHPOSE_SIMD names a
/// lower one (all give the same bytes).
const char* kernelBuild();
/// Why SQUASHPOSE_SIMD was not followed — it names no build, or one this CPU
/// does not run — for a program to warn of; empty when it was followed or is
/// not set.
std::string kernelBuildRequestProblem();

class Refiner {
 public:
  /// Builds the topology tables for `cage` (its scheme and tags). Throws
  /// InputError if OpenSubdiv cannot refine it or options are out of range,
  /// MemoryLimitError (before allocating) if estimateRefinerBytes is over the limit.
  Refiner(const cage::Cage& cage, const RefinerOptions& options);
  ~Refiner();
  Refiner(Refiner&&) noexcept;
  Refiner& operator=(Refiner&&) noexcept;

  const RefinerOptions& options() const;
  int cageVertexCount() const;
  int outputVertexCount() const;  ///< rows of evaluate()'s outputs

  /// Output faces: vertices per face (all 3 or all 4 when triangulated / Loop /
  /// quad-only output), and their 0-based vertex indices into evaluate()'s output.
  /// They are the level-L faces in OpenSubdiv's order, without holes and without
  /// faces that have no limit surface (boundary faces under BoundaryInterpolation::None).
  /// Level 0 of a cage with mixed face sizes is fan-triangulated. Triangulation
  /// splits quad (a,b,c,d) into (a,b,c) and (a,c,d).
  int outputVerticesPerFace() const;
  const std::vector<int>& outputFaceIndices() const;

  /// cagePositions: cageVertexCount() by 3. positions, normals: must already be
  /// outputVertexCount() by 3 (they are written, never resized); rows are the
  /// level-L vertices in OpenSubdiv's order. Refined normals are the normalised sum
  /// of the incident output faces' area vectors (quads: cross of the diagonals);
  /// limit normals are the normalised cross product of the limit tangents dP/du,
  /// dP/dv. A vertex that belongs to no output face gets its refined position and
  /// a zero normal; a degenerate normal is written as zero.
  /// Allocation-free and const. Concurrent calls on one Refiner are safe: they
  /// share the internal workspace and worker threads, so they run one after the
  /// other. The same inputs give the same bytes whatever `threads` is.
  void evaluate(const Eigen::Ref<const cage::Points3d>& cagePositions, Eigen::Ref<cage::Points3f> positions,
                Eigen::Ref<cage::Points3f> normals) const;

  /// Where each output vertex lies on the limit surface, as a sample in the
  /// parametrisation evaluateLimitAt() takes (face = -1 for a vertex that belongs
  /// to no output face). evaluate() with limit=true equals evaluateLimitAt() at
  /// these samples, up to float rounding. Allocates; for tests and tools.
  std::vector<SurfaceSample> outputVertexSamples() const;

  /// Limit position and unit normal at each sample. positions, normals: samples.size() by 3.
  /// Throws InputError for a face out of range, (u,v) outside the face, or a face
  /// without limit surface (a hole). Double precision throughout; allocates, so
  /// it is meant for tools and tests, not the per-frame loop. Const and safe to
  /// call concurrently.
  void evaluateLimitAt(const Eigen::Ref<const cage::Points3d>& cagePositions, std::span<const SurfaceSample> samples,
                       Eigen::Ref<cage::Points3d> positions, Eigen::Ref<cage::Points3d> normals) const;

  /// Bytes held by the precomputed tables (for reports and benchmarks), the
  /// output faces and the limit patches kept for evaluateLimitAt() included.
  std::size_t tableBytes() const;
  /// Bytes evaluate() reads per frame besides the cage and its outputs: the
  /// per-frame tables and the control-point buffer (a part of tableBytes()).
  std::size_t frameBytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace squashpose::subdiv
