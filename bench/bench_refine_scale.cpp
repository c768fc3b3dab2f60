// How the limit refinement scales with the cage (docs/design.md §6): quad
// spheres of 10k, 40k and 160k faces (k = 41, 82, 164) at levels 2 and 3.
//
//   Scale/k:K/level:L   Refiner::evaluate with limit=true, positions + normals
//     faces, out_vertices  cage faces (6k²), refined vertices (rows of the output)
//     ms                  best per-frame time
//     ns_per_vertex       ms / out_vertices
//     peak_B_per_vertex   peak resident memory of a process that builds the
//                         Refiner and evaluates one frame (getrusage), per vertex
//     estimate_B_per_vertex  estimateRefinerBytes() per vertex: the refiner's
//                         part of `squashpose inspect`'s memory estimate
//     estimate_over_peak  estimate / measured peak (the goal: within 0.9..1.1)
//     ns_flat, peak_flat  ns_per_vertex and peak_B_per_vertex over those of the
//                         10k-face cage at the same level (the goal: within 1.3)
//     memcpy_ns_per_vertex  memcpy of the same output bytes (positions +
//                         normals, one thread), per vertex, measured right after
//     ratio_to_memcpy     ns_per_vertex / memcpy_ns_per_vertex
//     memcpy_flat         memcpy_ns_per_vertex over the 10k-face cage's: how
//                         much of ns_flat the memory system alone accounts for
//                         once the output no longer fits the cache
//
// The peak is measured in a process of its own (this executable run again with
// --peak-once k level), so that nothing an earlier case allocated counts.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "bench/peak_memory.h"
#include "bench/reference_cage.h"
#include "subdiv/refiner.h"

namespace {

using namespace squashpose;
using Clock = std::chrono::steady_clock;

constexpr int kReferenceK = 41;  // the reference cage, 10,086 faces

subdiv::RefinerOptions limitOptions(int level) { return {.level = level, .limit = true}; }

/// A frame that moves every vertex, different from the rest shape.
cage::Points3d frameCage(const cage::Points3d& rest, int frame) {
  cage::Points3d p = rest;
  p.col(1) *= 1.0 + 0.25 * std::sin(0.7 * frame);
  p.col(1).array() += 0.1 * frame;
  return p;
}

// The --peak-once mode: peak resident bytes, the estimate and the vertex count.
int peakOnce(int k, int level) {
  const cage::Cage c = bench::makeQuadSphere(k);
  const subdiv::RefinerOptions options = limitOptions(level);
  const subdiv::Refiner r(c, options);
  cage::Points3f pos(r.outputVertexCount(), 3), nrm(r.outputVertexCount(), 3);
  r.evaluate(frameCage(c.restPositions, 1), pos, nrm);
  benchmark::DoNotOptimize(pos.data());
  benchmark::DoNotOptimize(nrm.data());
  std::printf("%llu %llu %d\n", static_cast<unsigned long long>(bench::peakResidentBytes()),
              static_cast<unsigned long long>(subdiv::estimateRefinerBytes(c, options)), r.outputVertexCount());
  return 0;
}

struct PerVertex {
  double ns = 0, peak = 0, memcpyNs = 0;
};

/// Best time of copying the outputs' bytes once (one thread).
double memcpyMs(const cage::Points3f& pos, const cage::Points3f& nrm) {
  std::vector<float> dst(static_cast<std::size_t>(pos.size() + nrm.size()), 1.0f);
  double best = 1e300;
  for (int rep = 0; rep < 10; ++rep) {
    const auto t0 = Clock::now();
    std::memcpy(dst.data(), pos.data(), sizeof(float) * static_cast<std::size_t>(pos.size()));
    std::memcpy(dst.data() + pos.size(), nrm.data(), sizeof(float) * static_cast<std::size_t>(nrm.size()));
    benchmark::DoNotOptimize(dst.data());
    benchmark::ClobberMemory();
    best = std::min(best, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return best;
}

/// The reference cage's figures per level, for the flatness ratios.
std::map<int, PerVertex>& reference() {
  static std::map<int, PerVertex> r;
  return r;
}

void Scale(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0)), level = static_cast<int>(state.range(1));
  const std::vector<double> peak = bench::runSelf("--peak-once " + std::to_string(k) + " " + std::to_string(level));
  const cage::Cage c = bench::makeQuadSphere(k);
  const subdiv::Refiner r(c, limitOptions(level));
  const int vertices = r.outputVertexCount();
  cage::Points3f pos(vertices, 3), nrm(vertices, 3);
  const cage::Points3d frames[2] = {frameCage(c.restPositions, 1), frameCage(c.restPositions, 2)};
  double best = 1e300;
  int frame = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    r.evaluate(frames[frame++ % 2], pos, nrm);
    benchmark::ClobberMemory();
    best = std::min(best, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  const PerVertex here{1e6 * best / vertices, peak.at(0) / vertices, 1e6 * memcpyMs(pos, nrm) / vertices};
  if (k == kReferenceK) reference()[level] = here;
  state.counters["faces"] = c.faceCount();
  state.counters["out_vertices"] = vertices;
  state.counters["ms"] = best;
  state.counters["ns_per_vertex"] = here.ns;
  state.counters["peak_B_per_vertex"] = here.peak;
  state.counters["estimate_B_per_vertex"] = peak.at(1) / vertices;
  state.counters["estimate_over_peak"] = peak.at(1) / peak.at(0);
  state.counters["memcpy_ns_per_vertex"] = here.memcpyNs;
  state.counters["ratio_to_memcpy"] = here.ns / here.memcpyNs;
  if (const auto ref = reference().find(level); ref != reference().end()) {
    state.counters["ns_flat"] = here.ns / ref->second.ns;
    state.counters["peak_flat"] = here.peak / ref->second.peak;
    state.counters["memcpy_flat"] = here.memcpyNs / ref->second.memcpyNs;
  }
}

// The reference cage first at each level, so that the others have their ratio.
BENCHMARK(Scale)
    ->Name("Scale")
    ->ArgNames({"k", "level"})
    ->ArgsProduct({{kReferenceK, 2 * kReferenceK, 4 * kReferenceK}, {2, 3}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--peak-once") == 0) return peakOnce(std::atoi(argv[2]), std::atoi(argv[3]));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
