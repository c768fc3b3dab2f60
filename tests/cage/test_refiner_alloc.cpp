// Refiner::evaluate allocates nothing: every global operator new is counted
// while it runs (the replacement below applies to the whole executable, which
// is why this suite is alone in its file).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "cage/refiner.h"
#include "test_refiner_support.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace squashpose::testing {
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
        cage::Refiner r(cg, {.level = 2, .limit = limit, .threads = threads});
        cage::Points3f pos(r.outputVertexCount(), 3), nrm(r.outputVertexCount(), 3);
        cage::Points3d cagePos = cg.restPositions * 1.1;
        r.evaluate(cagePos, pos, nrm);  // warm: first use of the workers
        g_allocations = 0;
        g_counting = true;
        for (int f = 0; f < 3; ++f) {
          cagePos.col(1) *= 1.01;
          r.evaluate(cagePos, pos, nrm);
        }
        g_counting = false;
        EXPECT_EQ(g_allocations.load(), 0) << nc.name << " limit " << limit << " threads " << threads;
      }
    }
  }
}

}  // namespace
}  // namespace squashpose::testing
