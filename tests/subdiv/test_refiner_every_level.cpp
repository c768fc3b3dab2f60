// Refiner at every level a user can ask for, 0..6, with and without the limit,
// on every regression shape small enough to refine six times, against
// OpenSubdiv's own Far::PrimvarRefiner: Interpolate() for the level-L
// vertices, Limit() for their limit positions. The other refiner suites stop
// at level 3; level 0 (the cage itself) once went out unwritten. And every
// build of the grid kernels against the others, bit for bit.
//
// Limit() uses closed-form vertex masks, which are not the limit everywhere;
// where they are not, the limit output is compared with Bfr instead (in
// test_refiner_bfr.cpp, which agrees with the refiner on these shapes), and
// only refined output here:
//  - before every semi-sharp crease and corner has decayed (sharpness > L) it
//    applies the crease rule to a vertex whose limit is already smooth;
//  - Catmull-Clark level 0 with non-quad faces (the masks assume quads);
//  - the shapes of kLimitMasksMiss, measured: their difference shrinks by 4
//    per level (0.27 -> 6.5e-5 of the box over levels 0..6 on
//    catmark_val2_nonman, 0.69 -> 1.2e-4 on catmark_gregory_test8), as a
//    mask's error at a vertex does, while Bfr agrees with the refiner to 5e-5.
#include <gtest/gtest.h>

#include <opensubdiv/far/primvarRefiner.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "subdiv/refiner.h"
#include "subdiv/refiner_tables.h"
#include "test_refiner_support.h"

namespace squashpose::test {
namespace {

using cage::Points3d;
using cage::Points3f;
using subdiv::Refiner;

constexpr int kMaxBaseFaces = 24;  // 24 * 4^6 faces at level 6: under 100 000
constexpr float kInfinitelySharp = 10.0f;

/// The largest finite sharpness of the cage's creases and corners (0 if none).
float largestFiniteSharpness(const cage::Cage& c) {
  float s = 0.0f;
  for (const auto& e : c.creases)
    if (e.sharpness < kInfinitelySharp) s = std::max(s, e.sharpness);
  for (const auto& k : c.corners)
    if (k.sharpness < kInfinitelySharp) s = std::max(s, k.sharpness);
  return s;
}

const char* const kLimitMasksMiss[] = {"catmark_cubes_infsharp", "catmark_gregory_test8",  "catmark_inf_crease0",
                                       "catmark_inf_crease1",    "catmark_val2_back2back", "catmark_val2_nonman"};

bool limitMasksExact(const cage::Cage& c, const std::string& name, int level) {
  for (const char* miss : kLimitMasksMiss)
    if (name == miss) return false;
  if (level == 0 && c.scheme == cage::Scheme::CatmullClark &&
      std::any_of(c.faceVertexCounts.begin(), c.faceVertexCounts.end(), [](int n) { return n != 4; }))
    return false;
  return largestFiniteSharpness(c) <= static_cast<float>(level);
}

std::vector<NamedCage> smallRegressionCages() {
  std::vector<NamedCage> out;
  for (const NamedCage& c : regressionCages())
    if (c.load().faceCount() <= kMaxBaseFaces) out.push_back(c);
  return out;
}

struct Vertex {
  double p[3];
  void Clear() { p[0] = p[1] = p[2] = 0; }
  void AddWithWeight(const Vertex& s, double w) {
    for (int k = 0; k < 3; ++k) p[k] += w * s.p[k];
  }
};

/// Level-L positions by PrimvarRefiner, and their limit positions by Limit().
void reference(const cage::Cage& c, const Points3d& pos, int level, Points3d& refined, Points3d& limit) {
  auto r = referenceRefiner(c);
  Osd::Far::TopologyRefiner::UniformOptions uo(level);
  uo.fullTopologyInLastLevel = true;  // Limit() needs the last level's full topology
  r->RefineUniform(uo);
  std::vector<Vertex> cur(pos.rows());
  for (Eigen::Index i = 0; i < pos.rows(); ++i) cur[i] = {{pos(i, 0), pos(i, 1), pos(i, 2)}};
  Osd::Far::PrimvarRefinerReal<double> pr(*r);
  for (int l = 1; l <= level; ++l) {
    std::vector<Vertex> next(r->GetLevel(l).GetNumVertices());
    Vertex* src = cur.data();
    Vertex* dst = next.data();
    pr.Interpolate(l, src, dst);
    cur.swap(next);
  }
  std::vector<Vertex> lim(cur.size());
  Vertex* src = cur.data();
  Vertex* dst = lim.data();
  pr.Limit(src, dst);
  refined.resize(static_cast<Eigen::Index>(cur.size()), 3);
  limit.resize(static_cast<Eigen::Index>(cur.size()), 3);
  for (std::size_t i = 0; i < cur.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      refined(static_cast<Eigen::Index>(i), k) = cur[i].p[k];
      limit(static_cast<Eigen::Index>(i), k) = lim[i].p[k];
    }
}

class EveryLevel : public ::testing::TestWithParam<NamedCage> {};

std::string shapeName(const ::testing::TestParamInfo<NamedCage>& info) { return info.param.name; }

TEST_P(EveryLevel, BothModesMatchPrimvarRefiner) {
  const cage::Cage c = GetParam().load();
  const Points3d& pos = c.restPositions;
  const double size = bboxSize(pos);
  for (int level = 0; level <= 6; ++level) {
    Points3d refined, limit;
    reference(c, pos, level, refined, limit);
    for (bool useLimit : {false, true}) {
      SCOPED_TRACE("level " + std::to_string(level) + (useLimit ? " limit" : " refined"));
      if (useLimit && !limitMasksExact(c, GetParam().name, level)) continue;
      Refiner r(c, {.level = level, .limit = useLimit});
      ASSERT_EQ(r.outputVertexCount(), refined.rows());
      Points3f p(r.outputVertexCount(), 3), n(r.outputVertexCount(), 3);
      p.setConstant(NAN);
      n.setConstant(NAN);
      r.evaluate(pos, p, n);
      ASSERT_TRUE(p.allFinite());
      ASSERT_TRUE(n.allFinite());
      std::vector<char> inFace(p.rows(), 0);
      for (int v : r.outputFaceIndices()) inFace[v] = 1;
      const Points3d& want = useLimit ? limit : refined;
      double worst = 0;
      for (Eigen::Index v = 0; v < p.rows(); ++v) {
        // A vertex in no output face is written at its refined position.
        const Points3d& w = inFace[v] ? want : refined;
        worst = std::max(worst, (w.row(v) - p.row(v).cast<double>()).norm());
      }
      EXPECT_LT(worst, 1e-5 * size);
    }
  }
}

/// Puts back the grid kernel build in use when it goes out of scope.
struct KernelRestorer {
  subdiv::detail::GridKernel saved = subdiv::detail::gridKernel();
  ~KernelRestorer() { subdiv::detail::useGridKernel(saved); }
};

/// The builds of the grid kernels this CPU runs.
std::vector<subdiv::detail::GridKernel> runnableBuilds() {
  std::vector<subdiv::detail::GridKernel> builds;
  for (const auto& k : subdiv::detail::kGridKernelNames)
    if (subdiv::detail::gridKernelRuns(k.kernel)) builds.push_back(k.kernel);
  return builds;
}

struct Output {
  Points3f pos, nrm;
};

/// `r` evaluated at `moved` by each of `builds`, into rows filled with NaN
/// first, compared bit for bit with the first build's, which is returned.
Output expectTheSameBytesInEveryBuild(const Refiner& r, const Points3d& moved,
                                      const std::vector<subdiv::detail::GridKernel>& builds) {
  std::vector<Output> out;
  for (subdiv::detail::GridKernel k : builds) {
    subdiv::detail::useGridKernel(k);
    out.push_back(
        {Points3f::Constant(r.outputVertexCount(), 3, NAN), Points3f::Constant(r.outputVertexCount(), 3, NAN)});
    r.evaluate(moved, out.back().pos, out.back().nrm);
  }
  const std::size_t bytes = sizeof(float) * static_cast<std::size_t>(out[0].pos.size());
  for (std::size_t b = 1; b < builds.size(); ++b) {
    SCOPED_TRACE(subdiv::detail::gridKernelName(builds[b]));
    EXPECT_EQ(std::memcmp(out[0].pos.data(), out[b].pos.data(), bytes), 0);
    EXPECT_EQ(std::memcmp(out[0].nrm.data(), out[b].nrm.data(), bytes), 0);
  }
  return std::move(out[0]);
}

// The baseline, AVX2 and AVX-512 builds of the grid kernels (and the AVX2
// and AVX-512 builds' own kernels) promise the same bytes, so that a bake
// does not depend on the machine it ran on: compared bit for bit on a moved
// cage, both modes, every level.
TEST_P(EveryLevel, EveryBuildOfTheGridKernelsGivesTheSameBytes) {
  const std::vector<subdiv::detail::GridKernel> builds = runnableBuilds();
  if (builds.size() < 2) GTEST_SKIP() << "this CPU runs only the baseline build";
  const KernelRestorer restore;
  const cage::Cage c = GetParam().load();
  Points3d moved = c.restPositions;
  moved.col(0) *= 0.8;
  moved.col(1) = moved.col(1) * 1.3 + moved.col(2) * 0.2;
  moved.array() += 1000.25;  // far from the origin, where float offsets matter
  for (int level = 0; level <= 6; ++level)
    for (bool useLimit : {false, true}) {
      SCOPED_TRACE("level " + std::to_string(level) + (useLimit ? " limit" : " refined"));
      expectTheSameBytesInEveryBuild(Refiner(c, {.level = level, .limit = useLimit}), moved, builds);
    }
}

// Outputs over Tables::prefetchOutput's threshold have the kernels prefetch
// a sample of the next grid's rows (from the ordered lists for the AVX2 and
// AVX-512 limit kernels): level 6 of the bundled ball, every build, both
// modes, the same bytes, under the sanitizers too.
TEST(EveryLevelLarge, OutputsThatPrefetchGiveTheSameBytesInEveryBuild) {
  const KernelRestorer restore;
  const cage::Cage c = assetCages().front().load();  // ball
  Points3d moved = c.restPositions;
  moved.col(1) = moved.col(1) * 1.2 + moved.col(0) * 0.1;
  for (bool useLimit : {false, true}) {
    SCOPED_TRACE(useLimit ? "limit" : "refined");
    const Refiner r(c, {.level = 6, .limit = useLimit});
    ASSERT_GT(2 * 3 * sizeof(float) * static_cast<std::size_t>(r.outputVertexCount()),
              subdiv::detail::kPrefetchAboveBytes);
    const Output out = expectTheSameBytesInEveryBuild(r, moved, runnableBuilds());
    EXPECT_TRUE(out.pos.allFinite() && out.nrm.allFinite()) << "a row left unwritten";
  }
}

// Output rows farther apart than 3 floats (a view of wider rows) take the
// kernels' row-at-a-time stores instead of the AVX2 and AVX-512 limit
// kernels' whole-run ones: in every build the same bytes either way, and
// nothing written between the rows.
TEST_P(EveryLevel, RowsFartherApartGetTheSameBytes) {
  using Wide = Eigen::Matrix<float, Eigen::Dynamic, 5, Eigen::RowMajor>;
  const KernelRestorer restore;
  const cage::Cage c = GetParam().load();
  Points3d moved = c.restPositions;
  moved.col(2) = moved.col(2) * 0.7 + moved.col(0) * 0.1;
  for (int level = 0; level <= 6; ++level)
    for (bool useLimit : {false, true}) {
      SCOPED_TRACE("level " + std::to_string(level) + (useLimit ? " limit" : " refined"));
      Refiner r(c, {.level = level, .limit = useLimit});
      const Eigen::Index n = r.outputVertexCount();
      Points3f pos(n, 3), nrm(n, 3);
      r.evaluate(moved, pos, nrm);
      for (subdiv::detail::GridKernel k : runnableBuilds()) {
        SCOPED_TRACE(subdiv::detail::gridKernelName(k));
        subdiv::detail::useGridKernel(k);
        // Positions 5 floats apart, normals 3: one of the two strided is enough to leave the run stores.
        Wide widePos = Wide::Constant(n, 5, -7.0f);
        Points3f nrm3(n, 3);
        r.evaluate(moved, widePos.leftCols(3), nrm3);
        const Points3f narrowed = widePos.leftCols(3);
        EXPECT_EQ(std::memcmp(pos.data(), narrowed.data(), sizeof(float) * static_cast<std::size_t>(pos.size())), 0);
        EXPECT_EQ(std::memcmp(nrm.data(), nrm3.data(), sizeof(float) * static_cast<std::size_t>(nrm.size())), 0);
        EXPECT_TRUE((widePos.rightCols(2).array() == -7.0f).all()) << "a write between the rows";
      }
    }
}

// SQUASHPOSE_SIMD on CPUs this one may not be: a build the CPU runs is
// followed; a higher one, or a name that is no build, is not, and says why.
TEST(GridKernelRequest, FollowedWhereTheCpuRunsItAndExplainedWhereNot) {
  using subdiv::detail::GridKernel;
  using subdiv::detail::readGridKernelRequest;
  struct Case {
    const char* asked;
    GridKernel best, kernel;
    std::string problem;
  };
  const Case cases[] = {
      {"baseline", GridKernel::Avx2, GridKernel::Baseline, ""},
      {"avx2", GridKernel::Avx2, GridKernel::Avx2, ""},
      {"avx2", GridKernel::Avx512, GridKernel::Avx2, ""},
      {"avx512", GridKernel::Avx2, GridKernel::Avx2,
       "SQUASHPOSE_SIMD=avx512: this CPU does not run that build; using avx2"},
      {"avx2", GridKernel::Baseline, GridKernel::Baseline,
       "SQUASHPOSE_SIMD=avx2: this CPU does not run that build; using baseline"},
      {"sse4", GridKernel::Avx512, GridKernel::Avx512,
       "SQUASHPOSE_SIMD=sse4 names no kernel build (baseline, avx2, avx512); using avx512"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.asked) + " on " + subdiv::detail::gridKernelName(c.best));
    const auto r = readGridKernelRequest(c.asked, c.best);
    EXPECT_EQ(r.kernel, c.kernel);
    EXPECT_EQ(r.problem, c.problem);
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, EveryLevel, ::testing::ValuesIn(smallRegressionCages()), shapeName);

}  // namespace
}  // namespace squashpose::test
