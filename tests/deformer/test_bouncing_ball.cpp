// The paper's claim (§III-B, §IV): pose instances authored on the first bounce
// only — stretched before contact, squashed at contact, stretched after — make
// the deformation come back on every later bounce, with the same sign and less
// of it as the bounces decay, and die out as the ball comes to rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "deformer/rig.h"
#include "scene/starter_scene.h"
#include "fixtures.h"
#include "support/blender_curves.h"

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
  ASSERT_LT(ball.contacts.back(), frames - 30);                       // a stretch of rest at the end

  Scene s = test::makeScene(
      0, frames - 1, [&](int f) { return Eigen::Vector3d(0, ball.height[static_cast<std::size_t>(f)], 0); }, kFps);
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
  struct Phases {
    double before, squash, after;
  };
  auto phases = [&](int c) { return Phases{std::max(at(c - 2), at(c - 1)), at(c), std::max(at(c + 1), at(c + 2))}; };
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

// ---------------------------------------------------------------------------
// The first shot an animator makes (docs/examples.md, docs/blender.md): a ball
// keyed as Blender keys it, three sculpts on the first bounce and a null where
// it rests, and a new layer's every default. Nothing is tuned.
namespace {

constexpr double kHalf = 0.25;  // the ball of the Blender walkthrough has radius 0.25
constexpr int kContacts[] = {13, 37, 55};
constexpr int kApexes[] = {25, 46};

/// The shot: drop from 2, contacts at 13, 37 and 55, apexes 1.2 and
/// 0.6, at rest from 55; X travels 0 → 3 over frames 1..72 with Blender's
/// default ease. `vector`: Vector handles at the contacts.
Scene firstShot(bool vector) {
  const std::vector<test::BezierKey> height = test::firstShotHeightKeys(vector);
  const std::vector<test::BezierKey> forward = test::firstShotForwardKeys();
  Scene s = test::makeScene(
      1, 72, [&](int f) { return Eigen::Vector3d(test::bezierCurve(forward, f), test::bezierCurve(height, f), 0); });
  s.cage = test::makeCube(kHalf);
  Layer l = makeStarterLayer("squash-stretch");
  // Volume-kept sculpts with the height/width ratios r = s^1.5; the
  // squash about the bottom, as an artist pushes a ball into the ground.
  auto stretched = [](double ratio) {
    const double s = std::pow(ratio, 2.0 / 3.0);
    Points3d p = test::makeCube(kHalf).restPositions;
    p.col(0) /= std::sqrt(s);
    p.col(1) *= s;
    p.col(2) /= std::sqrt(s);
    return p;
  };
  Points3d squash = stretched(0.42);
  squash.col(1).array() += -kHalf - squash.col(1).minCoeff();
  l.instances = {test::sculpt("stretch-before", 12, stretched(1.59)), test::sculpt("squash", 13, squash),
                 test::sculpt("stretch-after", 14, stretched(1.48)), test::nullInstance("at-rest", 70)};
  s.layers = {l};
  return s;
}

/// Height over width of the evaluated cage at every frame of the shot (index = frame).
std::vector<double> heightOverWidth(const Scene& s) {
  RigOptions o;
  o.buildRefiner = false;
  const Rig rig = Rig::compile(s, o);
  auto ws = rig.makeWorkspace();
  Points3d cage(8, 3);
  std::vector<double> out(static_cast<std::size_t>(s.animation.range.last) + 1, 0.0);
  for (int f = s.animation.range.first; f <= s.animation.range.last; ++f) {
    rig.evaluateCage(f, *ws, cage);
    const double h = cage.col(1).maxCoeff() - cage.col(1).minCoeff();
    const double w = cage.col(0).maxCoeff() - cage.col(0).minCoeff();
    out[static_cast<std::size_t>(f)] = h / w;
  }
  return out;
}

}  // namespace

class FirstShot : public ::testing::TestWithParam<bool> {};

TEST_P(FirstShot, SquashesOnEveryContactAndNowhereElse) {
  const std::vector<double> r = heightOverWidth(firstShot(GetParam()));
  auto at = [&](int f) { return r[static_cast<std::size_t>(f)]; };
  EXPECT_NEAR(at(12), 1.59, 1e-9);
  EXPECT_NEAR(at(13), 0.42, 1e-9);
  EXPECT_NEAR(at(14), 1.48, 1e-9);
  // The effect comes back by itself on the later contacts, dying out.
  EXPECT_LE(at(37), 0.85);
  EXPECT_GE(at(55), at(37));
  EXPECT_LT(at(55), 0.95);
  // "Squashed" and "round" as the outcome measures them: 5% from round.
  for (int c : kContacts) {
    SCOPED_TRACE("contact " + std::to_string(c));
    EXPECT_GE(at(c - 1), 0.95) << "squashed before it touches the ground";
  }
  EXPECT_GT(at(38), 1.05) << "stretched as it leaves the ground";
  for (int a : kApexes) EXPECT_NEAR(at(a), 1.0, 0.05) << "apex " << a;
  for (int f = 1; f <= 72; ++f) {
    EXPECT_GE(at(f), 0.42 - 1e-9) << f;
    EXPECT_LE(at(f), 1.59 + 1e-9) << f;
  }
  for (int f = 56; f <= 72; ++f) EXPECT_NEAR(at(f), 1.0, 1e-3) << "at rest, frame " << f;
}

INSTANTIATE_TEST_SUITE_P(BlenderKeys, FirstShot, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "VectorContacts" : "DefaultBezier"; });

TEST(FirstShot, OldStarterPoseSpaceFailsTheShot) {
  // What a new layer was before: height, direction and speed over the shot's
  // spread, central differences, exact weights. The shot shows why it changed:
  // the second contact stretches instead of squashing.
  Scene s = firstShot(false);
  Layer& l = s.layers[0];
  l.poseSpace.features = {{FeatureKind::Position, {false, true, false}, ""},
                          {FeatureKind::Direction, {false, true, false}, ""},
                          {FeatureKind::Speed, {true, true, true}, ""}};
  l.poseSpace.difference = VelocityDifference::Central;
  l.poseSpace.normalisation = Normalisation::StdDev;
  l.weights = WeightMode::Exact;
  const std::vector<double> r = heightOverWidth(s);
  EXPECT_GT(r[37], 0.95);
}
namespace {

// The physically simulated ball of the first test as a new layer's every
// default sees it, sculpted on the first contact, a null where it rests.
Scene simulatedShot(const Ball& ball, int frames) {
  Scene s = test::makeScene(
      0, frames - 1, [&](int f) { return Eigen::Vector3d(0, ball.height[static_cast<std::size_t>(f)], 0); }, kFps);
  Layer l = makeStarterLayer("squash-stretch");
  const int c1 = ball.contacts[0];
  Points3d squash = test::scaledCube(1.3, 0.6, 1.3);
  squash.col(1).array() += -0.5 - squash.col(1).minCoeff();
  l.instances = {test::sculpt("anticipation", c1 - 1, test::scaledCube(0.85, 1.35, 0.85)),
                 test::sculpt("squash", c1, squash),
                 test::sculpt("follow-through", c1 + 1, test::scaledCube(0.85, 1.35, 0.85)),
                 test::nullInstance("at-rest", frames - 1)};
  s.layers = {l};
  return s;
}

int apexOf(const Ball& ball, std::size_t b) { return (ball.contacts[b] + ball.contacts[b + 1]) / 2; }

// The peaks of the spans where a sculpt comes back in mid-air: around a later
// hop's apex, not on the ground.
std::vector<int> midAirRecurrences(const Scene& s, const Ball& ball) {
  RigOptions o;
  o.buildRefiner = false;
  const Rig rig = Rig::compile(s, o);
  std::vector<int> peaks;
  for (const Recurrence& r : rig.diagnostics(0).recurrences)
    for (const FrameSpan& span : r.spans) {
      const bool onTheGround =
          std::find(ball.contacts.begin(), ball.contacts.end(), span.peakFrame) != ball.contacts.end();
      bool inTheAir = false;
      for (std::size_t b = 1; b + 1 < ball.contacts.size(); ++b)
        inTheAir |= span.first <= apexOf(ball, b) && apexOf(ball, b) <= span.last;
      if (inTheAir && !onTheGround) peaks.push_back(span.peakFrame);
    }
  return peaks;
}

// Every contact squashed, less each time (the first three below 0.95), every
// later apex round, no frame beyond the sculpts.
void expectBouncesSquashOnlyOnTheGround(const Scene& s, const Ball& ball, int frames) {
  const std::vector<double> r = heightOverWidth(s);
  auto at = [&](int f) { return r[static_cast<std::size_t>(f)]; };
  const double squashed = 0.6 / 1.3;
  EXPECT_NEAR(at(ball.contacts[0]), squashed, 1e-9);
  for (std::size_t b = 1; b + 1 < ball.contacts.size(); ++b) {
    const int c = ball.contacts[b];
    SCOPED_TRACE("contact " + std::to_string(b + 1) + " at frame " + std::to_string(c));
    EXPECT_GE(at(c), at(ball.contacts[b - 1]) - 1e-9) << "more squashed than the contact before";
    if (b <= 3) {
      EXPECT_LT(at(c), 0.95);
    }
    EXPECT_NEAR(at(apexOf(ball, b)), 1.0, 0.05) << "apex " << apexOf(ball, b);
  }
  for (int f = 0; f < frames; ++f) {
    EXPECT_GE(at(f), squashed - 1e-9) << f;
    EXPECT_LE(at(f), 1.35 / 0.85 + 1e-9) << f;
  }
}

}  // namespace

// A new layer's defaults, no hand-set scale or σ, on a physically simulated
// ball whose first contact is fast (8 m/s) and whose later hops are low: the
// pose is the motion's (velocity, speed, acceleration), so an apex (no speed,
// gravity's pull) sits by the resting null, and nothing comes back mid-air.
TEST(BouncingBall, ANewLayersDefaultsSquashOnTheGroundAlone) {
  const int frames = 150;
  const Ball ball = simulate(frames);
  const Scene s = simulatedShot(ball, frames);
  EXPECT_TRUE(midAirRecurrences(s, ball).empty());
  expectBouncesSquashOnlyOnTheGround(s, ball, frames);
}

// Where a sculpt does come back in mid-air — here because height is in the
// pose, σ is half the suggestion, and a fast first contact puts the low hops'
// apexes nearer the take-off's height than the rest's — the diagnostics name those frames (what
// `inspect`, the viewer and the add-on show), and a null at each named peak,
// the one click they offer (again while the list is not empty), makes the
// ball round there while every contact still squashes less and less.
TEST(BouncingBall, TheNullsTheDiagnosticsAskForMakeTheAirRound) {
  const int frames = 150;
  const Ball ball = simulate(frames);
  Scene s = simulatedShot(ball, frames);
  Layer& l = s.layers[0];
  l.poseSpace.features[1] = {FeatureKind::Position, {false, true, false}, ""};
  RigOptions o;
  o.buildRefiner = false;
  l.sigma = Rig::compile(s, o).diagnostics(0).suggestedSigma / 2;
  ASSERT_FALSE(midAirRecurrences(s, ball).empty()) << "the low hops' apexes are listed";
  // Click "null here" on every listed frame, solve, look again: a new null
  // moves the solve, so a second look may list a frame the first did not.
  for (int round = 0; round < 3; ++round)
    for (int f : midAirRecurrences(s, ball))
      s.layers[0].instances.push_back(test::nullInstance("air-" + std::to_string(f), f));
  EXPECT_TRUE(midAirRecurrences(s, ball).empty());
  expectBouncesSquashOnlyOnTheGround(s, ball, frames);
}
