// Per-frame deformer cost and recompile cost on the reference workload
// (docs/design.md §6): quad-sphere cage k = 41 (10,088 vertices), one cage layer of N
// pose instances, refinement level 3 to the limit surface.
//
// Reported as counters, never as bare times alone (these machines are shared):
//   deform_ms  pose → α → world cage positions (Rig::evaluateCage)
//   refine_ms  Refiner::evaluate of the same frame, measured in the same loop
//   deform_pct deform_ms / refine_ms · 100 — the budget is < 5 %
//   recompile_ms  Rig::recompileLayer after one instance edit (floor: < 1 ms at N = 64)
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "bench/reference_cage.h"
#include "deformer/rig.h"

namespace {

using namespace squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;
using Clock = std::chrono::steady_clock;

constexpr int kFrames = 300;

Eigen::Vector3d path(int f) {
  const double t = f / 24.0;
  return {2 * std::sin(0.9 * t), std::abs(std::sin(2.1 * t)) * 1.5, 0.3 * t};
}

// A scene with n instances at distinct frames, each a smooth bulge of the rest cage.
Scene makeScene(int n) {
  Scene s;
  s.cage = bench::makeQuadSphere(41);
  s.output.level = 3;
  s.output.limit = true;
  s.animation.fps = 24;
  s.animation.range = {1, kFrames};
  s.animation.transform.interpolation = Interpolation::Linear;
  for (int f = 1; f <= kFrames; ++f) {
    TransformKey k;
    k.frame = f;
    k.translation = path(f);
    k.rotation.eulerXyzDegrees = Eigen::Vector3d(0, 0.5 * f, 0);
    s.animation.transform.keys.push_back(k);
  }
  Layer l;
  l.name = "squash-stretch";
  l.poseSpace.features = {{FeatureKind::Position, {true, true, true}, ""},
                          {FeatureKind::Speed, {true, true, true}, ""}};
  l.lambda = 1e-9;  // many instances on one smooth path: keep Φ safely invertible
  const Points3d& rest = s.cage.restPositions;
  for (int i = 0; i < n; ++i) {
    PoseInstance inst;
    inst.name = "i" + std::to_string(i);
    inst.frame = 1 + (i * (kFrames - 1)) / std::max(1, n - 1);
    inst.kind = InstanceShape::Sculpt;
    Points3d shape = rest;
    const Eigen::RowVector3d axis(std::cos(i), std::sin(0.7 * i), std::cos(1.3 * i));
    for (Eigen::Index v = 0; v < rest.rows(); ++v) {
      const double w = rest.row(v).dot(axis);
      shape.row(v) += 0.1 * w * w * rest.row(v);
    }
    inst.shape = std::move(shape);
    l.instances.push_back(std::move(inst));
  }
  s.layers = {std::move(l)};
  return s;
}

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

void BM_DeformerVsRefine(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Scene scene = makeScene(n);
  const Rig rig = Rig::compile(scene);
  auto ws = rig.makeWorkspace();
  Points3d world(rig.cageVertexCount(), 3);
  const int outN = rig.refiner().outputVertexCount();
  Points3f pos(outN, 3), nrm(outN, 3);
  Clock::duration deform{}, refine{};
  int frame = 1;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    rig.evaluateCage(frame, *ws, world);
    const auto t1 = Clock::now();
    rig.refiner().evaluate(world, pos, nrm);
    const auto t2 = Clock::now();
    deform += t1 - t0;
    refine += t2 - t1;
    benchmark::DoNotOptimize(pos.data());
    frame = frame % kFrames + 1;
  }
  const double iters = static_cast<double>(state.iterations());
  state.counters["deform_ms"] = ms(deform) / iters;
  state.counters["refine_ms"] = ms(refine) / iters;
  state.counters["deform_pct"] = 100.0 * ms(deform) / ms(refine);
  // How many instance weights matter, on average over the shot (a Gaussian far
  // from every instance makes most of them vanish).
  Eigen::VectorXd a(rig.instanceCount(0));
  double big = 0;
  for (int f = 1; f <= kFrames; ++f) {
    rig.alphas(0, f, a);
    big += static_cast<double>((a.array().abs() > 1e-12).count());
  }
  state.counters["alpha_gt_1e-12"] = big / kFrames;
  state.counters["cage_verts"] = rig.cageVertexCount();
  state.counters["refined_verts"] = outN;
}
BENCHMARK(BM_DeformerVsRefine)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond)->UseRealTime();

// One instance re-sculpted in place, announced: what the viewer does per edit.
void BM_RecompileAfterOneEdit(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Scene scene = makeScene(n);
  RigOptions o;
  o.buildRefiner = false;  // recompileLayer never touches the refiner
  Rig rig = Rig::compile(scene, o);
  int edit = 0;
  Clock::duration total{};
  for (auto _ : state) {
    scene.layers[0].instances[static_cast<std::size_t>(edit)].shape(0, 1) += 1e-3;
    const SceneInstanceIndex edited[] = {SceneInstanceIndex(edit)};
    const auto t0 = Clock::now();
    rig.recompileLayer(scene, 0, edited);
    total += Clock::now() - t0;
    edit = (edit + 7) % n;
  }
  state.counters["recompile_ms"] = ms(total) / static_cast<double>(state.iterations());
  state.counters["instances"] = n;
}
BENCHMARK(BM_RecompileAfterOneEdit)->Arg(8)->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond)->UseRealTime();

// For comparison: the same edit without saying which instance changed, so
// every delta is recomputed.
void BM_RecompileWholeLayer(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Scene scene = makeScene(n);
  RigOptions o;
  o.buildRefiner = false;
  Rig rig = Rig::compile(scene, o);
  Clock::duration total{};
  for (auto _ : state) {
    scene.layers[0].instances[0].shape(0, 1) += 1e-3;
    const auto t0 = Clock::now();
    rig.recompileLayer(scene, 0);
    total += Clock::now() - t0;
  }
  state.counters["recompile_ms"] = ms(total) / static_cast<double>(state.iterations());
  state.counters["instances"] = n;
}
BENCHMARK(BM_RecompileWholeLayer)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
