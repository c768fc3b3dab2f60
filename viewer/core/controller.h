#pragma once
// Keyboard and mouse of the viewport, mapped to the session's parts (mostly
// the Sculpt; undo is the Document's, the timeline the FrameView's) and the
// camera the way Blender maps them. The window translates its events into these calls;
// nothing here knows GLFW or GL, so key sequences are unit-tested as they are.
//
//   middle drag orbit · Shift+middle drag pan · wheel zoom · Alt+left drag orbit
//   F frame the object (the selection, if any) · Home frame the whole shot
//   click select · Shift+click toggle · B or left drag: box select · A all · Alt+A none
//   G grab · S scale · R rotate · X/Y/Z axis · digits, '.', '-' typed amount · Enter/left click
//   confirm · Esc/right click cancel · O proportional editing · wheel its radius
//   I store instance · Shift+I null instance · Delete remove the chosen instance
//   Space play/pause · ←/→ frame · Shift+←/→ previous/next instance
//   W with/without · Shift+W side by side · Alt+Z x-ray · N the sidebar (the median as numbers)
//   Ctrl+Z undo · Ctrl+Shift+Z (or Ctrl+Y) redo · Ctrl+S save
#include <Eigen/Core>
#include <string>

#include "viewer/core/camera.h"
#include "viewer/core/session.h"
#include "viewer/core/view_options.h"

namespace squashpose::viewer {

enum class Key {
  A,
  B,
  F,
  G,
  I,
  N,
  O,
  R,
  S,
  W,
  X,
  Y,
  Z,
  Space,
  Left,
  Right,
  Enter,
  Escape,
  Delete,
  Backspace,
  Home,
  Other,
};

struct Modifiers {
  bool shift = false;
  bool ctrl = false;
  bool alt = false;
};

enum class MouseButton { Left, Middle, Right };

class Controller {
 public:
  Controller(Session& session, OrbitCamera& camera, ViewOptions& options);

  /// The editing viewport (in side-by-side mode, its left half).
  void setViewport(const Viewport& viewport) { viewport_ = viewport; }
  const Viewport& viewport() const { return viewport_; }

  /// A key press (or repeat). Returns true if it did something.
  bool key(Key key, Modifiers mods);
  /// Text input (digits for the typed amount of a move). Returns true if used.
  bool character(unsigned codepoint);
  void mouseButton(MouseButton button, bool pressed, const Eigen::Vector2d& pos, Modifiers mods);
  void mouseMove(const Eigen::Vector2d& pos);
  void scroll(double steps, Modifiers mods);
  /// Wall time passing: playback.
  void update(double seconds);

  /// F: frames the selection, or the object at the current frame.
  void frameObject();
  /// Home: frames the object's whole motion.
  void frameShot();

  /// The instance chosen in the instance list (Delete removes it); -1 = the
  /// current frame's instance.
  int chosenInstance = -1;

  /// Box selection in progress, for drawing it.
  bool boxActive() const { return boxDragging_; }
  bool boxArmed() const { return boxArmed_; }
  Eigen::Vector2d boxStart() const { return boxStart_; }
  Eigen::Vector2d mouse() const { return mouse_; }

  /// One line for the header: the active tool's state or a hint.
  std::string headerText() const;
  /// Set by Ctrl+S; the window clears it (e.g. to show "saved").
  bool saveRequested = false;

 private:
  void removeChosenInstance();
  Sculpt& sculpt() { return session_.sculpt(); }
  const Sculpt& sculpt() const { return session_.sculpt(); }

  Session& session_;
  OrbitCamera& camera_;
  ViewOptions& options_;
  Viewport viewport_;
  Eigen::Vector2d mouse_ = Eigen::Vector2d::Zero();
  enum class Drag { None, Orbit, Pan, LeftPending, Box } drag_ = Drag::None;
  bool boxArmed_ = false;  // B pressed: the next left drag is a box
  bool boxDragging_ = false;
  bool boxShift_ = false;
  Eigen::Vector2d boxStart_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d pressAt_ = Eigen::Vector2d::Zero();
  Modifiers pressMods_;
};

}  // namespace squashpose::viewer
