// Per-frame refinement on the reference workload (docs/design.md §6): quad sphere
// k = 41, level 3 (645,506 output vertices), a cage that moves every frame.
//
// Every figure comes with the baselines measured in the same process, because
// these machines are shared and noisy: a bare time means little, a ratio to the
// memcpy floor or to OpenSubdiv's own evaluators measured a moment earlier
// means a lot. Times are the best of the repetitions (the least disturbed).
//
//   Evaluate/limit, Evaluate/refined   Refiner::evaluate, positions + normals
//     ms                 best per-frame time
//     ms_mean            mean per-frame time
//     memcpy_ms          memcpy of the same output bytes (positions + normals), one thread
//     ratio_to_memcpy    ms / memcpy_ms
//     floor_ms           the design's floor: read the per-frame tables once
//                        (Refiner::frameBytes()) and write the output once, on
//                        the Refiner's threads, with no arithmetic
//     ratio_to_floor     ms / floor_ms
//     scatter_floor_ms   the same floor with the output written row by row in
//                        the order the grids write it (by cage face, then along
//                        the face: Refiner::outputVertexSamples() sorted), into
//                        OpenSubdiv's vertex order, which the output keeps
//     ratio_to_scatter_floor  ms / scatter_floor_ms
//     frame_MB           Refiner::frameBytes(): what evaluate() reads per frame
//                        besides the cage (table_MB also holds the output faces
//                        and the limit patches, which evaluate() does not read)
//     blender_ms, x_blender  when Blender is installed (bench/blender_subsurf.py,
//                        limit only): its time per frame for 8 keyed shape keys
//                        and a Subdivision Surface modifier at the level, and
//                        blender_ms / ms (SQUASHPOSE_BENCH_BLENDER=0 skips it)
//     evalstencils_ms    Far::StencilTable + Osd::CpuEvaluator::EvalStencils, positions only
//     ratio_to_evalstencils  ms / evalstencils_ms (below 1: faster than OpenSubdiv's path)
//     primvar_ms         Far::PrimvarRefiner level by level, positions only
//     setup_ms, table_MB one-time construction cost and Refiner::tableBytes()
//   Setup/limit, Setup/refined   Refiner construction, side by side with
//     OpenSubdiv's own set-up for the same cage and options, in the same run,
//     each set-up in a process of its own (this executable run again with
//     --setup-once), as a bake, `inspect` or the viewer pays it: in one
//     process a set-up finds the memory an earlier one freed already mapped,
//     and on a virtual machine page faults are most of a set-up's time.
//     ms                 best construction time of ours
//     osd_ms             best of OpenSubdiv's (alternating with ours): limit — TopologyRefinerFactory +
//                        RefineAdaptive + PatchTableFactory (isolation 6, Gregory
//                        end caps, double) and TopologyRefinerFactory +
//                        RefineUniform(L) for the level-L vertices; refined —
//                        TopologyRefinerFactory + RefineUniform(L) +
//                        StencilTableFactory
//     x_osd              ms / osd_ms (the goal: at most 2)
//   Threads/limit, Threads/refined   the same evaluate() on a 1-thread and a
//     2-thread Refiner, alternating four frames at a time: ms_1, ms_2
//     (best), speedup = ms_1 / ms_2
//   Kernels/limit, Kernels/refined   the same evaluate() with each build of
//     the grid kernels this CPU runs, alternating four frames at a time:
//     ms_baseline, ms_avx2, ms_avx512 (best), and x_<build> = ms_baseline /
//     ms_<build>. The label of every row names the build evaluate() uses by
//     default.
//   Baseline/*           the baselines on their own
#include <benchmark/benchmark.h>

#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>
#include <opensubdiv/osd/bufferDescriptor.h>
#include <opensubdiv/osd/cpuEvaluator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "base/parallel.h"
#include "bench/blender_subsurf.h"
#include "bench/peak_memory.h"
#include "bench/reference_cage.h"
#include "subdiv/refiner.h"
#include "subdiv/refiner_tables.h"

namespace {

namespace Osd = OpenSubdiv::OPENSUBDIV_VERSION;
using namespace squashpose;
using Clock = std::chrono::steady_clock;

constexpr int kSphereK = 41;
constexpr int kLevel = 3;
constexpr int kFrames = 8;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

template <class F>
double bestMs(F&& f, int reps) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, msSince(t0));
  }
  return best;
}

/// Squash and stretch along y, volume kept, different every frame.
cage::Points3d frameCage(const cage::Points3d& rest, int frame) {
  const double s = 1.0 + 0.25 * std::sin(0.7 * frame);
  const double side = 1.0 / std::sqrt(s);
  cage::Points3d p = rest;
  p.col(0) *= side;
  p.col(1) *= s;
  p.col(2) *= side;
  p.col(1).array() += 0.1 * frame;
  return p;
}

std::unique_ptr<Osd::Far::TopologyRefiner> uniformRefiner(const cage::Cage& c, int level) {
  using namespace Osd;
  Far::TopologyDescriptor d;
  d.numVertices = c.vertexCount();
  d.numFaces = c.faceCount();
  d.numVertsPerFace = c.faceVertexCounts.data();
  d.vertIndicesPerFace = c.faceVertexIndices.data();
  Sdc::Options so;
  so.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  std::unique_ptr<Far::TopologyRefiner> r(Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create(
      d, Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Options(Sdc::SCHEME_CATMARK, so)));
  r->RefineUniform(Far::TopologyRefiner::UniformOptions(level));
  return r;
}

struct FloatVertex {
  float p[3];
  void Clear() { p[0] = p[1] = p[2] = 0.0f; }
  void AddWithWeight(const FloatVertex& s, float w) {
    p[0] += w * s.p[0];
    p[1] += w * s.p[1];
    p[2] += w * s.p[2];
  }
};

/// The output rows by cage face, then row by row along the face, as the grid
/// kernels reach them.
std::vector<int> orderOfTheGrids(const subdiv::Refiner& r) {
  const std::vector<subdiv::SurfaceSample> samples = r.outputVertexSamples();
  std::vector<int> order(samples.size());
  for (std::size_t v = 0; v < order.size(); ++v) order[v] = static_cast<int>(v);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const subdiv::SurfaceSample &x = samples[static_cast<std::size_t>(a)], &y = samples[static_cast<std::size_t>(b)];
    if (x.face != y.face) return static_cast<unsigned>(x.face) < static_cast<unsigned>(y.face);  // -1 last
    return x.v != y.v ? x.v < y.v : x.u < y.u;
  });
  return order;
}

// Everything built once for the whole run.
struct Workload {
  cage::Cage cage = bench::makeQuadSphere(kSphereK);
  std::vector<cage::Points3d> frames;
  std::vector<std::vector<float>> framesFloat;
  std::unique_ptr<subdiv::Refiner> limit, refined;
  std::unique_ptr<subdiv::Refiner> limitOneThread, refinedOneThread;
  std::vector<std::uint64_t> frameTables;  ///< as many bytes as the larger Refiner's frameBytes()
  std::vector<int> gridOrder;              ///< output rows in the order the grid kernels write them
  ThreadPool floorPool{subdiv::RefinerOptions{}.threads};
  double limitSetupMs = 0, refinedSetupMs = 0;
  cage::Points3f pos, nrm;
  std::vector<float> copyDst;

  std::unique_ptr<Osd::Far::TopologyRefiner> uniform;
  std::unique_ptr<const Osd::Far::StencilTable> flat;
  std::vector<float> stencilDst;
  std::vector<std::vector<FloatVertex>> levels;

  Workload() {
    for (int f = 0; f < kFrames; ++f) {
      frames.push_back(frameCage(cage.restPositions, f));
      std::vector<float> ff(static_cast<std::size_t>(frames.back().size()));
      for (std::size_t i = 0; i < ff.size(); ++i) ff[i] = static_cast<float>(frames.back().data()[i]);
      framesFloat.push_back(std::move(ff));
    }
    auto t0 = Clock::now();
    limit = std::make_unique<subdiv::Refiner>(cage, subdiv::RefinerOptions{.level = kLevel, .limit = true});
    limitSetupMs = msSince(t0);
    t0 = Clock::now();
    refined = std::make_unique<subdiv::Refiner>(cage, subdiv::RefinerOptions{.level = kLevel, .limit = false});
    refinedSetupMs = msSince(t0);
    limitOneThread =
        std::make_unique<subdiv::Refiner>(cage, subdiv::RefinerOptions{.level = kLevel, .limit = true, .threads = 1});
    refinedOneThread =
        std::make_unique<subdiv::Refiner>(cage, subdiv::RefinerOptions{.level = kLevel, .limit = false, .threads = 1});
    frameTables.assign(std::max(limit->frameBytes(), refined->frameBytes()) / sizeof(std::uint64_t), 1);
    gridOrder = orderOfTheGrids(*limit);
    pos.resize(limit->outputVertexCount(), 3);
    nrm.resize(limit->outputVertexCount(), 3);
    pos.setZero();
    nrm.setZero();
    copyDst.assign(static_cast<std::size_t>(pos.size() + nrm.size()), 1.0f);

    uniform = uniformRefiner(cage, kLevel);
    Osd::Far::StencilTableFactory::Options so;
    so.generateIntermediateLevels = false;
    so.factorizeIntermediateLevels = true;
    so.generateOffsets = true;
    flat.reset(Osd::Far::StencilTableFactory::Create(*uniform, so));
    stencilDst.assign(static_cast<std::size_t>(flat->GetNumStencils()) * 3, 0.0f);
    for (int l = 0; l <= kLevel; ++l) levels.emplace_back(uniform->GetLevel(l).GetNumVertices());
  }

  void memcpyOutput() {
    std::memcpy(copyDst.data(), pos.data(), sizeof(float) * pos.size());
    std::memcpy(copyDst.data() + pos.size(), nrm.data(), sizeof(float) * nrm.size());
    benchmark::DoNotOptimize(copyDst.data());
    benchmark::ClobberMemory();
  }
  // The floor of a design that reads its tables once and writes its output
  // once: each thread streams its share of the tables and fills its share of
  // the output, with nothing computed between.
  void tablesAndOutput(std::size_t tableWords) {
    auto share = [&](int t) {
      const int n = floorPool.size();
      const std::size_t w0 = tableWords * t / n, w1 = tableWords * (t + 1) / n;
      std::uint64_t sum = 0;
      for (std::size_t i = w0; i < w1; ++i) sum += frameTables[i];
      const std::size_t f0 = copyDst.size() * t / n, f1 = copyDst.size() * (t + 1) / n;
      std::fill(copyDst.begin() + static_cast<std::ptrdiff_t>(f0), copyDst.begin() + static_cast<std::ptrdiff_t>(f1),
                static_cast<float>(sum & 1));
    };
    floorPool.run(share);
    benchmark::DoNotOptimize(copyDst.data());
    benchmark::ClobberMemory();
  }
  // The floor above with the output's rows written one by one, in the order
  // the grids write them.
  void tablesAndScatteredOutput(std::size_t tableWords) {
    auto share = [&](int t) {
      const int n = floorPool.size();
      const std::size_t w0 = tableWords * t / n, w1 = tableWords * (t + 1) / n;
      std::uint64_t sum = 0;
      for (std::size_t i = w0; i < w1; ++i) sum += frameTables[i];
      const float value = static_cast<float>(sum & 1);
      const std::size_t r0 = gridOrder.size() * t / n, r1 = gridOrder.size() * (t + 1) / n;
      for (std::size_t i = r0; i < r1; ++i) {
        float* p = pos.data() + 3 * static_cast<std::ptrdiff_t>(gridOrder[i]);
        float* q = nrm.data() + 3 * static_cast<std::ptrdiff_t>(gridOrder[i]);
        p[0] = p[1] = p[2] = value;
        q[0] = q[1] = q[2] = value;
      }
    };
    floorPool.run(share);
    benchmark::DoNotOptimize(pos.data());
    benchmark::DoNotOptimize(nrm.data());
    benchmark::ClobberMemory();
  }
  void evalStencils(int frame) {
    const Osd::Osd::BufferDescriptor desc(0, 3, 3);
    Osd::Osd::CpuEvaluator::EvalStencils(framesFloat[frame % kFrames].data(), desc, stencilDst.data(), desc,
                                         flat->GetSizes().data(), flat->GetOffsets().data(),
                                         flat->GetControlIndices().data(), flat->GetWeights().data(), 0,
                                         flat->GetNumStencils());
    benchmark::DoNotOptimize(stencilDst.data());
    benchmark::ClobberMemory();
  }
  void primvar(int frame) {
    const float* src = framesFloat[frame % kFrames].data();
    for (std::size_t v = 0; v < levels[0].size(); ++v)
      for (int c = 0; c < 3; ++c) levels[0][v].p[c] = src[3 * v + c];
    Osd::Far::PrimvarRefiner pr(*uniform);
    for (int l = 1; l <= kLevel; ++l) {
      FloatVertex* s = levels[l - 1].data();
      FloatVertex* d = levels[l].data();
      pr.Interpolate(l, s, d);
    }
    benchmark::DoNotOptimize(levels[kLevel].data());
    benchmark::ClobberMemory();
  }
};

Workload& workload() {
  static Workload w;
  return w;
}

/// Blender on the same workload, measured once per run (about 20 s).
const std::optional<double>& blenderMs() {
  static const std::optional<double> ms = bench::blenderSubsurfMsPerFrame(kSphereK, kLevel, kFrames, 48);
  return ms;
}

void Evaluate(benchmark::State& state, bool limit) {
  Workload& w = workload();
  const subdiv::Refiner& r = limit ? *w.limit : *w.refined;
  int frame = 0;
  double best = 1e300, sum = 0;
  long long n = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    r.evaluate(w.frames[frame++ % kFrames], w.pos, w.nrm);
    benchmark::ClobberMemory();
    const double ms = msSince(t0);
    best = std::min(best, ms);
    sum += ms;
    ++n;
  }
  // Baselines, measured now, in this process, on the same data sizes.
  const double memcpyMs = bestMs([&] { w.memcpyOutput(); }, 30);
  const std::size_t tableWords = r.frameBytes() / sizeof(std::uint64_t);
  const double floorMs = bestMs([&] { w.tablesAndOutput(tableWords); }, 30);
  const double scatterFloorMs = bestMs([&] { w.tablesAndScatteredOutput(tableWords); }, 30);
  int f = 0;
  const double stencilMs = bestMs([&] { w.evalStencils(f++); }, 8);
  const double primvarMs = bestMs([&] { w.primvar(f++); }, 8);
  state.counters["ms"] = best;
  state.counters["ms_mean"] = n ? sum / n : 0.0;
  state.counters["memcpy_ms"] = memcpyMs;
  state.counters["ratio_to_memcpy"] = best / memcpyMs;
  state.counters["floor_ms"] = floorMs;
  state.counters["ratio_to_floor"] = best / floorMs;
  state.counters["scatter_floor_ms"] = scatterFloorMs;
  state.counters["ratio_to_scatter_floor"] = best / scatterFloorMs;
  state.counters["frame_MB"] = static_cast<double>(r.frameBytes()) / 1e6;
  if (limit && blenderMs()) {
    state.counters["blender_ms"] = *blenderMs();
    state.counters["x_blender"] = *blenderMs() / best;
  }
  state.counters["evalstencils_ms"] = stencilMs;
  state.counters["ratio_to_evalstencils"] = best / stencilMs;
  state.counters["primvar_ms"] = primvarMs;
  state.counters["ratio_to_primvar"] = best / primvarMs;
  state.counters["setup_ms"] = limit ? w.limitSetupMs : w.refinedSetupMs;
  state.counters["table_MB"] = static_cast<double>(r.tableBytes()) / 1e6;
  state.counters["out_vertices"] = r.outputVertexCount();
  state.SetLabel(subdiv::detail::gridKernelName(subdiv::detail::gridKernel()));
}

void EvaluateLimit(benchmark::State& s) { Evaluate(s, true); }
void EvaluateRefined(benchmark::State& s) { Evaluate(s, false); }

// The pairs below alternate so that each side meets the same load, a few
// frames of one side at a time: a two-thread frame right after a one-thread
// one took 0.4 ms longer than back to back (docs/design.md §6.2).
constexpr int kTurn = 4;

/// kTurn frames of `r`, the best of them into `best`.
void takeTurn(const subdiv::Refiner& r, Workload& w, int& frame, double& best) {
  for (int i = 0; i < kTurn; ++i) {
    const auto t0 = Clock::now();
    r.evaluate(w.frames[frame++ % kFrames], w.pos, w.nrm);
    benchmark::ClobberMemory();
    best = std::min(best, msSince(t0));
  }
}

// One thread against two.
void Threads(benchmark::State& state, bool limit) {
  Workload& w = workload();
  const subdiv::Refiner& one = limit ? *w.limitOneThread : *w.refinedOneThread;
  const subdiv::Refiner& two = limit ? *w.limit : *w.refined;
  int frame = 0;
  double best1 = 1e300, best2 = 1e300;
  for (auto _ : state) {
    takeTurn(one, w, frame, best1);
    takeTurn(two, w, frame, best2);
  }
  state.counters["ms_1"] = best1;
  state.counters["ms_2"] = best2;
  state.counters["speedup"] = best1 / best2;
}

void ThreadsLimit(benchmark::State& s) { Threads(s, true); }
void ThreadsRefined(benchmark::State& s) { Threads(s, false); }

// Each build of the grid kernels in turn.
void Kernels(benchmark::State& state, bool limit) {
  namespace sd = subdiv::detail;
  Workload& w = workload();
  const subdiv::Refiner& r = limit ? *w.limit : *w.refined;
  const sd::GridKernel chosen = sd::gridKernel();
  std::vector<std::pair<sd::GridKernel, double>> best;
  for (const sd::GridKernelName& k : sd::kGridKernelNames)
    if (sd::gridKernelRuns(k.kernel)) best.emplace_back(k.kernel, 1e300);
  int frame = 0;
  for (auto _ : state)
    for (auto& [kernel, ms] : best) {
      sd::useGridKernel(kernel);
      takeTurn(r, w, frame, ms);
    }
  sd::useGridKernel(chosen);
  for (const auto& [kernel, ms] : best) {
    state.counters[std::string("ms_") + sd::gridKernelName(kernel)] = ms;
    state.counters[std::string("x_") + sd::gridKernelName(kernel)] = best.front().second / ms;
  }
  state.SetLabel(sd::gridKernelName(chosen));
}

void KernelsLimit(benchmark::State& s) { Kernels(s, true); }
void KernelsRefined(benchmark::State& s) { Kernels(s, false); }

void BaselineMemcpy(benchmark::State& state) {
  Workload& w = workload();
  for (auto _ : state) w.memcpyOutput();
  state.counters["MB"] = static_cast<double>(sizeof(float) * (w.pos.size() + w.nrm.size())) / 1e6;
}

void BaselineEvalStencils(benchmark::State& state) {
  Workload& w = workload();
  int f = 0;
  for (auto _ : state) w.evalStencils(f++);
  state.counters["stencil_entries"] = static_cast<double>(w.flat->GetControlIndices().size());
}

void BaselinePrimvarRefiner(benchmark::State& state) {
  Workload& w = workload();
  int f = 0;
  for (auto _ : state) w.primvar(f++);
}

std::unique_ptr<Osd::Far::TopologyRefiner> cageRefiner(const cage::Cage& c) {
  using namespace Osd;
  Far::TopologyDescriptor d;
  d.numVertices = c.vertexCount();
  d.numFaces = c.faceCount();
  d.numVertsPerFace = c.faceVertexCounts.data();
  d.vertIndicesPerFace = c.faceVertexIndices.data();
  Sdc::Options so;
  so.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  return std::unique_ptr<Far::TopologyRefiner>(Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create(
      d, Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Options(Sdc::SCHEME_CATMARK, so)));
}

// OpenSubdiv's own set-up for the output Refiner builds (see the header).
std::size_t osdSetup(const cage::Cage& c, bool limit) {
  using namespace Osd;
  std::size_t size = 0;
  if (limit) {
    std::unique_ptr<Far::TopologyRefiner> adaptive = cageRefiner(c);
    Far::PatchTableFactory::Options po(6);
    po.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
    po.useInfSharpPatch = true;
    po.generateLegacySharpCornerPatches = false;
    po.generateVaryingTables = false;
    po.SetPatchPrecision<double>();
    adaptive->RefineAdaptive(po.GetRefineAdaptiveOptions());
    std::unique_ptr<Far::PatchTable> patches(Far::PatchTableFactory::Create(*adaptive, po));
    size += static_cast<std::size_t>(patches->GetNumPatchesTotal());
  }
  std::unique_ptr<Far::TopologyRefiner> uniform = cageRefiner(c);
  uniform->RefineUniform(Far::TopologyRefiner::UniformOptions(kLevel));
  size += static_cast<std::size_t>(uniform->GetNumVerticesTotal());
  if (!limit) {
    Far::StencilTableFactory::Options so;
    so.generateIntermediateLevels = false;
    so.factorizeIntermediateLevels = true;
    so.generateOffsets = true;
    std::unique_ptr<const Far::StencilTable> stencils(Far::StencilTableFactory::Create(*uniform, so));
    size += static_cast<std::size_t>(stencils->GetNumStencils());
  }
  return size;
}

// One set-up in this process, timed: ours (a Refiner) or OpenSubdiv's.
double setupOnceMs(bool ours, bool limit) {
  const cage::Cage c = bench::makeQuadSphere(kSphereK);
  const auto t0 = Clock::now();
  if (ours) {
    subdiv::Refiner r(c, {.level = kLevel, .limit = limit});
    benchmark::DoNotOptimize(r.tableBytes());
  } else {
    benchmark::DoNotOptimize(osdSetup(c, limit));
  }
  return msSince(t0);
}

// The same in a new process of this executable (its --setup-once mode).
double freshSetupMs(bool ours, bool limit) {
  return bench::runSelf(std::string("--setup-once ") + (ours ? "ours" : "osd") + " " + (limit ? "limit" : "refined"))
      .front();
}

void Setup(benchmark::State& state, bool limit) {
  double best = 1e300, osdBest = 1e300;
  for (auto _ : state) {  // alternating, so both meet the machine in the same moods
    best = std::min(best, freshSetupMs(true, limit));
    osdBest = std::min(osdBest, freshSetupMs(false, limit));
  }
  Workload& w = workload();
  state.counters["ms"] = best;
  state.counters["osd_ms"] = osdBest;
  state.counters["x_osd"] = best / osdBest;
  state.counters["table_MB"] = static_cast<double>((limit ? w.limit : w.refined)->tableBytes()) / 1e6;
}

void SetupLimit(benchmark::State& s) { Setup(s, true); }
void SetupRefined(benchmark::State& s) { Setup(s, false); }

BENCHMARK(EvaluateLimit)->Name("Evaluate/limit")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(EvaluateRefined)->Name("Evaluate/refined")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(ThreadsLimit)->Name("Threads/limit")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(ThreadsRefined)->Name("Threads/refined")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(KernelsLimit)->Name("Kernels/limit")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(KernelsRefined)->Name("Kernels/refined")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BaselineMemcpy)->Name("Baseline/memcpy")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BaselineEvalStencils)->Name("Baseline/EvalStencils")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BaselinePrimvarRefiner)->Name("Baseline/PrimvarRefiner")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(SetupLimit)->Name("Setup/limit")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(SetupRefined)->Name("Setup/refined")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--setup-once") == 0) {
    std::printf("%.6f\n", setupOnceMs(std::strcmp(argv[2], "ours") == 0, std::strcmp(argv[3], "limit") == 0));
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
