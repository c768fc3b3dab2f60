// Playing or scrubbing under "lower level" shows the surface at the moving
// level and returns to the display level when the frame stops changing; under
// "skip frames" the level never changes. Vertex counts are checked against the
// closed form of uniform Catmull-Clark refinement of the all-quad ball cage
// (V' = V + E + F, E' = 2E + 4F, F' = 4F), not against the refiner.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

#include "session_fixtures.h"
#include "viewer/core/session.h"

using namespace squashpose;
using namespace squashpose::viewer;

namespace {

int quadCageVerticesAtLevel(const cage::Cage& cage, int level) {
  std::set<std::pair<int, int>> edges;
  int offset = 0;
  for (int count : cage.faceVertexCounts) {
    for (int k = 0; k < count; ++k) {
      const int a = cage.faceVertexIndices[offset + k], b = cage.faceVertexIndices[offset + (k + 1) % count];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
    offset += count;
  }
  long long v = cage.vertexCount(), e = static_cast<long long>(edges.size()), f = cage.faceCount();
  for (int l = 0; l < level; ++l) {
    v = v + e + f;
    e = 2 * e + 4 * f;
    f = 4 * f;
  }
  return static_cast<int>(v);
}

void expectConsistentSurface(const Session& s) {
  const int n = s.view().refiner().outputVertexCount();
  ASSERT_EQ(s.view().output().positions.rows(), n);
  const auto& tris = s.view().triangles();
  ASSERT_FALSE(tris.empty());
  EXPECT_LT(*std::max_element(tris.begin(), tris.end()), static_cast<std::uint32_t>(n));
}

void openAtLevel(Session& s, int level) {
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  DisplaySettings d = s.view().display();
  d.level = level;
  d.limit = false;
  ASSERT_TRUE(s.view().setDisplay(d, false)) << s.error();
}

}  // namespace

TEST(ViewerMotion, SkipFramesKeepsTheDisplayLevelWhilePlaying) {
  Session s;
  openAtLevel(s, 3);
  const int atThree = quadCageVerticesAtLevel(s.document().scene().cage, 3);
  s.view().timeline().togglePlay();
  s.sculpt().tick(0.2);
  EXPECT_EQ(s.view().shownLevel(), 3);
  EXPECT_EQ(s.view().refiner().outputVertexCount(), atThree);
  expectConsistentSurface(s);
}

TEST(ViewerMotion, LowerLevelWhilePlayingAndBackWhenStopped) {
  for (int moving = 0; moving <= 2; ++moving) {
    SCOPED_TRACE(moving);
    Session s;
    openAtLevel(s, 3);
    s.sculpt().setFrame(5);
    const Points3f idle = s.view().output().positions;
    s.view().setMotionPolicy(MotionPolicy::LowerLevel, moving);
    EXPECT_EQ(s.view().shownLevel(), 3) << "idle stays at the display level";
    s.view().timeline().togglePlay();
    s.sculpt().tick(0.0);
    EXPECT_EQ(s.view().shownLevel(), moving);
    EXPECT_EQ(s.view().refiner().outputVertexCount(), quadCageVerticesAtLevel(s.document().scene().cage, moving));
    expectConsistentSurface(s);
    s.sculpt().tick(1.0 / 24);
    EXPECT_EQ(s.view().frame(), 6);
    s.view().timeline().stop();
    s.sculpt().setFrame(5);
    s.sculpt().tick(0.0);
    EXPECT_EQ(s.view().shownLevel(), 3);
    EXPECT_EQ(s.view().refiner().outputVertexCount(), quadCageVerticesAtLevel(s.document().scene().cage, 3));
    expectConsistentSurface(s);
    EXPECT_EQ(s.view().output().positions, idle) << "back at the display level, the frame is as before playing";
  }
}

TEST(ViewerMotion, ScrubbingLowersTheLevelToo) {
  Session s;
  openAtLevel(s, 2);
  s.view().setMotionPolicy(MotionPolicy::LowerLevel, 0);
  s.view().timeline().setScrubbing(true);
  s.sculpt().tick(0.0);
  EXPECT_EQ(s.view().shownLevel(), 0);
  EXPECT_EQ(s.view().refiner().outputVertexCount(), s.document().scene().cage.vertexCount());
  s.sculpt().setFrame(9);
  expectConsistentSurface(s);
  s.view().timeline().setScrubbing(false);
  s.sculpt().tick(0.0);
  EXPECT_EQ(s.view().shownLevel(), 2);
  expectConsistentSurface(s);
}

TEST(ViewerMotion, AMovingLevelNotBelowTheDisplayLevelChangesNothing) {
  Session s;
  openAtLevel(s, 1);
  s.view().setMotionPolicy(MotionPolicy::LowerLevel, 1);
  s.view().timeline().togglePlay();
  s.sculpt().tick(0.0);
  EXPECT_EQ(s.view().shownLevel(), 1);
  s.view().setMotionPolicy(MotionPolicy::LowerLevel, 4);
  EXPECT_EQ(s.view().display().movingLevel, 4);
  EXPECT_EQ(s.view().shownLevel(), 1);
  EXPECT_EQ(s.view().refiner().outputVertexCount(), quadCageVerticesAtLevel(s.document().scene().cage, 1));
}

// A display change while playing at the lowered level is the new display
// level once playback stops (the parked surface is not brought back).
TEST(ViewerMotion, ADisplayChangeWhileLoweredIsKept) {
  Session s;
  openAtLevel(s, 3);
  s.view().setMotionPolicy(MotionPolicy::LowerLevel, 1);
  s.view().timeline().togglePlay();
  s.sculpt().tick(0.0);
  ASSERT_EQ(s.view().shownLevel(), 1);
  DisplaySettings d = s.view().display();
  d.level = 2;
  ASSERT_TRUE(s.view().setDisplay(d, false)) << s.error();
  s.sculpt().tick(0.0);
  EXPECT_EQ(s.view().shownLevel(), 1);
  s.view().timeline().stop();
  s.sculpt().tick(0.0);
  EXPECT_EQ(s.view().shownLevel(), 2);
  EXPECT_EQ(s.view().refiner().outputVertexCount(), quadCageVerticesAtLevel(s.document().scene().cage, 2));
  expectConsistentSurface(s);
}

TEST(ViewerMotion, ThePolicyCarriesOverToTheNextScene) {
  Session s;
  openAtLevel(s, 3);
  s.view().setMotionPolicy(MotionPolicy::LowerLevel, 1);
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  EXPECT_EQ(s.view().display().whileMoving, MotionPolicy::LowerLevel);
  EXPECT_EQ(s.view().display().movingLevel, 1);
}
