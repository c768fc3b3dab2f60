// The viewer's interactive paths under the machine's OpenGL (llvmpipe here):
//   BM_GrabToUpload    reference workload (docs/design.md §6: quad sphere k = 41, 8
//                      instances) at level 2: a grab-move event → sculpt delta →
//                      composed cage → refined limit surface → vertices uploaded
//                      (glFinish). grab_ms per event; x_memcpy = grab_ms over a
//                      memcpy of the same positions + normals, timed in the same loop.
//   BM_Playback/L      the same scene playing at display level L (0..3):
//                      evaluate + upload + draw a 1280x800 frame with overlays
//                      (multisampled on hardware GL, not on llvmpipe, as the
//                      viewer does). fps; shown_pct = the share of the shot's
//                      24 fps frames playback shows (the timeline keeps real
//                      time by skipping the others): 100 · min(1, fps / 24).
//   BM_PlaybackLowered/L  display level L playing under "lower level" with the
//                      moving level 1, through the timeline as the viewer plays
//                      (one scene frame per drawn frame). fps, shown_pct as above;
//                      shown_level = the level drawn while playing.
//   BM_BallEditing     the example ball (assets/ball) while grabbing, whole frames
//                      as above. fps; floor_ok = 1 when above the 30 fps floor.
// Needs a display: without DISPLAY it re-runs itself under xvfb-run.
#include <benchmark/benchmark.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bench/reference_cage.h"
#include "viewer/gl/frame_target.h"
#include "viewer/gl/gl_api.h"
#include "viewer/gl/gl_renderer.h"
#include "viewer/core/session.h"
#include "viewer/core/viewport_painter.h"

namespace {

using namespace squashpose;
using namespace squashpose::viewer;
using Clock = std::chrono::steady_clock;

constexpr int kWidth = 1280, kHeight = 800;
constexpr int kFrames = 96;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

scene::Scene referenceScene() {
  scene::Scene s;
  s.cage = bench::makeQuadSphere(41);
  s.output.level = 2;
  s.output.limit = true;
  s.animation.fps = 24;
  s.animation.range = {1, kFrames};
  s.animation.transform.interpolation = scene::Interpolation::Linear;
  for (int f = 1; f <= kFrames; ++f) {
    scene::TransformKey k;
    k.frame = f;
    const double t = f / 24.0;
    k.translation = Eigen::Vector3d(2 * std::sin(0.9 * t), 1.2 + std::abs(std::sin(2.1 * t)) * 1.5, 0.3 * t);
    s.animation.transform.keys.push_back(k);
  }
  scene::Layer l;
  l.name = "squash-stretch";
  l.poseSpace.features = {{scene::FeatureKind::Position, {true, true, true}, ""},
                          {scene::FeatureKind::Speed, {true, true, true}, ""}};
  l.lambda = 1e-9;
  const Points3d& rest = s.cage.restPositions;
  for (int i = 0; i < 8; ++i) {
    scene::PoseInstance inst;
    inst.name = "i" + std::to_string(i);
    inst.frame = 1 + i * (kFrames - 1) / 7;
    inst.kind = scene::InstanceShape::Delta;
    Points3d d = Points3d::Zero(rest.rows(), 3);
    const Eigen::RowVector3d axis(std::cos(i), std::sin(0.7 * i), std::cos(1.3 * i));
    for (Eigen::Index v = 0; v < rest.rows(); ++v) {
      const double w = rest.row(v).dot(axis);
      d.row(v) = 0.1 * w * w * rest.row(v);
    }
    inst.shape = std::move(d);
    l.instances.push_back(std::move(inst));
  }
  s.layers = {std::move(l)};
  return s;
}

/// One hidden window and GL objects for all benchmarks.
struct Gl {
  GLFWwindow* window = nullptr;
  std::unique_ptr<gl::GlRenderer> renderer;
  std::unique_ptr<gl::FrameTarget> target;
  std::string error;

  static Gl& get() {
    static Gl gl;
    return gl;
  }
  Gl() {
    if (!glfwInit()) {
      error = "no display";
      return;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    window = glfwCreateWindow(kWidth, kHeight, "bench", nullptr, nullptr);
    if (!window) {
      error = "no GL 3.3 core context";
      return;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(0);
    if (const char* missing = sqgl::loadFunctions(reinterpret_cast<sqgl::GetProcAddress>(glfwGetProcAddress))) {
      error = missing;
      return;
    }
    renderer = std::make_unique<gl::GlRenderer>();
    error = renderer->init();
    target = std::make_unique<gl::FrameTarget>();
    const char* samples = std::getenv("SQUASHPOSE_BENCH_SAMPLES");
    // As the viewer does when interactive: no multisampling on software GL.
    const int n = samples ? std::atoi(samples) : sqgl::isSoftwareRenderer() ? 0 : 4;
    if (error.empty()) error = target->resize(kWidth, kHeight, n);
  }
};

struct Editing {
  Session session;
  OrbitCamera camera;
  ViewOptions view;
  ViewportPainter painter;
  Viewport viewport{0, 0, kWidth, kHeight};
  bool ok = false;

  explicit Editing(scene::Scene scene) {
    if (std::getenv("SQUASHPOSE_BENCH_BARE")) view.grid = view.cage = view.path = false;
    ok = session.setScene(std::move(scene));
    if (!ok) return;
    camera.frame(session.view().currentBounds(), viewport.aspect());
  }
  /// Selects the points above the centre and starts a grab at the viewport centre.
  void beginGrab() {
    const Eigen::Vector3d c = session.view().currentBounds().center();
    const double top = session.view().currentBounds().max().y();
    session.sculpt().changeSelection([&](Selection& sel) {
      for (int i = 0; i < session.view().carrierPointCount(); ++i)
        if (session.view().carrierWorld()(i, 1) > c.y() + 0.8 * (top - c.y())) sel.add(std::vector<int>{i});
    });
    session.sculpt().beginTransform(TransformMode::Grab, {kWidth / 2.0, kHeight / 2.0}, camera, viewport);
  }
  void drawFrame(Gl& gl) {
    gl.target->bindForDrawing();
    gl.renderer->beginFrame(kWidth, kHeight);
    painter.paint(*gl.renderer, session, view, camera, viewport, true, true);
    gl.target->resolve();
    sqgl::glFinish();
  }
};

bool glReady(benchmark::State& state) {
  Gl& gl = Gl::get();
  if (!gl.error.empty()) {
    state.SkipWithError(gl.error.c_str());
    return false;
  }
  return true;
}

void BM_GrabToUpload(benchmark::State& state) {
  if (!glReady(state)) return;
  Gl& gl = Gl::get();
  Editing e(referenceScene());
  if (!e.ok) return state.SkipWithError(e.session.error().c_str());
  e.session.sculpt().setFrame(30);
  e.beginGrab();
  const FrameOutput& out = e.session.view().output();
  const std::size_t bytes = static_cast<std::size_t>(out.positions.size() + out.normals.size()) * sizeof(float);
  std::vector<char> a(bytes, 1), b(bytes);
  double grab = 0, evaluate = 0, upload = 0, copy = 0;
  int i = 0;
  gl.renderer->setTopology(kSlotSurface, e.session.view().triangles(), e.session.view().surfaceRevision());
  for (auto _ : state) {
    const auto t0 = Clock::now();
    e.session.sculpt().tool().setMouse({kWidth / 2.0 + 3 * (i % 20), kHeight / 2.0 - 2 * (i % 20)});
    e.session.sculpt().updateTransform();
    const auto t1 = Clock::now();
    gl.renderer->upload(kSlotSurface, out.positions, out.normals, out.positionsVersion);
    sqgl::glFinish();
    const auto t2 = Clock::now();
    std::memcpy(b.data(), a.data(), bytes);
    benchmark::DoNotOptimize(b.data());
    const auto t3 = Clock::now();
    grab += ms(t2 - t0);
    evaluate += ms(t1 - t0);
    upload += ms(t2 - t1);
    copy += ms(t3 - t2);
    ++i;
  }
  e.session.sculpt().cancelTransform();
  state.counters["grab_ms"] = grab / i;
  state.counters["evaluate_ms"] = evaluate / i;
  state.counters["upload_ms"] = upload / i;
  state.counters["x_memcpy"] = grab / std::max(copy, 1e-9);
  state.counters["vertices"] = static_cast<double>(out.positions.rows());
}

void BM_Playback(benchmark::State& state) {
  if (!glReady(state)) return;
  Gl& gl = Gl::get();
  Editing e(referenceScene());
  if (!e.ok) return state.SkipWithError(e.session.error().c_str());
  const int level = static_cast<int>(state.range(0));
  if (!e.session.view().setDisplay({level, e.session.view().display().limit}, false))
    return state.SkipWithError(e.session.error().c_str());
  int f = 0;
  const auto start = Clock::now();
  for (auto _ : state) {
    e.session.sculpt().setFrame(1 + (f++ % kFrames));
    e.session.evaluate();
    e.drawFrame(gl);
  }
  const double fps = f / std::chrono::duration<double>(Clock::now() - start).count();
  state.counters["fps"] = fps;
  state.counters["shown_pct"] = 100.0 * std::min(1.0, fps / e.session.view().timeline().fps());
  state.counters["level"] = level;
  state.counters["vertices"] = static_cast<double>(e.session.view().output().positions.rows());
}

void BM_PlaybackLowered(benchmark::State& state) {
  if (!glReady(state)) return;
  Gl& gl = Gl::get();
  Editing e(referenceScene());
  if (!e.ok) return state.SkipWithError(e.session.error().c_str());
  const int level = static_cast<int>(state.range(0));
  if (!e.session.view().setDisplay({level, e.session.view().display().limit}, false))
    return state.SkipWithError(e.session.error().c_str());
  e.session.view().setMotionPolicy(MotionPolicy::LowerLevel, 1);
  e.session.view().timeline().togglePlay();
  int f = 0;
  const auto start = Clock::now();
  for (auto _ : state) {
    e.session.sculpt().tick(1.0 / e.session.view().timeline().fps());
    e.drawFrame(gl);
    ++f;
  }
  const double fps = f / std::chrono::duration<double>(Clock::now() - start).count();
  state.counters["fps"] = fps;
  state.counters["shown_pct"] = 100.0 * std::min(1.0, fps / e.session.view().timeline().fps());
  state.counters["shown_level"] = e.session.view().shownLevel();
  e.session.view().timeline().stop();
}

void BM_BallEditing(benchmark::State& state) {
  if (!glReady(state)) return;
  Gl& gl = Gl::get();
  Session probe;
  if (!probe.open(SQUASHPOSE_SOURCE_DIR "/assets/ball/ball.json")) return state.SkipWithError(probe.error().c_str());
  Editing e(probe.document().scene());
  if (!e.ok) return state.SkipWithError(e.session.error().c_str());
  e.session.sculpt().setFrame(15);
  e.beginGrab();
  int i = 0;
  const auto start = Clock::now();
  for (auto _ : state) {
    e.session.sculpt().tool().setMouse({kWidth / 2.0 + 3 * (i % 20), kHeight / 2.0 - 2 * (i % 20)});
    e.session.sculpt().updateTransform();
    e.drawFrame(gl);
    ++i;
  }
  const double fps = i / std::chrono::duration<double>(Clock::now() - start).count();
  e.session.sculpt().cancelTransform();
  state.counters["fps"] = fps;
  state.counters["floor_ok"] = fps > 30.0 ? 1 : 0;
}

BENCHMARK(BM_GrabToUpload)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Playback)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlaybackLowered)->DenseRange(2, 3)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_BallEditing)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

int main(int argc, char** argv) {
  // A GL context needs an X display; provide one when run headless.
  if (!std::getenv("DISPLAY") && !std::getenv("SQUASHPOSE_BENCH_NO_XVFB")) {
    std::vector<char*> args;
    std::string xvfb = "xvfb-run", a = "-a", s = "-s", screen = "-screen 0 1280x1024x24";
    args = {xvfb.data(), a.data(), s.data(), screen.data()};
    std::string self = "/proc/self/exe";
    char path[4096];
    const ssize_t n = readlink(self.c_str(), path, sizeof path - 1);
    if (n > 0) {
      path[n] = '\0';
      args.push_back(path);
      for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
      args.push_back(nullptr);
      setenv("SQUASHPOSE_BENCH_NO_XVFB", "1", 1);
      execvp("xvfb-run", args.data());
    }
    std::fprintf(stderr, "bench_viewer: no DISPLAY and no xvfb-run; skipping\n");
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
