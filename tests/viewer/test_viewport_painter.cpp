// What a viewport draws, recorded through the renderer interface (no GPU).
#include <gtest/gtest.h>

#include <map>

#include "viewer/core/stats_line.h"

#include "session_fixtures.h"
#include "viewer/core/overlay_geometry.h"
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
    lineVertices.insert(lineVertices.end(), v.begin(), v.end());
  }
  void drawPoints(std::span<const OverlayVertex> v, float, bool) override {
    ++pointCalls;
    points += v.size();
    pointVertices.insert(pointVertices.end(), v.begin(), v.end());
  }
  std::vector<OverlayVertex> lineVertices, pointVertices;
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
  s.sculpt().setFrame(4);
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
  s.sculpt().setFrame(20);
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
  EXPECT_EQ(allGhosts, s.document().rig().instanceCount(0));  // no instance at frame 20
}

TEST(ViewerViewportPainter, SelectionAndPathMarks) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.sculpt().changeSelection([](Selection& x) { x.selectOnly(3); });
  RecordingRenderer r;
  ViewportPainter p;
  ViewOptions o;
  p.paint(r, s, o, OrbitCamera{}, {0, 0, 800, 600}, true, true);
  // Cage points (hidden, visible, selected) + path ticks, instance marks, tracker.
  EXPECT_GE(r.pointCalls, 5);
  EXPECT_GE(r.points, static_cast<std::size_t>(s.view().carrierPointCount() + 17 + 1 + 1));
}

namespace {

// Every drawn vertex is at one of `allowed`'s rows (float precision), and
// every row is drawn.
void expectDrawnAt(const std::vector<OverlayVertex>& drawn, const Points3d& allowed, const std::string& what) {
  std::vector<bool> seen(static_cast<std::size_t>(allowed.rows()), false);
  for (const OverlayVertex& v : drawn) {
    const Eigen::Vector3d p(v.x, v.y, v.z);
    int nearest = 0;
    for (int i = 1; i < allowed.rows(); ++i)
      if ((allowed.row(i).transpose() - p).norm() < (allowed.row(nearest).transpose() - p).norm()) nearest = i;
    ASSERT_LT((allowed.row(nearest).transpose() - p).norm(), 1e-5) << what << ": a vertex drawn at " << p.transpose();
    seen[static_cast<std::size_t>(nearest)] = true;
  }
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_TRUE(seen[i]) << what << ": point " << i << " not drawn";
}

void grabFirstPointUp(Session& s) {
  s.sculpt().changeSelection([](Selection& sel) { sel.selectOnly(0); });
  OrbitCamera cam;
  cam.frame(s.view().currentBounds(), 4.0 / 3.0);
  s.sculpt().beginTransform(TransformMode::Grab, {400, 300}, cam, {0, 0, 800, 600});
  s.sculpt().tool().toggleAxis(Axis::Y);
  for (char c : std::string("0.4")) s.sculpt().tool().typeCharacter(c);
  s.sculpt().updateTransform();
  s.sculpt().confirmTransform();
  ASSERT_TRUE(s.sculpt().editPending());
}

}  // namespace

// W: the editable viewport without deformation shows the cage (and a lattice)
// at rest, not the sculpt, and the stats report the undeformed volume.
TEST(ViewerViewportPainter, WithoutShowsTheUndeformedCageLatticeAndVolume) {
  for (const bool lattice : {false, true}) {
    // The punch's one layer is a lattice layer; the ball's a cage layer.
    const std::string name = lattice ? "punch" : "ball";
    Session s;
    ASSERT_TRUE(s.open(fixtures::sourceDir() + "/assets/" + name + "/" + name + ".json")) << s.error();
    ASSERT_EQ(s.sculpt().activeIsLattice(), lattice);
    s.sculpt().setFrame(lattice ? 30 : 15);
    grabFirstPointUp(s);
    ViewOptions o;
    o.path = false;
    o.comparison = Comparison::Without;
    RecordingRenderer r;
    ViewportPainter p;
    p.paint(r, s, o, OrbitCamera{}, {0, 0, 800, 600}, false, true);
    const FrameOutput& rest = s.view().undeformed();
    ASSERT_FALSE(rest.worldCage.isApprox(s.view().output().worldCage));
    std::vector<OverlayVertex> cageLines(
        r.lineVertices.begin(),
        r.lineVertices.begin() + 2 * static_cast<long>(cageEdges(s.document().scene().cage).size()));
    expectDrawnAt(cageLines, rest.worldCage, lattice ? "cage (lattice layer)" : "cage");
    expectDrawnAt(r.pointVertices, rest.carrierWorld, lattice ? "lattice points" : "cage points");
    EXPECT_EQ(r.draws[kSlotUndeformed], 1);
    EXPECT_EQ(r.draws.count(kSlotSurface), 0u);

    FrameStats stats;
    const std::vector<std::string> without = statsParts(s.view(), o, stats);
    EXPECT_EQ(without[2], "volume 100.0%");
    o.comparison = Comparison::With;
    EXPECT_NE(statsParts(s.view(), o, stats)[2], "volume 100.0%");
  }
}

TEST(ViewerStatsLine, WrapsInsteadOfCutting) {
  const auto width = [](const std::string& t) { return 7.0 * static_cast<double>(t.size()); };
  const std::vector<std::string> parts{"evaluate 0.19 ms + upload 0.020 ms", "1538 vertices (level 2, limit)",
                                       "volume 97.3%", "60 fps"};
  const auto wide = wrapParts(parts, "   ", 2000, width);
  ASSERT_EQ(wide.size(), 1u);
  EXPECT_EQ(wide[0], "evaluate 0.19 ms + upload 0.020 ms   1538 vertices (level 2, limit)   volume 97.3%   60 fps");
  // 260 pixels: the viewport left of a 380-pixel sidebar in a 640-pixel window.
  const auto narrow = wrapParts(parts, "   ", 260, width);
  ASSERT_EQ(narrow.size(), 3u);
  EXPECT_EQ(narrow[0], parts[0]);
  EXPECT_EQ(narrow[1], parts[1]);
  EXPECT_EQ(narrow[2], "volume 97.3%   60 fps");
  for (const std::string& line : narrow) EXPECT_LE(width(line), 260.0) << line;
  // Narrower than a part: the part is a line of its own, never dropped.
  const auto tiny = wrapParts(parts, "   ", 10, width);
  EXPECT_EQ(tiny, parts);
  EXPECT_TRUE(wrapParts({}, "   ", 100, width).empty());
}
