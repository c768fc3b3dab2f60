// Bake throughput per output format (Rig::compile excluded), for the bouncing ball (assets/ball) at
// level 3 and for the reference workload of docs/design.md §6 (quad sphere 41, 8
// instances, level 3). Reported as ratios measured in the same run — each
// format's time per frame over the bare Rig::evaluate loop's (the work every
// format but CSV/PNG must do anyway) — plus frames/s, and the GLB's size
// against the OBJ sequence's for the same frames. Counters:
//   frames_per_s  baked frames per second of wall time
//   x_evaluate    time per frame / bare Rig::evaluate per frame (positions + normals)
//   x_memcpy      time per frame / memcpy of one frame's positions + normals
//   compile_s     Rig::compile, once per bake, not in the above
//   glb_MB, obj_MB, obj_over_glb   file sizes for the same frames
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <memory>
#include <map>
#include <random>

#include "bench/reference_cage.h"
#include "bake/bake.h"
#include "deformer/rig.h"
#include "scene/scene_io.h"

namespace fs = std::filesystem;
using namespace squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;
using namespace squashpose::bake;

namespace {

// The reference workload as a scene: the sphere hops along x, 8 instances
// spread over the shot, each a smooth random bulge of the sphere.
Scene referenceScene(int frames) {
  Scene s;
  s.cage = bench::makeQuadSphere(41);
  s.animation.fps = 24;
  s.animation.range = {1, frames};
  s.animation.transform.interpolation = Interpolation::Linear;
  for (int f = 1; f <= frames; ++f) {
    TransformKey k;
    k.frame = f;
    const double phase = std::fmod((f - 1) / 12.0, 1.0);
    k.translation = Eigen::Vector3d(0.1 * f, 0.5 + 4 * phase * (1 - phase), 0);
    s.animation.transform.keys.push_back(k);
  }
  Layer layer;
  layer.name = "squash-stretch";
  layer.sigma = 1.0;
  // Height, forward distance and velocity: every hop is a new pose (x grows).
  layer.poseSpace.features.push_back({FeatureKind::Position, {true, true, false}, ""});
  layer.poseSpace.features.push_back({FeatureKind::Velocity, {true, true, false}, ""});
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 8; ++i) {
    PoseInstance instance;
    instance.name = "bulge" + std::to_string(i);
    instance.frame = 1 + i * frames / 8;
    instance.kind = InstanceShape::Delta;
    const Eigen::Vector3d axis = Eigen::Vector3d(unit(random), unit(random), unit(random)).normalized();
    const Points3d& rest = s.cage.restPositions;
    instance.shape.resize(rest.rows(), 3);
    for (Eigen::Index v = 0; v < rest.rows(); ++v) {
      const double along = rest.row(v).normalized().dot(axis);
      instance.shape.row(v) = 0.2 * std::max(0.0, along) * along * rest.row(v);
    }
    layer.instances.push_back(instance);
  }
  s.layers.push_back(layer);
  s.output.level = 3;
  s.output.limit = true;
  s.output.name = "reference";
  return s;
}

struct Workload {
  std::string name;
  Scene scene;
  FrameRange frames;  ///< baked frames (pose features still span the whole shot)
};

std::vector<Workload>& workloads() {
  static std::vector<Workload> all = [] {
    std::vector<Workload> w;
    // The source tree, from this file's own path (CMake compiles it by absolute path).
    const fs::path ball = fs::path(__FILE__).parent_path().parent_path() / "assets/ball/ball.json";
    if (fs::exists(ball)) {
      Scene scene = loadScene(ball.string());
      scene.output.level = 3;
      w.push_back({"ball", scene, scene.animation.range});
    }
    // 48 frames of motion for the poses; 8 baked (an OBJ frame is ~80 MB here).
    w.push_back({"reference", referenceScene(48), {1, 8}});
    return w;
  }();
  return all;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("squashpose-bench-bake-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Seconds per frame of the bare evaluate loop (positions + normals, no files).
double evaluateSecondsPerFrame(const Scene& scene) {
  static std::map<const Scene*, double> cache;
  if (auto it = cache.find(&scene); it != cache.end()) return it->second;
  const Rig rig = Rig::compile(scene);
  auto ws = rig.makeWorkspace();
  const int n = rig.refiner().outputVertexCount();
  cage::Points3f p(n, 3), nrm(n, 3);
  const FrameRange r = rig.frames();
  rig.evaluate(r.first, *ws, p, nrm);  // warm
  const auto start = std::chrono::steady_clock::now();
  int frames = 0;
  for (int round = 0; round < 2 || frames < 8; ++round)
    for (int f = r.first; f <= std::min(r.last, r.first + 15); ++f, ++frames) rig.evaluate(f, *ws, p, nrm);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / frames;
  cache[&scene] = s;
  return s;
}

// Seconds per frame to memcpy the frame's output positions and normals: the
// physical floor of any per-frame output (docs/design.md §6).
double memcpySecondsPerFrame(const Scene& scene) {
  static std::map<const Scene*, double> cache;
  if (auto it = cache.find(&scene); it != cache.end()) return it->second;
  RigOptions options;
  options.buildRefiner = true;
  const std::size_t bytes = std::size_t(Rig::compile(scene, options).refiner().outputVertexCount()) * 24;
  std::vector<char> from(bytes, 1), to(bytes);
  const auto start = std::chrono::steady_clock::now();
  constexpr int rounds = 20;
  for (int r = 0; r < rounds; ++r) {
    std::memcpy(to.data(), from.data(), bytes);
    benchmark::DoNotOptimize(to.data());
    benchmark::ClobberMemory();
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / rounds;
  cache[&scene] = s;
  return s;
}

void BM_Bake(benchmark::State& state, int workload, std::string format) {
  Workload& w = workloads().at(workload);
  const fs::path dir = scratch(w.name + "-" + format);
  BakeOptions options;
  options.outDir = dir.string();
  options.formats = std::vector<std::string>{format};
  options.frames = w.frames;
  BakeResult result;
  double seconds = 0;
  for (auto _ : state) {
    result = bake::bake(w.scene, options);
    seconds += result.seconds - result.compileSeconds;
  }
  // Wall time without Rig::compile (done once per shot, whatever the format):
  // the bake runs on two threads, so this thread's CPU time says little.
  const double perFrame = seconds / state.iterations() / w.frames.count();
  state.counters["frames_per_s"] = 1.0 / perFrame;
  state.counters["x_evaluate"] = perFrame / evaluateSecondsPerFrame(w.scene);
  state.counters["x_memcpy"] = perFrame / memcpySecondsPerFrame(w.scene);
  state.counters["compile_s"] = result.compileSeconds;
  state.counters["MB"] = result.bytes / 1e6;
  fs::remove_all(dir);
}

// GLB vs OBJ sequence for the same frames: the blend-shape form stores the
// mesh once plus one target per instance; the sequence stores every frame.
void BM_GlbVersusObjSize(benchmark::State& state, int workload) {
  Workload& w = workloads().at(workload);
  const fs::path dir = scratch(w.name + "-sizes");
  BakeOptions options;
  options.outDir = dir.string();
  options.frames = w.frames;
  std::uint64_t glb = 0, obj = 0;
  for (auto _ : state) {
    options.formats = std::vector<std::string>{"glb"};
    glb = bake::bake(w.scene, options).bytes;
    options.formats = std::vector<std::string>{"obj"};
    obj = bake::bake(w.scene, options).bytes;
  }
  state.counters["glb_MB"] = glb / 1e6;
  state.counters["obj_MB"] = obj / 1e6;
  state.counters["obj_over_glb"] = glb ? double(obj) / glb : 0;
  state.counters["frames"] = w.frames.count();
  fs::remove_all(dir);
}

void registerBenchmarks() {
  for (int i = 0; i < static_cast<int>(workloads().size()); ++i) {
    for (const char* format : {"glb", "obj", "csv", "png"})
      benchmark::RegisterBenchmark(("bake/" + workloads()[i].name + "/" + format).c_str(), BM_Bake, i,
                                   std::string(format))
          ->Unit(benchmark::kMillisecond)
          ->Iterations(workloads()[i].name == "reference" ? 1 : 3);
    benchmark::RegisterBenchmark(("size/" + workloads()[i].name).c_str(), BM_GlbVersusObjSize, i)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  registerBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
