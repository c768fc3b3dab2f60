#include "viewer/core/controller.h"

#include <algorithm>

#include "viewer/core/instance_edits.h"

namespace squashpose::viewer {

namespace {
constexpr double kPickRadius = 12.0;  // pixels
constexpr double kDragThreshold = 4.0;
}  // namespace

Controller::Controller(Session& session, OrbitCamera& camera, ViewOptions& options)
    : session_(session), camera_(camera), options_(options) {}

bool Controller::key(Key key, Modifiers mods) {
  TransformTool& tool = sculpt().tool();
  if (tool.active()) {
    switch (key) {
      case Key::X:
        tool.toggleAxis(Axis::X);
        break;
      case Key::Y:
        tool.toggleAxis(Axis::Y);
        break;
      case Key::Z:
        tool.toggleAxis(Axis::Z);
        break;
      case Key::O:
        tool.toggleProportional();
        break;
      case Key::Backspace:
        tool.backspace();
        break;
      case Key::Enter:
        sculpt().confirmTransform();
        return true;
      case Key::Escape:
        sculpt().cancelTransform();
        return true;
      default:
        return false;
    }
    sculpt().updateTransform();
    return true;
  }
  if (boxArmed_ && key == Key::Escape) {
    boxArmed_ = false;
    return true;
  }
  if (mods.ctrl) {
    switch (key) {
      case Key::Z:
        return mods.shift ? session_.document().redo() : session_.document().undo();
      case Key::Y:
        return session_.document().redo();
      case Key::S:
        saveRequested = true;
        return true;
      default:
        return false;
    }
  }
  if (!session_.hasScene()) return false;
  switch (key) {
    case Key::G:
    case Key::S:
    case Key::R:
      if (options_.comparison == Comparison::Without) {
        // The view shows no deformation, so there is nothing there to sculpt.
        session_.setMessage("the view is without deformation: press W to sculpt");
        return true;
      }
      sculpt().beginTransform(key == Key::G   ? TransformMode::Grab
                              : key == Key::S ? TransformMode::Scale
                                              : TransformMode::Rotate,
                              mouse_, camera_, viewport_);
      return true;
    case Key::A:
      sculpt().changeSelection([&](Selection& s) { mods.alt ? s.clear() : s.selectAll(); });
      return true;
    case Key::B:
      boxArmed_ = true;
      return true;
    case Key::F:
      frameObject();
      return true;
    case Key::N:
      options_.itemPanel = !options_.itemPanel;
      return true;
    case Key::Home:
      frameShot();
      return true;
    case Key::O:
      sculpt().proportional().enabled = !sculpt().proportional().enabled;
      return true;
    case Key::I:
      return mods.shift ? sculpt().storeNullInstance() : sculpt().storeInstance();
    case Key::Delete:
      removeChosenInstance();
      return true;
    case Key::Space:
      session_.view().timeline().togglePlay();
      return true;
    case Key::Left:
    case Key::Right: {
      const int dir = key == Key::Left ? -1 : 1;
      session_.view().timeline().stop();
      if (mods.shift) {
        const std::vector<int> frames = sculpt().instanceFrames();
        const Timeline& t = session_.view().timeline();
        return sculpt().setFrame(dir < 0 ? t.previousOf(frames) : t.nextOf(frames));
      }
      return sculpt().setFrame(session_.view().frame() + dir);
    }
    case Key::W:
      if (mods.shift)
        options_.comparison = options_.comparison == Comparison::SideBySide ? Comparison::With : Comparison::SideBySide;
      else
        options_.comparison = options_.comparison == Comparison::Without ? Comparison::With : Comparison::Without;
      return true;
    case Key::Z:
      if (mods.alt) {
        options_.xray = !options_.xray;
        return true;
      }
      return false;
    default:
      return false;
  }
}

bool Controller::character(unsigned codepoint) {
  if (!sculpt().tool().active() || codepoint > 127) return false;
  const char c = static_cast<char>(codepoint);
  if (!sculpt().tool().typeCharacter(c)) return false;
  sculpt().updateTransform();
  return true;
}

void Controller::removeChosenInstance() {
  if (!session_.hasScene()) return;
  int index = chosenInstance;
  const auto& instances = session_.document().scene().layers[sculpt().activeLayer()].instances;
  if (index < 0 || index >= static_cast<int>(instances.size()))
    index = instanceAtFrame(session_.document().scene().layers[sculpt().activeLayer()], session_.view().frame());
  if (index < 0) return;
  session_.document().removeInstance(sculpt().activeLayer(), deformer::SceneInstanceIndex(index));
  chosenInstance = -1;
}

void Controller::mouseButton(MouseButton button, bool pressed, const Eigen::Vector2d& pos, Modifiers mods) {
  mouse_ = pos;
  TransformTool& tool = sculpt().tool();
  if (tool.active()) {
    if (!pressed) return;
    if (button == MouseButton::Left) sculpt().confirmTransform();
    if (button == MouseButton::Right) sculpt().cancelTransform();
    return;
  }
  if (!pressed) {
    if (drag_ == Drag::Box) {
      const std::vector<PickablePoint> pts =
          sculpt().pickablePoints(camera_, viewport_, options_.xray, options_.comparison != Comparison::Without);
      const std::vector<int> inside = pointsInBox(pts, boxStart_, pos);
      const bool extend = boxShift_ || boxArmed_;
      sculpt().changeSelection([&](Selection& s) {
        if (!extend) s.clear();
        s.add(inside);
      });
      boxArmed_ = false;
    } else if (drag_ == Drag::LeftPending && session_.hasScene()) {
      // A click, not a drag: pick the nearest point.
      const std::vector<PickablePoint> pts =
          sculpt().pickablePoints(camera_, viewport_, options_.xray, options_.comparison != Comparison::Without);
      const int hit = pickNearest(pts, pos, kPickRadius);
      sculpt().changeSelection([&](Selection& s) {
        if (pressMods_.shift)
          s.toggle(hit);
        else
          s.selectOnly(hit);
      });
    }
    boxDragging_ = false;
    drag_ = Drag::None;
    return;
  }
  pressAt_ = pos;
  pressMods_ = mods;
  if (button == MouseButton::Middle) {
    drag_ = mods.shift ? Drag::Pan : Drag::Orbit;
  } else if (button == MouseButton::Left) {
    if (mods.alt) {
      drag_ = Drag::Orbit;
    } else if (boxArmed_) {
      drag_ = Drag::Box;
      boxDragging_ = true;
      boxStart_ = pos;
      boxShift_ = true;
    } else {
      drag_ = Drag::LeftPending;
    }
  } else if (button == MouseButton::Right) {
    boxArmed_ = false;
  }
}

void Controller::mouseMove(const Eigen::Vector2d& pos) {
  const Eigen::Vector2d d = pos - mouse_;
  mouse_ = pos;
  if (sculpt().tool().active()) {
    sculpt().tool().setMouse(pos);
    sculpt().updateTransform();
    return;
  }
  switch (drag_) {
    case Drag::Orbit:
      camera_.orbit(d.x(), d.y());
      break;
    case Drag::Pan:
      camera_.pan(d.x(), d.y(), viewport_);
      break;
    case Drag::LeftPending:
      if ((pos - pressAt_).norm() > kDragThreshold) {
        // Blender's click-drag on empty space: a box that replaces (Shift: extends).
        drag_ = Drag::Box;
        boxDragging_ = true;
        boxStart_ = pressAt_;
        boxShift_ = pressMods_.shift;
      }
      break;
    default:
      break;
  }
}

void Controller::scroll(double steps, Modifiers) {
  TransformTool& tool = sculpt().tool();
  if (tool.active()) {
    if (tool.proportional().enabled) {
      tool.scaleProportionalRadius(steps);
      sculpt().updateTransform();
    }
    return;
  }
  camera_.zoom(steps);
}

void Controller::update(double seconds) { sculpt().tick(seconds); }

void Controller::frameObject() {
  if (!session_.hasScene()) return;
  Eigen::AlignedBox3d box;
  const Selection& sel = sculpt().selection();
  if (!sel.empty()) {
    for (int i : sel.indices()) box.extend(session_.view().carrierWorld().row(i).transpose());
    // A single point has no extent: frame a neighbourhood of a tenth of the object.
    const double minRadius = 0.1 * session_.view().currentBounds().diagonal().norm();
    if (box.diagonal().norm() < minRadius) {
      const Eigen::Vector3d c = box.center();
      box.extend(c + Eigen::Vector3d::Constant(minRadius / 2));
      box.extend(c - Eigen::Vector3d::Constant(minRadius / 2));
    }
  } else {
    box = session_.view().currentBounds();
  }
  camera_.frame(box, viewport_.aspect());
}

void Controller::frameShot() {
  if (!session_.hasScene()) return;
  Eigen::AlignedBox3d box = session_.view().shotBounds();
  box.extend(session_.view().currentBounds());
  camera_.frame(box, viewport_.aspect());
}

std::string Controller::headerText() const {
  if (sculpt().tool().active())
    return sculpt().tool().statusText() + "   (Enter/click confirm, Esc/right click cancel)";
  if (boxArmed_ || boxDragging_) return "Box select: drag a rectangle (Esc cancels)";
  if (!session_.hasScene()) return "Open a scene (File > Open, or drop a .json on the window)";
  std::string s;
  if (sculpt().editPending()) s = "Unstored sculpt at this frame: I stores it as a pose instance   ";
  if (sculpt().proportional().enabled) s += "[proportional O]  ";
  return s;
}

}  // namespace squashpose::viewer
