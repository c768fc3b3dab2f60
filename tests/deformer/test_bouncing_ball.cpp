// The paper's claim (§III-B, §IV): pose instances authored on the first bounce
// only — stretched before contact, squashed at contact, stretched after — make
// the deformation come back on every later bounce, with the same sign and less
// of it as the bounces decay, and die out as the ball comes to rest.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "deformer/rig.h"
#include "fixtures.h"

using namespace squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;

namespace {

constexpr double kFps = 24, kG = 9.81, kRestitution = 0.7, kRadius = 0.5;

struct Ball {
  std::vector<double> height;  ///< centre height per frame (frame f at index f)
  std::vector<int> contacts;   ///< frames at which the ball touches the ground
};

// Dropped from rest; every flight between contacts is an exact ballistic arc
// y(s) = g/2 · s · (T − s). Each flight lasts kRestitution times the previous
// one (rounded to whole frames, so that each contact falls on a frame as a
// keyed animation would have it); take-off speed g·T/2 then decays by the same
// factor. Once a flight would last under 4 frames the ball lies still. (The
// central-difference speed at a contact frame is g/4 · (T_out − T_in), so the
// rounded flights are chosen such that these differences keep shrinking.)
Ball simulate(int frames) {
  Ball b;
  const int firstContact = 20;
  std::vector<int> flights;
  for (double d = 30; std::lround(d) >= 4; d *= kRestitution) flights.push_back(static_cast<int>(std::lround(d)));
  b.contacts = {firstContact};
  for (int d : flights) b.contacts.push_back(b.contacts.back() + d);
  const double dt = 1 / kFps;
  for (int f = 0; f < frames; ++f) {
    double y = 0;
    if (f < firstContact) {
      y = 0.5 * kG * (firstContact * dt) * (firstContact * dt) - 0.5 * kG * (f * dt) * (f * dt);
    } else {
      for (std::size_t k = 0; k + 1 < b.contacts.size(); ++k)
        if (f >= b.contacts[k] && f < b.contacts[k + 1]) {
          const double s = (f - b.contacts[k]) * dt, T = flights[k] * dt;
          y = 0.5 * kG * s * (T - s);
        }
    }
    b.height.push_back(kRadius + y);
  }
  return b;
}

// Stretch > 0, squash < 0: vertical minus horizontal extent change of the local cage.
double stretch(const Points3d& local) {
  const double ext = local.col(1).maxCoeff() - local.col(1).minCoeff();
  const double wide = local.col(0).maxCoeff() - local.col(0).minCoeff();
  return (ext - 1.0) - (wide - 1.0);
}

}  // namespace

TEST(BouncingBall, DeformationReappearsOnLaterBouncesSmallerAndDiesOut) {
  const int frames = 150;
  const Ball ball = simulate(frames);
  ASSERT_GE(ball.contacts.size(), 5u);
  auto flight = [&](std::size_t k) { return ball.contacts[k + 1] - ball.contacts[k]; };
  for (std::size_t k = 1; k + 2 < ball.contacts.size(); ++k)
    ASSERT_LT(flight(k) - flight(k + 1), flight(k - 1) - flight(k));  // contact speeds shrink
  ASSERT_LT(ball.contacts.back(), frames - 30);  // a stretch of rest at the end

  Scene s = test::makeScene(0, frames - 1, [&](int f) {
    return Eigen::Vector3d(0, ball.height[static_cast<std::size_t>(f)], 0);
  }, kFps);
  Layer l;
  l.name = "squash-stretch";
  l.sigma = 1.0;
  l.poseSpace.features = {{FeatureKind::Position, {false, true, false}, ""},
                          {FeatureKind::Direction, {false, true, false}, ""},
                          {FeatureKind::Speed, {true, true, true}, ""}};
  // The pose space as an artist would tune it (the paper: "exploring a variety
  // of widths ... for the space"). Central differences make a contact frame
  // low and *slow* ((v_out − v_in)/2), so height must be resolved finely (0.1 m)
  // or the low frames of small bounces would look like contact, and rest differs
  // from contact mainly by direction (0 against −1), so direction is strict.
  l.poseSpace.normalisation = Normalisation::Explicit;
  l.poseSpace.scales = {0.1, 0.3, 2.5};
  const int c1 = ball.contacts[0];
  l.instances = {test::sculpt("anticipation", c1 - 1, test::scaledCube(0.85, 1.35, 0.85)),
                 test::sculpt("squash", c1, test::scaledCube(1.3, 0.6, 1.3)),
                 test::sculpt("follow-through", c1 + 1, test::scaledCube(0.85, 1.35, 0.85))};
  s.layers = {l};
  RigOptions o;
  o.buildRefiner = false;
  const Rig rig = Rig::compile(s, o);

  std::vector<double> m(frames);
  auto ws = rig.makeWorkspace();
  Points3d world(8, 3);
  for (int f = 0; f < frames; ++f) {
    rig.evaluateCage(f, *ws, world);
    m[static_cast<std::size_t>(f)] = stretch(world.rowwise() - rig.objectTransform(f).translation().transpose());
  }
  auto at = [&](int f) { return m[static_cast<std::size_t>(f)]; };
  EXPECT_NEAR(at(c1), 0.6 - 1.3, 1e-9);  // exact at the instances
  EXPECT_NEAR(at(c1 - 1), 1.35 - 0.85, 1e-9);
  EXPECT_NEAR(at(c1 + 1), 1.35 - 0.85, 1e-9);

  // Per bounce: the stretch just before contact, the squash at contact, the
  // stretch just after.
  struct Phases { double before, squash, after; };
  auto phases = [&](int c) {
    return Phases{std::max(at(c - 2), at(c - 1)), at(c), std::max(at(c + 1), at(c + 2))};
  };
  // Bounces 2 and 3: all three come back with the authored signs, each weaker
  // than on the bounce before.
  Phases previous = phases(c1);
  for (std::size_t b = 1; b <= 2; ++b) {
    const Phases p = phases(ball.contacts[b]);
    SCOPED_TRACE("bounce " + std::to_string(b + 1) + " at frame " + std::to_string(ball.contacts[b]));
    EXPECT_GT(p.before, 0.01);
    EXPECT_LT(p.squash, -0.01);
    EXPECT_GT(p.after, 0.01);
    EXPECT_LT(p.before, previous.before);
    EXPECT_GT(p.squash, previous.squash);
    EXPECT_LT(p.after, previous.after);
    previous = p;
  }
  // The squash keeps fading over every later bounce (the last contact is the
  // landing, which no flight follows), and at rest nothing is left.
  for (std::size_t b = 1; b + 1 < ball.contacts.size(); ++b) {
    SCOPED_TRACE("bounce " + std::to_string(b + 1));
    EXPECT_LT(at(ball.contacts[b]), 0.0);
    EXPECT_GT(at(ball.contacts[b]), at(ball.contacts[b - 1]));
  }
  const double first = std::abs(at(c1));
  for (int f = ball.contacts.back() + 1; f < frames; ++f) EXPECT_LT(std::abs(at(f)), 0.02 * first) << f;
  // High in the air the ball is round.
  EXPECT_LT(std::abs(at(0)), 1e-3 * first);
}
