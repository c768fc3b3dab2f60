// Refiner::evaluate allocates nothing: every global operator new is counted
// while it runs (the replacement below applies to the whole executable, which
// is why this suite is alone in its file).
#include <gtest/gtest.h>

#include "subdiv/refiner.h"
#include "support/allocation_counter.h"
#include "test_refiner_support.h"

namespace squashpose::test {
namespace {

TEST(RefinerAllocations, EvaluateAllocatesNothing) {
  auto cages = assetCages();
  // Shapes that exercise every path: n-gons, creases, holes, boundaries, Loop.
  for (const char* name : {"catmark_nonquads", "catmark_hole_test1", "catmark_cube_creases1", "loop_xord_interior",
                           "bilinear_nonquads0", "catmark_edgenone"}) {
    for (const RegressionShape& s : regressionShapes())
      if (s.name == name && s.loadable) cages.push_back({s.name, s.path, s.scheme});
  }
  ASSERT_FALSE(cages.empty());
  for (const auto& nc : cages) {
    const cage::Cage cg = nc.load();
    for (bool limit : {false, true}) {
      for (int threads : {1, 2}) {
        subdiv::Refiner r(cg, {.level = 2, .limit = limit, .threads = threads});
        cage::Points3f pos(r.outputVertexCount(), 3), nrm(r.outputVertexCount(), 3);
        cage::Points3d cagePos = cg.restPositions * 1.1;
        r.evaluate(cagePos, pos, nrm);  // warm: first use of the workers
        const long before = allocationCount();
        for (int f = 0; f < 3; ++f) {
          cagePos.col(1) *= 1.01;
          r.evaluate(cagePos, pos, nrm);
        }
        EXPECT_EQ(allocationCount() - before, 0) << nc.name << " limit " << limit << " threads " << threads;
      }
    }
  }
}

}  // namespace
}  // namespace squashpose::test
