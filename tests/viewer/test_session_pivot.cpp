// The session passes its pivot to S and R: a stretch about the ground keeps
// the cage's lowest vertex where it was, about the median it pushes it down.
#include <gtest/gtest.h>

#include "session_fixtures.h"
#include "viewer/core/session.h"

using namespace squashpose;
using namespace squashpose::viewer;

namespace {

const Viewport kView{0, 0, 800, 600};

double lowestAfterStretch(PivotMode mode) {
  Session s;
  EXPECT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.sculpt().setFrame(9);
  s.sculpt().changeSelection([](Selection& sel) { sel.selectAll(); });
  s.sculpt().pivot().mode = mode;
  OrbitCamera camera;
  s.sculpt().beginTransform(TransformMode::Scale, {400, 300}, camera, kView);
  EXPECT_TRUE(s.sculpt().tool().active());
  s.sculpt().tool().toggleAxis(Axis::Y);
  for (char c : std::string("1.5")) s.sculpt().tool().typeCharacter(c);
  s.sculpt().updateTransform();
  s.sculpt().confirmTransform();
  return s.view().carrierWorld().col(1).minCoeff();
}

}  // namespace

TEST(ViewerSessionPivot, AStretchAboutTheGroundKeepsTheFeetDown) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.sculpt().setFrame(9);
  const double lowest = s.view().carrierWorld().col(1).minCoeff();
  EXPECT_NEAR(lowestAfterStretch(PivotMode::Ground), lowest, 1e-9);
  EXPECT_LT(lowestAfterStretch(PivotMode::MedianPoint), lowest - 0.05);
}

TEST(ViewerSessionPivot, TheContextCarriesTheActivePointAndCursor) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.sculpt().changeSelection([](Selection& sel) { sel.selectOnly(3); });
  s.sculpt().pivot().mode = PivotMode::IndividualOrigins;
  s.sculpt().pivot().cursor = Eigen::Vector3d(1, 2, 3);
  const PivotContext c = s.sculpt().pivotContext();
  EXPECT_EQ(c.activePoint, 3);
  EXPECT_EQ(c.cursor, Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(c.edges.empty());  // the cage's edges, for the groups
}

TEST(ViewerSessionSigma, StoringSaysWhenAFollowingSigmaMovedAndALockedOneStays) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  ASSERT_FALSE(s.document().scene().layers[0].sigma.has_value());  // following the suggestion
  s.sculpt().setFrame(9);
  ASSERT_TRUE(s.sculpt().storeNullInstance()) << s.error();
  EXPECT_NE(s.message().find("sigma follows the suggestion and moved 1 -> "), std::string::npos) << s.message();
  // Locked at its value in one edit: the next instance leaves it alone.
  const double sigma = s.document().rig().diagnostics(0).sigma;
  ASSERT_TRUE(s.document().editLayer(
      0, [&](scene::Layer& l) { l.sigma = sigma; }, "lock sigma"));
  s.sculpt().setFrame(5);
  ASSERT_TRUE(s.sculpt().storeNullInstance()) << s.error();
  EXPECT_EQ(s.message().find("sigma"), std::string::npos) << s.message();
  EXPECT_EQ(s.document().rig().diagnostics(0).sigma, sigma);
  ASSERT_TRUE(s.document().undo());
  ASSERT_TRUE(s.document().undo());
  EXPECT_FALSE(s.document().scene().layers[0].sigma.has_value());
}
