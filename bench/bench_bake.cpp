// Bake throughput per output format (Rig::compile excluded), for the bouncing ball (assets/ball) at
// level 3 and for the reference workload of docs/design.md §6 (quad sphere 41, 8
// instances, level 3). Reported as ratios measured in the same run — each
// format's time per frame over the bare Rig::evaluate loop's (the work every
// format but CSV/PNG must do anyway) — plus frames/s, and the GLB's size
// against the OBJ sequence's for the same frames. Counters:
// Each bake and each part of a floor is timed five times (kBestOf), each bake
// into an empty folder, and the fastest counts: the ball's bakes and floors
// last milliseconds, within the machine's noise.
//   frames_per_s  baked frames per second of wall time
//   x_evaluate    time per frame / bare Rig::evaluate per frame (positions + normals)
//   x_memcpy      time per frame / memcpy of one frame's positions + normals
//   compile_s     Rig::compile, once per bake, not in the above
//   glb_MB, obj_MB, obj_over_glb   file sizes for the same frames
// GLB only:
//   glb_x_floor   bake time / [(N+1) Refiner::evaluate of the targets + writing
//                 the GLB's bytes once to a file (temporary, fsync, rename)],
//                 the floor of any exporter of this blend-shape form
//   floor_refine_s, floor_write_s  the two parts of that floor
//   peak_MB       resident-memory high-water mark of the bake (compile included)
//                 above what the process held before it
//   peak_over_glb peak_MB / the GLB's size
//   compile_peak_MB  the same high-water mark for Rig::compile alone
//   export_peak_MB   and for the GLB's writing alone (writeGlbFile, Rig compiled)
// OBJ only:
//   obj_MB_per_s      OBJ text written per second (evaluation, formatting, files)
//   to_chars_MB_per_s the same numbers (positions, normals, face indices of the
//                     same frames) put through std::to_chars on as many threads,
//                     nothing else: the speed of formatting the bytes
//   obj_x_to_chars    to_chars_MB_per_s / obj_MB_per_s
#include <benchmark/benchmark.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <map>
#include <random>
#include <string>

#include "bench/reference_cage.h"
#include "bake/bake.h"
#include "bake/export_glb.h"
#include "deformer/shot_samples.h"
#include "base/file_io.h"
#include "base/parallel.h"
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
    const fs::path ball = fs::path(SQUASHPOSE_SOURCE_DIR) / "assets/ball/ball.json";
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

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

RigOptions refinerOptions(const Scene& scene, const BakeOptions& bakeOptions) {
  RigOptions options;
  options.buildRefiner = true;
  options.level = bakeOptions.level.value_or(scene.output.level);
  options.limit = bakeOptions.limit.value_or(scene.output.limit);
  return options;
}

// Rounds of a floor's measurement, of which the fastest counts.
constexpr int kBestOf = 5;

// The GLB floor: the (N+1) refinements the blend-shape form needs (the rest
// cage and every target's cage) and writing its bytes once.
struct GlbFloor {
  double refineSeconds = 0;
  double writeSeconds = 0;
  long compilePeakKb = 0;  ///< of Rig::compile alone
  long exportPeakKb = 0;   ///< of writeGlbFile alone, the Rig compiled
};

long residentKb(const char* key);
bool resetPeakResident();

GlbFloor glbFloor(const Workload& w, const fs::path& dir, std::uint64_t glbBytes) {
  GlbFloor floor;
  resetPeakResident();
  const long before = residentKb("VmRSS");
  const Rig rig = Rig::compile(w.scene, refinerOptions(w.scene, BakeOptions{}));
  floor.compilePeakKb = residentKb("VmHWM") - before;
  const GlbPlan plan = planGlb(rig, w.frames, !w.scene.animation.perVertex.empty());
  const subdiv::Refiner& refiner = rig.refiner();
  const int n = refiner.outputVertexCount();
  cage::Points3f p(n, 3), nrm(n, 3);
  const Points3d& rest = w.scene.cage.restPositions;
  refiner.evaluate(rest, p, nrm);  // warm
  // Both parts are the best of several rounds, as the bake is the best of its
  // iterations: for the ball the floor is a few milliseconds, within the
  // machine's noise.
  floor.refineSeconds = 1e300;
  for (int round = 0; round < kBestOf; ++round) {
    const auto start = Clock::now();
    for (int t = 0; t <= plan.instanceTargets + plan.frameTargets; ++t) refiner.evaluate(rest, p, nrm);
    floor.refineSeconds = std::min(floor.refineSeconds, secondsSince(start));
  }
  const std::string bytes(glbBytes, '\1');
  floor.writeSeconds = 1e300;
  for (int round = 0; round < kBestOf; ++round) {
    const auto writeStart = Clock::now();
    writeFileAtomically((dir / "floor.glb").string(), bytes);
    floor.writeSeconds = std::min(floor.writeSeconds, secondsSince(writeStart));
    fs::remove(dir / "floor.glb");
  }

  const deformer::ShotSamples samples = deformer::sampleShot(rig, w.frames);
  GlbOptions glbOptions;
  glbOptions.restCage = &rest;
  glbOptions.perVertexFrames = !w.scene.animation.perVertex.empty();
  resetPeakResident();
  const long beforeExport = residentKb("VmRSS");
  writeGlbFile(rig, samples, glbOptions, (dir / "export.glb").string());
  floor.exportPeakKb = residentKb("VmHWM") - beforeExport;
  fs::remove(dir / "export.glb");
  return floor;
}

// Seconds to put one OBJ sequence's numbers — every frame's positions and
// normals and the face indices — through std::to_chars on `threads` threads,
// into a buffer reused per thread: formatting and nothing else.
double toCharsSeconds(const Workload& w, int threads, std::uint64_t& bytes) {
  const Rig rig = Rig::compile(w.scene, refinerOptions(w.scene, BakeOptions{}));
  const subdiv::Refiner& refiner = rig.refiner();
  const int n = refiner.outputVertexCount();
  const int frameCount = w.frames.count();
  std::vector<cage::Points3f> positions(frameCount, cage::Points3f(n, 3)), normals(frameCount, cage::Points3f(n, 3));
  auto ws = rig.makeWorkspace();
  for (int k = 0; k < frameCount; ++k) rig.evaluate(w.frames.first + k, *ws, positions[k], normals[k]);
  const std::vector<int>& faces = refiner.outputFaceIndices();
  std::vector<std::uint64_t> sizes(frameCount, 0);
  auto format = [&](std::vector<char>& buffer, int k) {
    char* out = buffer.data();
    for (const cage::Points3f* rows : {&positions[k], &normals[k]})
      for (Eigen::Index i = 0; i < rows->size(); ++i) {
        out = std::to_chars(out, out + 16, rows->data()[i]).ptr;
        *out++ = ' ';
      }
    for (int index : faces) {
      out = std::to_chars(out, out + 12, index + 1).ptr;
      *out++ = ' ';
    }
    sizes[k] = static_cast<std::uint64_t>(out - buffer.data());
    benchmark::DoNotOptimize(buffer.data());
  };
  // One buffer per thread, its pages touched before the timing.
  const std::size_t bound = std::size_t(n) * 6 * 17 + faces.size() * 13;
  std::vector<std::vector<char>> buffers(threads, std::vector<char>(bound, 0));
  std::atomic<int> nextBuffer{0};
  auto takeBuffer = [&]() -> std::vector<char>& { return buffers[nextBuffer++ % threads]; };
  auto formatInto = [&](std::vector<char>* buffer, int k) { format(*buffer, k); };
  auto makeState = [&] { return &takeBuffer(); };
  parallelFor(frameCount, threads, makeState, formatInto);  // warm: caches, the library's tables
  double seconds = 1e300;                                   // the best of kBestOf rounds, as for the GLB floor
  for (int round = 0; round < kBestOf; ++round) {
    nextBuffer = 0;
    const auto start = Clock::now();
    parallelFor(frameCount, threads, makeState, formatInto);
    seconds = std::min(seconds, secondsSince(start));
  }
  bytes = 0;
  for (std::uint64_t size : sizes) bytes += size;
  return seconds;
}

// Resident memory (kB) from /proc/self/status: `key` is "VmRSS" or "VmHWM".
long residentKb(const char* key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::string prefix = std::string(key) + ":";
  while (std::getline(status, line))
    if (line.rfind(prefix, 0) == 0) return std::stol(line.substr(prefix.size()));
  return -1;
}

// Resets VmHWM to the current resident size (Linux: clear_refs 5), so the
// high-water mark that follows is the bake's own.
bool resetPeakResident() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

void BM_Bake(benchmark::State& state, int workload, std::string format) {
  Workload& w = workloads().at(workload);
  const fs::path dir = scratch(w.name + "-" + format);
  BakeOptions options;
  options.outDir = dir.string();
  options.formats = std::vector<std::string>{format};
  options.frames = w.frames;
  BakeResult result;
  double best = 1e300;
  long peakKb = 0;
  for (auto _ : state) {
    // Each bake writes into an empty folder, as the floors do: replacing the
    // previous iteration's files would add the file system's freeing of them
    // (milliseconds for a few MB here), which is not writing.
    state.PauseTiming();
    fs::remove_all(dir);
    fs::create_directories(dir);
    state.ResumeTiming();
    const bool peakKnown = resetPeakResident();
    const long before = residentKb("VmRSS");
    result = bake::bake(w.scene, options);
    best = std::min(best, result.seconds - result.compileSeconds);
    if (peakKnown) peakKb = std::max(peakKb, residentKb("VmHWM") - before);
  }
  // Wall time without Rig::compile (done once per shot, whatever the format),
  // the fastest of the iterations: the bake runs on two threads, so this
  // thread's CPU time says little.
  const double perBake = best;
  const double perFrame = perBake / w.frames.count();
  state.counters["frames_per_s"] = 1.0 / perFrame;
  state.counters["x_evaluate"] = perFrame / evaluateSecondsPerFrame(w.scene);
  state.counters["x_memcpy"] = perFrame / memcpySecondsPerFrame(w.scene);
  state.counters["compile_s"] = result.compileSeconds;
  state.counters["MB"] = result.bytes / 1e6;
  if (format == "glb") {
    const GlbFloor floor = glbFloor(w, dir, result.bytes);
    state.counters["floor_refine_s"] = floor.refineSeconds;
    state.counters["floor_write_s"] = floor.writeSeconds;
    state.counters["glb_x_floor"] = perBake / (floor.refineSeconds + floor.writeSeconds);
    state.counters["peak_MB"] = peakKb / 1e3;
    state.counters["peak_over_glb"] = peakKb * 1e3 / static_cast<double>(result.bytes);
    state.counters["compile_peak_MB"] = floor.compilePeakKb / 1e3;
    state.counters["export_peak_MB"] = floor.exportPeakKb / 1e3;
  }
  if (format == "obj") {
    std::uint64_t numberBytes = 0;
    const double formatSeconds = toCharsSeconds(w, options.threads, numberBytes);
    const double objRate = result.bytes / 1e6 / perBake;
    const double toCharsRate = numberBytes / 1e6 / formatSeconds;
    state.counters["obj_MB_per_s"] = objRate;
    state.counters["to_chars_MB_per_s"] = toCharsRate;
    state.counters["obj_x_to_chars"] = toCharsRate / objRate;
  }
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
          ->Iterations(kBestOf);  // the fastest counts (BM_Bake)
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
