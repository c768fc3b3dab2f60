// The closed form of a uniform refinement's counts, which the memory estimate
// is made of, against what OpenSubdiv's own TopologyRefiner creates, for every
// bundled cage and regression shape at levels 0..3; and the estimate refusing
// a refinement over the limit before it is built.
#include <gtest/gtest.h>

#include "base/memory_limit.h"
#include "cage/cage_io.h"
#include "subdiv/refiner.h"
#include "subdiv/test_refiner_support.h"

namespace squashpose::subdiv {
namespace {

using cage::Cage;
using cage::loadCage;
using cage::LoadReport;
using test::NamedCage;

class RefinementCountsOf : public ::testing::TestWithParam<NamedCage> {};

// On a cage the loader warns about (non-manifold edges and vertices, collapsed
// edges, inconsistent winding) the closed form counts a doubtful edge once per
// face side, an upper bound of what OpenSubdiv makes of it; elsewhere it is exact.

TEST_P(RefinementCountsOf, MatchOpenSubdivsTopologyRefiner) {
  LoadReport report;
  const Cage cage = loadCage(GetParam().path, GetParam().scheme, &report);
  const bool exact = report.warnings.empty();
  for (int level = 0; level <= 3; ++level) {
    auto reference = test::referenceRefiner(cage);
    reference->RefineUniform(test::Osd::Far::TopologyRefiner::UniformOptions(level));
    std::uint64_t all = 0;
    for (int l = 0; l <= level; ++l) {
      const auto& t = reference->GetLevel(l);
      all += static_cast<std::uint64_t>(t.GetNumVertices() + t.GetNumEdges() + t.GetNumFaces());
    }
    const auto& last = reference->GetLevel(level);
    const RefinementCounts counts = countRefinement(cage, level);
    const auto vertices = static_cast<std::uint64_t>(last.GetNumVertices());
    const auto edges = static_cast<std::uint64_t>(last.GetNumEdges());
    const auto faces = static_cast<std::uint64_t>(last.GetNumFaces());
    if (exact) {
      EXPECT_EQ(counts.vertices, vertices) << "level " << level;
      EXPECT_EQ(counts.edges, edges) << "level " << level;
      EXPECT_EQ(counts.faces, faces) << "level " << level;
      EXPECT_EQ(counts.allLevels, all) << "level " << level;
    } else {
      EXPECT_GE(counts.vertices, vertices) << "level " << level;
      EXPECT_GE(counts.edges, edges) << "level " << level;
      EXPECT_GE(counts.faces, faces) << "level " << level;
      EXPECT_GE(counts.allLevels, all) << "level " << level;
      EXPECT_LE(counts.allLevels, all + all / 2) << "level " << level;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cages, RefinementCountsOf, ::testing::ValuesIn(test::allCages()),
                         [](const auto& info) { return info.param.name; });

TEST(RefinerMemory, GrowsFourfoldPerLevelAndIsRefusedOverTheLimit) {
  const Cage cage = test::assetCages().front().load();  // ball
  RefinerOptions options;
  options.level = 5;
  const std::uint64_t five = estimateRefinerBytes(cage, options);
  options.level = 6;
  const std::uint64_t six = estimateRefinerBytes(cage, options);
  EXPECT_GT(six, 3 * (five - (std::uint64_t{40} << 20)));
  setMemoryLimit(six - 1);
  try {
    const Refiner refiner(cage, options);
    FAIL() << "built";
  } catch (const MemoryLimitError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "refining " + std::to_string(cage.faceCount()) + " faces to level 6 needs an estimated ", 0),
              0u)
        << e.what();
  }
  setMemoryLimit(six);
  EXPECT_NO_THROW(Refiner(cage, options));
  setMemoryLimit(0);
}

TEST(RefinerMemory, HugeCountsSaturateRatherThanWrap) {
  // A 2-million-quad grid's counts without its positions: a strip of quads.
  Cage cage;
  const int quads = 2000000;
  cage.restPositions.setZero(2 * (quads + 1), 3);
  for (int q = 0; q < quads; ++q) {
    cage.faceVertexCounts.push_back(4);
    for (int v : {2 * q, 2 * q + 2, 2 * q + 3, 2 * q + 1}) cage.faceVertexIndices.push_back(v);
  }
  RefinerOptions options;
  options.level = 6;
  EXPECT_EQ(countRefinement(cage, 6).faces, std::uint64_t{quads} << 12);
  EXPECT_GT(estimateRefinerBytes(cage, options), std::uint64_t{quads} << 12 << 6);  // tens of GB
}

}  // namespace
}  // namespace squashpose::subdiv
