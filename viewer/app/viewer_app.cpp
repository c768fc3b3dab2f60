#include "viewer/app/viewer_app.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "base/error.h"
#include "base/staging_folder.h"
#include "viewer/app/key_map.h"
#include "viewer/gl/gl_api.h"
#include "base/png_file.h"

namespace squashpose::viewer {

namespace {
ViewerApp* appOf(GLFWwindow* w) { return static_cast<ViewerApp*>(glfwGetWindowUserPointer(w)); }
constexpr double kAutosaveSeconds = 60.0;

// --test-stop-in-save: the step of the saves at which the process stops, and
// how many steps the saves have reached so far.
int stopAtSaveStep = -1;
int saveStepsReached = 0;
void stopAtStep(StagingStep) {
  if (saveStepsReached++ == stopAtSaveStep) ::raise(SIGSTOP);
}
}  // namespace

ViewerApp::ViewerApp(const AppOptions& options) : options_(options), controller_(session_, camera_, view_) {
  view_.ghosts = options.ghosts;
  if (options.sideBySide) view_.comparison = Comparison::SideBySide;
  if (options.testHooks) panels_.setHooks(&widgetHooks_);
  camera_.yaw = 0.45;
  camera_.pitch = 0.22;
}

ViewerApp::~ViewerApp() {
  renderer_.reset();
  target_.reset();
  if (imgui_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool ViewerApp::initWindow(std::string* error) {
  glfwSetErrorCallback(
      [](int code, const char* what) { std::fprintf(stderr, "squashpose-viewer: GLFW %d: %s\n", code, what); });
  if (!glfwInit()) {
    *error = "cannot initialise GLFW (is there a display? try xvfb-run)";
    return false;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);  // multisampling happens in the offscreen target
  glfwWindowHint(GLFW_VISIBLE, options_.screenshot ? GLFW_FALSE : GLFW_TRUE);
  window_ = glfwCreateWindow(options_.width, options_.height, "squashpose-viewer", nullptr, nullptr);
  if (!window_) {
    *error = "cannot create an OpenGL 3.3 core window";
    return false;
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(options_.screenshot ? 0 : 1);
  if (const char* missing = sqgl::loadFunctions(reinterpret_cast<sqgl::GetProcAddress>(glfwGetProcAddress))) {
    *error = std::string("OpenGL function missing: ") + missing;
    return false;
  }
  glfwSetWindowUserPointer(window_, this);
  // Ours first: ImGui's GLFW backend chains to the callbacks installed before it.
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int k, int, int a, int m) { appOf(w)->onKey(k, a, m); });
  glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned c) { appOf(w)->onChar(c); });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int b, int a, int m) { appOf(w)->onMouseButton(b, a, m); });
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) { appOf(w)->onCursor(x, y); });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) { appOf(w)->onScroll(dy); });
  glfwSetDropCallback(window_, [](GLFWwindow* w, int n, const char** paths) {
    if (n > 0) appOf(w)->onDrop(paths[0]);
  });
  glfwSetWindowCloseCallback(window_, [](GLFWwindow* w) { appOf(w)->onClose(); });

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is fixed; nothing to remember between runs
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.WindowBorderSize = 0.0f;
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.14f, 0.145f, 0.16f, 1.0f);
  style.Colors[ImGuiCol_Header] = ImVec4(0.26f, 0.30f, 0.38f, 1.0f);
  style.Colors[ImGuiCol_HeaderHovered] = ImVec4(0.30f, 0.36f, 0.48f, 1.0f);
  style.Colors[ImGuiCol_FrameBg] = ImVec4(0.20f, 0.21f, 0.24f, 1.0f);
  style.Colors[ImGuiCol_CheckMark] = ImVec4(1.0f, 0.62f, 0.20f, 1.0f);
  style.Colors[ImGuiCol_SliderGrab] = ImVec4(1.0f, 0.62f, 0.20f, 1.0f);
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imgui_ = true;

  renderer_ = std::make_unique<gl::GlRenderer>();
  if (std::string err = renderer_->init(); !err.empty()) {
    *error = err;
    return false;
  }
  target_ = std::make_unique<gl::FrameTarget>();
  if (options_.samples < 0) options_.samples = options_.screenshot || !sqgl::isSoftwareRenderer() ? 4 : 0;
  return true;
}

void ViewerApp::openScene(const std::string& path) {
  if (session_.open(path)) {
    if (options_.level) session_.view().setDisplay({*options_.level, session_.view().display().limit}, false);
    controller_.chosenInstance = -1;
    layout(options_.width, options_.height);
    controller_.frameObject();
  }
}

bool ViewerApp::uiWantsMouse() const { return imgui_ && options_.ui && ImGui::GetIO().WantCaptureMouse; }
bool ViewerApp::uiWantsKeyboard() const { return imgui_ && options_.ui && ImGui::GetIO().WantCaptureKeyboard; }

void ViewerApp::onKey(int key, int action, int mods) {
  if (action == GLFW_RELEASE) return;
  if (key == GLFW_KEY_Q && (mods & GLFW_MOD_CONTROL)) {
    onClose();
    return;
  }
  if (key == GLFW_KEY_ESCAPE && panels_.files().cancelQuestion(session_.document())) return;
  if (key == GLFW_KEY_F12) {
    captureRequested_ = true;  // written after the next frame is drawn
    return;
  }
  if (uiWantsKeyboard() && !session_.sculpt().tool().active()) return;
  controller_.key(keyFromGlfw(key), modifiersFromGlfw(mods));
}

void ViewerApp::onChar(unsigned codepoint) {
  if (uiWantsKeyboard() && !session_.sculpt().tool().active()) return;
  controller_.character(codepoint);
}

void ViewerApp::onMouseButton(int button, int action, int mods) {
  const bool pressed = action == GLFW_PRESS;
  // A press over a panel belongs to the panel; a release always reaches the
  // controller so a drag that ends over a panel still ends.
  if (pressed && uiWantsMouse() && !session_.sculpt().tool().active()) return;
  const MouseButton b = button == GLFW_MOUSE_BUTTON_LEFT     ? MouseButton::Left
                        : button == GLFW_MOUSE_BUTTON_MIDDLE ? MouseButton::Middle
                                                             : MouseButton::Right;
  if (pressed && !viewport_.contains(cursor_) && !rightViewport_.contains(cursor_) &&
      !session_.sculpt().tool().active())
    return;
  controller_.mouseButton(b, pressed, cursor_, modifiersFromGlfw(mods));
}

void ViewerApp::onCursor(double x, double y) {
  cursor_ = Eigen::Vector2d(x, y);
  controller_.mouseMove(cursor_);
}

void ViewerApp::onScroll(double dy) {
  if (uiWantsMouse() && !session_.sculpt().tool().active()) return;
  controller_.scroll(dy, {});
}

void ViewerApp::onDrop(const char* path) { panels_.files().requestOpen(session_.document(), path); }

void ViewerApp::onClose() {
  if (panels_.files().requestClose(session_.document())) {
    quit_ = true;
  } else if (!options_.ui) {
    quit_ = true;  // no UI to ask with
  }
  glfwSetWindowShouldClose(window_, GLFW_FALSE);
}

void ViewerApp::layout(int width, int height) {
  const bool ui = options_.ui;
  const float top = ui ? std::max(panels_.menuHeight(), 19.0f) : 0.0f;
  const float left = ui ? Panels::kSidebarWidth : 0.0f;
  const float bottom = ui ? Panels::kBottomHeight : 0.0f;
  Viewport full{left, top, std::max(64.0, width - left + 0.0), std::max(64.0, height - top - bottom + 0.0)};
  if (view_.comparison == Comparison::SideBySide) {
    viewport_ = full;
    viewport_.width = std::floor(full.width / 2);
    rightViewport_ = viewport_;
    rightViewport_.x = full.x + viewport_.width;
    rightViewport_.width = full.width - viewport_.width;
  } else {
    viewport_ = full;
    rightViewport_ = Viewport{0, 0, 0, 0};
  }
  controller_.setViewport(viewport_);
}

void ViewerApp::renderFrame(int width, int height) {
  target_->resize(width, height, options_.samples);
  target_->bindForDrawing();
  renderer_->beginFrame(width, height);
  const bool side = view_.comparison == Comparison::SideBySide;
  painter_.paint(*renderer_, session_, view_, camera_, viewport_, view_.comparison != Comparison::Without, true);
  if (side) painterRight_.paint(*renderer_, session_, view_, camera_, rightViewport_, false, false);
  sqgl::glDisable(GL_SCISSOR_TEST);
  sqgl::glViewport(0, 0, width, height);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  target_->resolve();
}

void ViewerApp::printHooks() {
  // One line per change of state, so a script can wait for the effect of what it sent.
  char line[512];
  int pickIndex = -1;
  Eigen::Vector2d pick = Eigen::Vector2d::Zero();
  if (session_.hasScene()) {
    // The pickable point nearest the viewport centre: a deterministic target to click.
    const std::vector<PickablePoint> pts = session_.sculpt().pickablePoints(camera_, viewport_, view_.xray);
    const Eigen::Vector2d centre(viewport_.x + viewport_.width / 2, viewport_.y + viewport_.height / 2);
    double best = 1e300;
    for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
      if (!pts[i].pickable || !viewport_.contains(pts[i].pixel)) continue;
      // Not drawn over another point: a click on it picks exactly it.
      bool clear = true;
      for (int j = 0; j < static_cast<int>(pts.size()) && clear; ++j)
        if (j != i && pts[j].pickable && (pts[j].pixel - pts[i].pixel).norm() < 3.0) clear = false;
      const double d = (pts[i].pixel - centre).norm();
      if (clear && d < best) {
        best = d;
        pickIndex = i;
        pick = pts[i].pixel;
      }
    }
  }
  const std::vector<int> sel = session_.hasScene() ? session_.sculpt().selection().indices() : std::vector<int>{};
  std::string selText;
  for (std::size_t i = 0; i < sel.size() && i < 8; ++i) {
    if (i) selText += ',';
    selText += std::to_string(sel[i]);
  }
  std::snprintf(
      line, sizeof line,
      "state scene=%d frame=%d selected=%s instances=%d pending=%d modified=%d tool=%d pick=%d,%.0f,%.0f error=%s",
      session_.hasScene() ? 1 : 0, session_.view().frame(), selText.empty() ? "-" : selText.c_str(),
      session_.hasScene()
          ? static_cast<int>(session_.document().scene().layers[session_.sculpt().activeLayer()].instances.size())
          : 0,
      session_.sculpt().editPending() ? 1 : 0, session_.document().modified() ? 1 : 0,
      session_.sculpt().tool().active() ? 1 : 0, pickIndex, pick.x(), pick.y(), session_.error().empty() ? "-" : "yes");
  const std::string full = line + sceneHookFields();
  for (const std::string& w : widgetHooks_.takeChanges()) std::printf("%s\n", w.c_str());
  if (full != lastHook_) {
    lastHook_ = full;
    std::printf("%s\n", full.c_str());
  }
  std::fflush(stdout);
}

// The scene's structure and the sculpt, for tests that edit them: layers (and
// the active one), channels with their key count, the active layer's σ
// (locked at a value, or following the suggestion), the pivot, the new
// instance's start, the selection's median, the undo depth; a glTF scene's clip,
// its shot's last frame and the joint tracked.
std::string ViewerApp::sceneHookFields() const {
  if (!session_.hasScene()) return {};
  const scene::Scene& scene = session_.document().scene();
  const scene::Layer& layer = scene.layers[session_.sculpt().activeLayer()];
  int keys = 0;
  for (const auto& [name, curve] : scene.animation.channels) keys += static_cast<int>(curve.keys.size());
  char sigma[48];
  if (layer.sigma)
    std::snprintf(sigma, sizeof sigma, "%.9g", *layer.sigma);
  else
    std::snprintf(sigma, sizeof sigma, "suggested");
  char median[96] = "-";
  if (const auto m = session_.sculpt().selectionMedian())
    std::snprintf(median, sizeof median, "%.6f,%.6f,%.6f", m->x(), m->y(), m->z());
  std::string pivot = pivotModeName(session_.sculpt().pivot().mode);
  std::replace(pivot.begin(), pivot.end(), ' ', '-');
  // A glTF scene's clip and the joint the active layer tracks ("-": none).
  const std::string& clip = scene.animation.gltf.clip;
  const std::string& joint = layer.poseSpace.tracker.joint;
  char out[768];
  std::snprintf(out, sizeof out,
                " layers=%d layer=%s channels=%d keys=%d sigma=%s pivot=%s start=%s median=%s undo=%d item=%d clip=%s "
                "shotLast=%d joint=%s",
                static_cast<int>(scene.layers.size()), layer.name.c_str(),
                static_cast<int>(scene.animation.channels.size()), keys, sigma, pivot.c_str(),
                session_.sculpt().start() == Sculpt::Start::Original ? "original" : "blend", median,
                session_.document().undoSteps(), view_.itemPanel ? 1 : 0, clip.empty() ? "-" : clip.c_str(),
                session_.document().rig().frames().last,
                layer.poseSpace.tracker.kind == scene::TrackerKind::Joint ? joint.c_str() : "-");
  return out;
}

void ViewerApp::save() {
  if (options_.stopInSave) {
    stopAtSaveStep = *options_.stopInSave;
    setStagingStepObserver(stopAtStep);
  }
  session_.document().save();
  setStagingStepObserver(nullptr);
}

void ViewerApp::saveWindowCapture() {
  // "<scene stem>-<frame>.png" in the working directory, never over an existing file.
  std::string stem = "squashpose";
  if (session_.hasScene() && !session_.document().scene().path.empty())
    stem = std::filesystem::path(session_.document().scene().path).stem().string();
  std::string path;
  for (int k = 0;; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, k ? "-%d-%d.png" : "-%d.png", session_.view().frame(), k);
    path = stem;
    path += name;
    if (!std::filesystem::exists(path)) break;
  }
  try {
    writePngAtomically(path, target_->width(), target_->height(), target_->readPixels());
    session_.setMessage("screenshot saved to " + path);
  } catch (const InputError& e) {
    session_.setMessage(e.what());
  }
}

int ViewerApp::run() {
  std::string error;
  if (!initWindow(&error)) {
    std::fprintf(stderr, "squashpose-viewer: error: %s\n", error.c_str());
    return 2;
  }
  layout(options_.width, options_.height);
  if (!options_.scenePath.empty()) {
    openScene(options_.scenePath);
    if (!session_.hasScene()) std::fprintf(stderr, "squashpose-viewer: error: %s\n", session_.error().c_str());
  }
  if (options_.frame && session_.hasScene()) {
    session_.sculpt().setFrame(*options_.frame);
    controller_.frameObject();
  }
  loop_ = LoopState{};
  loop_.last = glfwGetTime();
  lastAutosave_ = loop_.last;
  return options_.screenshot ? runScreenshot(*options_.screenshot) : runInteractive();
}

int ViewerApp::runInteractive() {
  while (!quit_) {
    if (session_.view().timeline().playing() || session_.sculpt().tool().active())
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(1.0 / 30.0);  // idle: keep the volume curve and autosave going, cheaply
    step();
  }
  return 0;
}

// The window is drawn as in use, never waiting for events; the capture is
// the third frame drawn, so the panels have laid themselves out (and the
// volume curve, completed after the first, is whole in it).
int ViewerApp::runScreenshot(const std::string& path) {
  int framesDrawn = 0;
  while (!quit_) {
    glfwPollEvents();
    if (!step()) continue;
    ++framesDrawn;
    if (framesDrawn == 1)
      while (session_.view().advanceVolumeCurve(1000.0)) {
      }
    if (framesDrawn < 3) continue;
    try {
      writePngAtomically(path, target_->width(), target_->height(), target_->readPixels());
    } catch (const InputError& e) {
      std::fprintf(stderr, "squashpose-viewer: error: %s\n", e.what());
      return 2;
    }
    return session_.hasScene() || options_.scenePath.empty() ? 0 : 2;
  }
  return 0;
}

bool ViewerApp::step() {
  const double now = glfwGetTime();
  const double dt = now - loop_.last;
  loop_.last = now;
  loop_.stats.fps = loop_.stats.fps * 0.9 + (dt > 0 ? 0.1 / dt : 0.0);

  controller_.update(dt);
  session_.evaluate();
  session_.view().advanceVolumeCurve(session_.view().timeline().playing() ? 1.0 : 6.0);
  if (now - lastAutosave_ > kAutosaveSeconds) {
    session_.document().autosave();
    lastAutosave_ = now;
  }
  const std::string open = panels_.files().takeOpenRequest();
  if (!open.empty()) openScene(open);
  if (controller_.saveRequested) {
    controller_.saveRequested = false;
    if (session_.document().untitled())
      panels_.files().requestSaveAs(session_.document());  // a scene from a bare cage: ask where first
    else
      save();
  }

  int fbw = 0, fbh = 0;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  if (fbw <= 0 || fbh <= 0) return false;  // minimised
  layout(fbw, fbh);
  drawFrame(fbw, fbh);
  if (captureRequested_ || panels_.takeCaptureRequest()) {
    captureRequested_ = false;
    saveWindowCapture();
  }
  if (options_.testHooks) printHooks();
  return true;
}

void ViewerApp::drawFrame(int fbw, int fbh) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  const FrameOutput& output = session_.view().output();
  if (output.positionsVersion != loop_.shownVersion) {
    loop_.lastEvaluateMs = output.evaluateMs;
    loop_.shownVersion = output.positionsVersion;
  }
  loop_.stats.evaluateMs = loop_.lastEvaluateMs;
  loop_.stats.uploadMs = loop_.lastUploadMs;
  panels_.draw(session_, controller_, view_, camera_, loop_.stats, viewport_, rightViewport_, options_.ui);
  if (panels_.files().closeConfirmed()) quit_ = true;
  session_.evaluate();  // the panels may have edited

  // The title says which scene and whether it has unsaved edits.
  const Document& doc = session_.document();
  const std::string title = doc.hasScene() && !doc.scene().path.empty()
                                ? doc.scene().path + (doc.modified() ? " * " : " ") + "- squashpose-viewer"
                                : std::string("squashpose-viewer");
  if (title != title_) {
    glfwSetWindowTitle(window_, title.c_str());
    title_ = title;
  }
  renderFrame(fbw, fbh);
  if (painter_.lastUploadMs() > 0) loop_.lastUploadMs = painter_.lastUploadMs();
  target_->blitToWindow(fbw, fbh);
  glfwSwapBuffers(window_);
}

}  // namespace squashpose::viewer
