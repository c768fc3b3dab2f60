#pragma once
// The squashpose-viewer window: GLFW, an OpenGL 3.3 core context, Dear ImGui.
// It owns the editing session and forwards input to the controller; all the
// editing rules live in the GPU-free viewer core. The screenshot mode
// (--screenshot) and the interactive loop share one pass (step) and differ
// only in how they wait and when they end.
#include <memory>
#include <string>

#include "viewer/app/app_options.h"
#include "viewer/app/panels.h"
#include "viewer/app/widget_hooks.h"
#include "viewer/core/controller.h"
#include "viewer/gl/frame_target.h"
#include "viewer/gl/gl_renderer.h"
#include "viewer/core/session.h"
#include "viewer/core/view_options.h"
#include "viewer/core/viewport_painter.h"

struct GLFWwindow;

namespace squashpose::viewer {

class ViewerApp {
 public:
  explicit ViewerApp(const AppOptions& options);
  ~ViewerApp();
  /// Runs until the window closes (or the screenshot is written). Exit code.
  int run();

  // GLFW callbacks (static trampolines find the app through the window's user pointer).
  void onKey(int key, int action, int mods);
  void onChar(unsigned codepoint);
  void onMouseButton(int button, int action, int mods);
  void onCursor(double x, double y);
  void onScroll(double dy);
  void onDrop(const char* path);
  void onClose();

 private:
  bool initWindow(std::string* error);
  /// The window in use: waits for events when idle, until it closes.
  int runInteractive();
  /// --screenshot: draws a few frames without waiting, writes the capture, exits.
  int runScreenshot(const std::string& path);
  /// One pass: playback, evaluation, autosave, requests; then the frame drawn
  /// and shown. False when minimised (nothing drawn).
  bool step();
  void drawFrame(int width, int height);
  void openScene(const std::string& path);
  void layout(int width, int height);
  void renderFrame(int width, int height);
  void printHooks();
  std::string sceneHookFields() const;
  void saveWindowCapture();
  /// Ctrl+S on a titled scene (with --test-stop-in-save watched).
  void save();
  bool uiWantsMouse() const;
  bool uiWantsKeyboard() const;

  AppOptions options_;
  Session session_;
  OrbitCamera camera_;
  ViewOptions view_;
  Controller controller_;
  ViewportPainter painter_, painterRight_;
  std::unique_ptr<gl::GlRenderer> renderer_;
  std::unique_ptr<gl::FrameTarget> target_;
  Panels panels_;
  WidgetHooks widgetHooks_;
  GLFWwindow* window_ = nullptr;
  bool imgui_ = false;
  bool quit_ = false;
  bool captureRequested_ = false;
  Viewport viewport_, rightViewport_;
  double lastAutosave_ = 0.0;
  /// What the passes of the loop carry from one to the next.
  struct LoopState {
    FrameStats stats;
    double last = 0.0;  ///< glfwGetTime() of the previous pass
    double lastEvaluateMs = 0.0, lastUploadMs = 0.0;
    std::uint64_t shownVersion = 0;  ///< the surface positions the stats describe
  } loop_;
  std::string lastHook_, title_;
  Eigen::Vector2d cursor_ = Eigen::Vector2d::Zero();
};

}  // namespace squashpose::viewer
