// Key and mouse sequences as a user types them, through the controller (no window).
#include <gtest/gtest.h>

#include "session_fixtures.h"
#include "viewer/core/controller.h"

using namespace squashpose;
using namespace squashpose::viewer;

namespace {

struct Rig {
  Session session;
  OrbitCamera camera;
  ViewOptions options;
  Controller controller{session, camera, options};
  Rig() {
    EXPECT_TRUE(session.setScene(fixtures::bounceScene())) << session.error();
    controller.setViewport({0, 0, 800, 600});
    camera.yaw = 0;
    camera.pitch = 0;
    controller.frameObject();
  }
  void type(const std::string& text) {
    for (char c : text) controller.character(static_cast<unsigned char>(c));
  }
  // The screen position of a pickable point (the first one facing the camera).
  int visiblePoint(Eigen::Vector2d* at) {
    const auto pts = session.sculpt().pickablePoints(camera, controller.viewport(), false);
    for (int i = 0; i < static_cast<int>(pts.size()); ++i)
      if (pts[i].pickable && pickNearest(pts, pts[i].pixel, 12) == i) {
        *at = pts[i].pixel;
        return i;
      }
    return -1;
  }
};

const Modifiers kNone{}, kShift{true, false, false}, kCtrl{false, true, false}, kAlt{false, false, true};
const Modifiers kCtrlShift{true, true, false};

}  // namespace

TEST(ViewerController, ClickSelectsShiftClickTogglesAllAndNone) {
  Rig r;
  Eigen::Vector2d at;
  const int v = r.visiblePoint(&at);
  ASSERT_GE(v, 0);
  r.controller.mouseButton(MouseButton::Left, true, at, kNone);
  r.controller.mouseButton(MouseButton::Left, false, at, kNone);
  EXPECT_EQ(r.session.sculpt().selection().indices(), std::vector<int>{v});
  r.controller.mouseButton(MouseButton::Left, true, at, kShift);
  r.controller.mouseButton(MouseButton::Left, false, at, kShift);
  EXPECT_TRUE(r.session.sculpt().selection().empty());
  r.controller.key(Key::A, kNone);
  EXPECT_EQ(r.session.sculpt().selection().count(), r.session.view().carrierPointCount());
  r.controller.key(Key::A, kAlt);
  EXPECT_TRUE(r.session.sculpt().selection().empty());
  // A click on empty space clears.
  r.controller.key(Key::A, kNone);
  r.controller.mouseButton(MouseButton::Left, true, {2, 2}, kNone);
  r.controller.mouseButton(MouseButton::Left, false, {2, 2}, kNone);
  EXPECT_TRUE(r.session.sculpt().selection().empty());
}

TEST(ViewerController, BoxSelect) {
  Rig r;
  r.controller.key(Key::B, kNone);
  EXPECT_TRUE(r.controller.boxArmed());
  r.controller.mouseButton(MouseButton::Left, true, {0, 0}, kNone);
  r.controller.mouseMove({400, 600});
  EXPECT_TRUE(r.controller.boxActive());
  r.controller.mouseButton(MouseButton::Left, false, {400, 600}, kNone);
  const int n = r.session.sculpt().selection().count();
  EXPECT_GT(n, 0);
  EXPECT_LT(n, r.session.view().carrierPointCount());
  for (int i : r.session.sculpt().selection().indices())
    EXPECT_LE(r.session.sculpt().pickablePoints(r.camera, r.controller.viewport(), false)[i].pixel.x(), 400);
}

TEST(ViewerController, GrabWithAxisAndTypedDistanceThenStoreUndoRedo) {
  Rig r;
  r.session.sculpt().setFrame(9);
  Eigen::Vector2d at;
  const int v = r.visiblePoint(&at);
  r.controller.mouseButton(MouseButton::Left, true, at, kNone);
  r.controller.mouseButton(MouseButton::Left, false, at, kNone);
  const double y0 = r.session.view().carrierWorld()(v, 1);
  r.controller.key(Key::G, kNone);
  ASSERT_TRUE(r.session.sculpt().tool().active());
  r.controller.key(Key::Y, kNone);
  r.type("0.25");
  EXPECT_NE(r.controller.headerText().find("0.25"), std::string::npos) << r.controller.headerText();
  r.controller.key(Key::Enter, kNone);
  EXPECT_FALSE(r.session.sculpt().tool().active());
  EXPECT_NEAR(r.session.view().carrierWorld()(v, 1), y0 + 0.25, 1e-9);
  r.controller.key(Key::I, kNone);
  EXPECT_EQ(r.session.document().scene().layers[0].instances.size(), 2u);
  r.controller.key(Key::Z, kCtrl);
  EXPECT_EQ(r.session.document().scene().layers[0].instances.size(), 1u);
  r.controller.key(Key::Z, kCtrlShift);
  EXPECT_EQ(r.session.document().scene().layers[0].instances.size(), 2u);
}

TEST(ViewerController, RRotatesTheSelectionByTypedDegrees) {
  Rig r;
  r.controller.key(Key::A, kNone);
  const Points3d before = r.session.view().carrierWorld();
  const Eigen::Vector3d median = before.colwise().mean().transpose();
  r.controller.mouseMove({400, 300});
  EXPECT_TRUE(r.controller.key(Key::R, kNone));
  ASSERT_TRUE(r.session.sculpt().tool().active());
  EXPECT_EQ(r.session.sculpt().tool().mode(), TransformMode::Rotate);
  r.type("90");
  EXPECT_NE(r.controller.headerText().find("Rotate  90 deg (typed) about the view"), std::string::npos);
  r.controller.key(Key::Enter, kNone);
  // The camera looks down -Z: a quarter turn counter-clockwise on screen is
  // (x, y) -> (-y, x) about the median, z unchanged.
  const Points3d& after = r.session.view().carrierWorld();
  for (Eigen::Index v = 0; v < before.rows(); ++v) {
    const Eigen::Vector3d d = before.row(v).transpose() - median;
    EXPECT_NEAR(after(v, 0), median.x() - d.y(), 1e-9);
    EXPECT_NEAR(after(v, 1), median.y() + d.x(), 1e-9);
    EXPECT_NEAR(after(v, 2), before(v, 2), 1e-9);
  }
  EXPECT_TRUE(r.session.sculpt().editPending());
  r.controller.key(Key::Z, kCtrl);
  EXPECT_TRUE(r.session.view().carrierWorld().isApprox(before));
}

TEST(ViewerController, EscapeAndRightClickCancel) {
  Rig r;
  r.controller.key(Key::A, kNone);
  const Points3d before = r.session.view().carrierWorld();
  r.controller.mouseMove({400, 300});
  r.controller.key(Key::S, kNone);
  r.controller.mouseMove({600, 300});
  EXPECT_FALSE(r.session.view().carrierWorld().isApprox(before));
  r.controller.key(Key::Escape, kNone);
  EXPECT_TRUE(r.session.view().carrierWorld().isApprox(before));
  r.controller.key(Key::G, kNone);
  r.controller.mouseMove({500, 200});
  r.controller.mouseButton(MouseButton::Right, true, {500, 200}, kNone);
  EXPECT_FALSE(r.session.sculpt().tool().active());
  EXPECT_TRUE(r.session.view().carrierWorld().isApprox(before));
  EXPECT_FALSE(r.session.sculpt().editPending());
}

TEST(ViewerController, LeftClickConfirmsAndWheelSetsProportionalRadius) {
  Rig r;
  Eigen::Vector2d at;
  r.visiblePoint(&at);
  r.controller.mouseButton(MouseButton::Left, true, at, kNone);
  r.controller.mouseButton(MouseButton::Left, false, at, kNone);
  r.controller.key(Key::O, kNone);
  EXPECT_TRUE(r.session.sculpt().proportional().enabled);
  const double radius = r.session.sculpt().proportional().radius;
  r.controller.key(Key::G, kNone);
  r.controller.scroll(2, kNone);
  EXPECT_GT(r.session.sculpt().tool().proportional().radius, radius);
  r.controller.mouseMove(at + Eigen::Vector2d(0, -30));
  r.controller.mouseButton(MouseButton::Left, true, at + Eigen::Vector2d(0, -30), kNone);
  EXPECT_FALSE(r.session.sculpt().tool().active());
  EXPECT_TRUE(r.session.sculpt().editPending());
  EXPECT_GT(r.session.sculpt().proportional().radius, radius);  // the radius sticks for the next move
}

TEST(ViewerController, TimelineKeys) {
  Rig r;
  r.session.sculpt().setFrame(5);
  ASSERT_TRUE(r.session.sculpt().storeNullInstance());  // instances at 1 and 5
  r.session.sculpt().setFrame(9);
  ASSERT_TRUE(r.session.sculpt().storeNullInstance());  // and 9
  r.controller.key(Key::Left, kNone);
  EXPECT_EQ(r.session.view().frame(), 8);
  r.controller.key(Key::Left, kShift);
  EXPECT_EQ(r.session.view().frame(), 5);
  r.controller.key(Key::Right, kShift);
  EXPECT_EQ(r.session.view().frame(), 9);
  r.controller.key(Key::Space, kNone);
  EXPECT_TRUE(r.session.view().timeline().playing());
  r.controller.update(2.0 / 24 + 1e-6);
  EXPECT_EQ(r.session.view().frame(), 11);
  r.controller.key(Key::Space, kNone);
  EXPECT_FALSE(r.session.view().timeline().playing());
}

TEST(ViewerController, DeleteRemovesTheChosenOrTheFramesInstance) {
  Rig r;
  r.session.sculpt().setFrame(5);
  r.controller.key(Key::I, kShift);
  EXPECT_EQ(r.session.document().scene().layers[0].instances.size(), 2u);
  r.controller.key(Key::Delete, kNone);  // the instance at this frame
  EXPECT_EQ(r.session.document().scene().layers[0].instances.size(), 1u);
  r.controller.chosenInstance = 0;
  r.controller.key(Key::Delete, kNone);
  EXPECT_TRUE(r.session.document().scene().layers[0].instances.empty());
}

TEST(ViewerController, CameraDragsAndFraming) {
  Rig r;
  const double yaw = r.camera.yaw;
  r.controller.mouseButton(MouseButton::Middle, true, {400, 300}, kNone);
  r.controller.mouseMove({450, 300});
  r.controller.mouseButton(MouseButton::Middle, false, {450, 300}, kNone);
  EXPECT_NE(r.camera.yaw, yaw);
  const Eigen::Vector3d target = r.camera.target;
  r.controller.mouseButton(MouseButton::Middle, true, {400, 300}, kShift);
  r.controller.mouseMove({420, 310});
  r.controller.mouseButton(MouseButton::Middle, false, {420, 310}, kShift);
  EXPECT_NE(r.camera.target, target);
  const double pitch = r.camera.pitch;
  r.controller.mouseButton(MouseButton::Left, true, {400, 300}, kAlt);
  r.controller.mouseMove({400, 340});
  r.controller.mouseButton(MouseButton::Left, false, {400, 340}, kAlt);
  EXPECT_NE(r.camera.pitch, pitch);
  EXPECT_TRUE(r.session.sculpt().selection().empty());  // Alt+drag orbits, does not select
  const double d = r.camera.distance;
  r.controller.scroll(1, kNone);
  EXPECT_LT(r.camera.distance, d);
  r.controller.key(Key::F, kNone);
  EXPECT_TRUE(r.camera.target.isApprox(r.session.view().currentBounds().center(), 1e-9));
}

TEST(ViewerController, ComparisonAndXrayToggles) {
  Rig r;
  r.controller.key(Key::W, kNone);
  EXPECT_EQ(r.options.comparison, Comparison::Without);
  r.controller.key(Key::W, kShift);
  EXPECT_EQ(r.options.comparison, Comparison::SideBySide);
  r.controller.key(Key::W, kShift);
  EXPECT_EQ(r.options.comparison, Comparison::With);
  r.controller.key(Key::Z, kAlt);
  EXPECT_TRUE(r.options.xray);
  r.controller.key(Key::S, kCtrl);
  EXPECT_TRUE(r.controller.saveRequested);
}
