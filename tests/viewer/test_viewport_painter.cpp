// What a viewport draws, recorded through the renderer interface (no GPU).
#include <gtest/gtest.h>

#include <map>

#include "session_fixtures.h"
#include "viewer/core/viewport_painter.h"

using namespace squashpose;
using namespace squashpose::viewer;

namespace {

struct RecordingRenderer : Renderer {
  std::map<int, int> uploads, draws;
  std::map<int, float> alpha;
  int lineCalls = 0, pointCalls = 0, grids = 0;
  std::size_t points = 0;
  void beginFrame(int, int) override {}
  void setView(const Viewport&, const OrbitCamera&) override {}
  void setTopology(int, std::span<const std::uint32_t> t, std::uint64_t) override { EXPECT_EQ(t.size() % 3, 0u); }
  bool upload(int slot, const cage::Points3f& p, const cage::Points3f& n, std::uint64_t id) override {
    EXPECT_EQ(p.rows(), n.rows());
    if (ids[slot] == id) return false;
    ids[slot] = id;
    ++uploads[slot];
    return true;
  }
  void drawMesh(int slot, const MeshStyle& s) override {
    ++draws[slot];
    alpha[slot] = s.colour.a;
  }
  void drawGrid(const Eigen::Vector3d&, double, int) override { ++grids; }
  void drawLines(std::span<const OverlayVertex> v, float, bool) override {
    EXPECT_EQ(v.size() % 2, 0u);
    ++lineCalls;
  }
  void drawPoints(std::span<const OverlayVertex> v, float, bool) override {
    ++pointCalls;
    points += v.size();
  }
  std::map<int, std::uint64_t> ids;
};

}  // namespace

TEST(ViewerViewportPainter, UploadsOnlyWhatChanged) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  RecordingRenderer r;
  ViewportPainter p;
  OrbitCamera cam;
  ViewOptions o;
  p.paint(r, s, o, cam, {0, 0, 800, 600}, true, true);
  p.paint(r, s, o, cam, {0, 0, 800, 600}, true, true);
  EXPECT_EQ(r.uploads[kSlotSurface], 1);
  EXPECT_EQ(r.draws[kSlotSurface], 2);
  s.setFrame(4);
  p.paint(r, s, o, cam, {0, 0, 800, 600}, true, true);
  EXPECT_EQ(r.uploads[kSlotSurface], 2);
  EXPECT_EQ(r.grids, 3);
  EXPECT_GT(r.lineCalls, 0);
}

TEST(ViewerViewportPainter, WithoutDrawsTheUndeformedSlotAndNoCarrier) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  RecordingRenderer r;
  ViewportPainter p;
  ViewOptions o;
  o.path = false;
  p.paint(r, s, o, OrbitCamera{}, {0, 0, 400, 600}, false, false);
  EXPECT_EQ(r.draws[kSlotUndeformed], 1);
  EXPECT_EQ(r.draws.count(kSlotSurface), 0u);
  EXPECT_EQ(r.pointCalls, 0);
}

TEST(ViewerViewportPainter, GhostsAreTheKNearestAndTransparent) {
  Session s;
  ASSERT_TRUE(s.open(fixtures::sourceDir() + "/assets/ball/ball.json")) << s.error();
  s.setFrame(20);
  RecordingRenderer r;
  ViewportPainter p;
  ViewOptions o;
  o.ghosts = true;
  o.ghostCount = 2;
  p.paint(r, s, o, OrbitCamera{}, {0, 0, 800, 600}, true, true);
  int ghosts = 0;
  for (const auto& [slot, n] : r.draws)
    if (slot >= kSlotGhostFirst) {
      ++ghosts;
      EXPECT_LT(r.alpha[slot], 1.0f);
    }
  EXPECT_EQ(ghosts, 2);
  o.ghostCount = 0;  // all
  RecordingRenderer all;
  p.paint(all, s, o, OrbitCamera{}, {0, 0, 800, 600}, true, true);
  int allGhosts = 0;
  for (const auto& [slot, n] : all.draws) allGhosts += slot >= kSlotGhostFirst;
  EXPECT_EQ(allGhosts, s.rig().instanceCount(0));  // no instance at frame 20
}

TEST(ViewerViewportPainter, SelectionAndPathMarks) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.changeSelection([](Selection& x) { x.selectOnly(3); });
  RecordingRenderer r;
  ViewportPainter p;
  ViewOptions o;
  p.paint(r, s, o, OrbitCamera{}, {0, 0, 800, 600}, true, true);
  // Cage points (hidden, visible, selected) + path ticks, instance marks, tracker.
  EXPECT_GE(r.pointCalls, 5);
  EXPECT_GE(r.points, static_cast<std::size_t>(s.carrierPointCount() + 17 + 1 + 1));
}
