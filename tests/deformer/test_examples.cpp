// The bundled examples (assets/ball, assets/walk, assets/punch; paper §IV) do
// what docs/examples.md says they do. Each test loads the scene as a user would,
// compiles a cage-only rig and measures the effect on the deformed cage: the
// shapes themselves, not the α values alone, so a wrong delta, a wrong sign or a
// wrong carrier mapping fails too. Frames are found from the scenes (instance
// names, ground contacts) rather than repeated here, so re-authoring the
// examples does not silently turn these into tests of nothing.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "deformer/rig.h"
#include "scene/scene.h"
#include "scene/scene_io.h"

namespace {

using squashpose::deformer::EnabledInstanceIndex;
using squashpose::deformer::Points3d;
using squashpose::deformer::Rig;
using squashpose::deformer::RigOptions;
using squashpose::scene::Scene;

std::string assetPath(const std::string& relative) {
  return std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/" + relative;
}

RigOptions cageOnly() {
  RigOptions options;
  options.buildRefiner = false;
  return options;
}

int layerIndex(const Scene& scene, const std::string& name) {
  for (int l = 0; l < static_cast<int>(scene.layers.size()); ++l)
    if (scene.layers[l].name == name) return l;
  ADD_FAILURE() << "no layer named " << name;
  return 0;
}

int instanceIndex(const Rig& rig, int layer, const std::string& name) {
  for (int i = 0; i < rig.instanceCount(layer); ++i)
    if (rig.instanceName(layer, EnabledInstanceIndex(i)) == name) return i;
  ADD_FAILURE() << "no instance named " << name << " in layer " << layer;
  return 0;
}

int instanceFrame(const Rig& rig, int layer, const std::string& name) {
  return rig.instanceFrame(layer, EnabledInstanceIndex(instanceIndex(rig, layer, name)));
}

/// Evaluates the world-space deformed cage and the undeformed one, M(t)·base(t).
struct Sampler {
  const Rig& rig;
  std::unique_ptr<Rig::Workspace> ws = rig.makeWorkspace();
  Points3d deformed{rig.cageVertexCount(), 3};

  const Points3d& at(int frame) {
    rig.evaluateCage(frame, *ws, deformed);
    return deformed;
  }
  Points3d undeformed(int frame) const {
    const Eigen::Affine3d m = rig.objectTransform(frame);
    const Points3d& base = rig.baseCage(frame);
    Points3d out(base.rows(), 3);
    for (Eigen::Index v = 0; v < base.rows(); ++v)
      out.row(v) = (m * Eigen::Vector3d(base.row(v).transpose())).transpose();
    return out;
  }
  /// Largest vertex displacement from the undeformed cage.
  double deformation(int frame) {
    const Points3d& d = at(frame);
    return (d - undeformed(frame)).rowwise().norm().maxCoeff();
  }
};

double extent(const Points3d& points, int axis) { return points.col(axis).maxCoeff() - points.col(axis).minCoeff(); }

double extentOf(const Points3d& points, const std::vector<int>& vertices, int axis) {
  double lo = INFINITY, hi = -INFINITY;
  for (int v : vertices) {
    lo = std::min(lo, points(v, axis));
    hi = std::max(hi, points(v, axis));
  }
  return hi - lo;
}

// ------------------------------------------------------------------ ball

class BallExample : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(squashpose::scene::loadScene(assetPath("ball/ball.json")));
    rig_ = new Rig(Rig::compile(*scene_, cageOnly()));
  }
  static void TearDownTestSuite() {
    delete rig_;
    delete scene_;
  }

  /// Frames on which the ball's centre comes down to its lowest height after
  /// being higher: the ground contacts, in order (the rest that follows the
  /// last one is not a contact).
  static std::vector<int> contacts() {
    const auto range = rig_->frames();
    double ground = INFINITY;
    for (int f = range.first; f <= range.last; ++f)
      ground = std::min(ground, rig_->objectTransform(f).translation().y());
    std::vector<int> out;
    for (int f = range.first + 1; f <= range.last; ++f)
      if (rig_->objectTransform(f).translation().y() < ground + 1e-9 &&
          rig_->objectTransform(f - 1).translation().y() > ground + 1e-9)
        out.push_back(f);
    return out;
  }

  static Scene* scene_;
  static Rig* rig_;
};
Scene* BallExample::scene_ = nullptr;
Rig* BallExample::rig_ = nullptr;

TEST_F(BallExample, HasTheAgreedShape) {
  ASSERT_EQ(rig_->layerCount(), 2);
  const int ss = layerIndex(*scene_, "squash-stretch");
  EXPECT_EQ(rig_->poseSpace(ss).dimensionNames.size(), 3u);  // velocity.y, speed.y, acceleration.y
  EXPECT_GE(contacts().size(), 4u) << "at least three bounces after the drop";
  EXPECT_GE(rig_->frames().count(), 90);
  EXPECT_EQ(rig_->fps(), 24.0);
  for (int l = 0; l < rig_->layerCount(); ++l)
    for (const std::string& w : rig_->diagnostics(l).warnings) ADD_FAILURE() << "layer " << l << ": " << w;
}

TEST_F(BallExample, SquashedAtFirstContactStretchedBeforeAndAfter) {
  const double rest = extent(scene_->cage.restPositions, 1);
  const int ss = layerIndex(*scene_, "squash-stretch");
  const int contact = contacts().front();
  EXPECT_EQ(instanceFrame(*rig_, ss, "squash"), contact);
  Sampler s{*rig_};
  EXPECT_LT(extent(s.at(contact), 1), 0.8 * rest);
  EXPECT_GT(extent(s.at(contact - 1), 1), 1.2 * rest);
  EXPECT_GT(extent(s.at(contact + 1), 1), 1.15 * rest);
  // Volume-preserving: wider when squashed, thinner when stretched.
  EXPECT_GT(extent(s.at(contact), 0), 1.1 * extent(scene_->cage.restPositions, 0));
  EXPECT_LT(extent(s.at(contact - 1), 2), 0.95 * extent(scene_->cage.restPositions, 2));
  // The squash keeps the ball on the ground: its lowest point stays where the
  // undeformed ball touches it.
  EXPECT_NEAR(s.at(contact).col(1).minCoeff(), s.undeformed(contact).col(1).minCoeff(), 1e-6);
}

TEST_F(BallExample, RoundAtEveryApexStretchedByTheFallsSpeed) {
  const double rest = extent(scene_->cage.restPositions, 1);
  const auto c = contacts();
  Sampler s{*rig_};
  auto height = [&](int f) { return rig_->objectTransform(f).translation().y(); };
  // At rest before the drop and at the top of every flight, the frame on
  // either side included, the ball is round within 5% — the first-shot
  // outcome's "round at the apex" (docs/design.md §3.9).
  std::vector<int> apexes = {rig_->frames().first};
  for (std::size_t k = 0; k + 1 < c.size(); ++k) {
    int top = c[k];
    for (int f = c[k]; f <= c[k + 1]; ++f)
      if (height(f) > height(top)) top = f;
    apexes.push_back(top);
  }
  for (int a : apexes)
    for (int f = std::max(a - 1, rig_->frames().first); f <= a + 1; ++f)
      EXPECT_NEAR(extent(s.at(f), 1), rest, 0.05 * rest) << "frame " << f << " by the apex at " << a;
  // The stretch is the motion's: falling from rest it grows with the speed,
  // frame by frame, up to the sculpt the frame before contact.
  for (int f = rig_->frames().first + 1; f < c[0]; ++f)
    EXPECT_GT(extent(s.at(f), 1), extent(s.at(f - 1), 1)) << "frame " << f;
}

TEST_F(BallExample, LaterBouncesDeformLessAndTheBallEndsAtRest) {
  const double rest = extent(scene_->cage.restPositions, 1);
  const auto c = contacts();
  Sampler s{*rig_};
  // Around each contact (the frame before, of, and after), how far the height
  // of the ball is from round.
  std::vector<double> around;
  for (int contact : c) {
    double worst = 0.0;
    for (int f = contact - 1; f <= contact + 1; ++f) worst = std::max(worst, std::abs(extent(s.at(f), 1) - rest));
    around.push_back(worst);
  }
  for (size_t k = 1; k < around.size(); ++k) {
    EXPECT_LT(around[k], around[0]) << "bounce " << k + 1;
    EXPECT_LE(around[k], around[k - 1] + 1e-9) << "bounce " << k + 1 << " deforms more than the one before";
  }
  // The later contacts are squashed too (the deformation is repeated, not
  // only on the taught bounce), if less.
  EXPECT_LT(extent(s.at(c[1]), 1), 0.9 * rest);
  // At rest at the end, nothing is left.
  EXPECT_LT(s.deformation(rig_->frames().last), 1e-9);
  // While it lies still, the squash-stretch layer is off altogether.
  const int ss = layerIndex(*scene_, "squash-stretch");
  Eigen::VectorXd a(rig_->instanceCount(ss));
  for (int f = c.back() + 1; f <= rig_->frames().last; ++f) {
    rig_->alphas(ss, f, a);
    for (int i = 0; i < a.size(); ++i) {
      if (scene_->layers[ss].instances[rig_->instanceSceneIndex(ss, EnabledInstanceIndex(i)).value()].kind !=
          squashpose::scene::InstanceShape::Null) {
        EXPECT_NEAR(a[i], 0.0, 1e-9) << "frame " << f << " " << rig_->instanceName(ss, EnabledInstanceIndex(i));
      }
    }
  }
}

TEST_F(BallExample, WobbleFollowsEachContactAndFades) {
  // The wobble bulges the ball sideways (+X), the only asymmetric shape in the
  // scene, so the centroid's offset from the ball's centre measures it.
  const int wl = layerIndex(*scene_, "wobble");
  const int taught = instanceFrame(*rig_, wl, "wobble");
  const auto c = contacts();
  Sampler s{*rig_};
  auto lean = [&](int f) { return s.at(f).col(0).mean() - rig_->objectTransform(f).translation().x(); };
  auto peak = [&](int from, int to) {
    double best = 0.0;
    for (int f = from; f <= to; ++f) best = std::max(best, lean(f));
    return best;
  };
  const double first = peak(c[0] + 1, c[1] - 1);
  const double second = peak(c[1] + 1, c[2] - 1);
  EXPECT_GT(first, 0.01);
  EXPECT_NEAR(lean(taught), first, 1e-12) << "the taught frame is the wobble's peak";
  EXPECT_GT(second, 0.2 * first) << "the wobble comes back after the second contact";
  EXPECT_LT(second, first);
  EXPECT_NEAR(lean(c[0]), 0.0, 1e-9) << "no wobble at the impact itself";
  EXPECT_NEAR(lean(rig_->frames().first), 0.0, 1e-9) << "none while falling";
}

TEST_F(BallExample, RefinedSurfaceSquashesToo) {
  RigOptions options;
  options.level = 1;
  Rig rig = Rig::compile(*scene_, options);
  auto ws = rig.makeWorkspace();
  const int n = rig.refiner().outputVertexCount();
  squashpose::cage::Points3f p(n, 3), nrm(n, 3);
  const int contact = contacts().front();
  rig.evaluate(rig.frames().last, *ws, p, nrm);
  const double round = p.col(1).maxCoeff() - p.col(1).minCoeff();
  rig.evaluate(contact, *ws, p, nrm);
  EXPECT_LT(p.col(1).maxCoeff() - p.col(1).minCoeff(), 0.8 * round);
  rig.evaluate(contact - 1, *ws, p, nrm);
  EXPECT_GT(p.col(1).maxCoeff() - p.col(1).minCoeff(), 1.2 * round);
}

// ------------------------------------------------------------------ walk

class WalkExample : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(squashpose::scene::loadScene(assetPath("walk/walk.json")));
    rig_ = new Rig(Rig::compile(*scene_, cageOnly()));
  }
  static void TearDownTestSuite() {
    delete rig_;
    delete scene_;
  }
  static constexpr int kCycle = 24;  // frames per walk cycle (two steps), as generated
  static Scene* scene_;
  static Rig* rig_;
};
Scene* WalkExample::scene_ = nullptr;
Rig* WalkExample::rig_ = nullptr;

TEST_F(WalkExample, HasTheAgreedShape) {
  ASSERT_EQ(rig_->layerCount(), 1);
  EXPECT_EQ(rig_->instanceCount(0), 6);
  EXPECT_FALSE(scene_->animation.perVertex.empty());
  EXPECT_EQ(scene_->animation.range.count(), 2 * kCycle);
  EXPECT_EQ(scene_->layers[0].poseSpace.tracker.kind, squashpose::scene::TrackerKind::Centroid);
  const auto& names = rig_->poseSpace(0).dimensionNames;
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names[0], "position.x");
  EXPECT_EQ(names[1], "position.z");
  EXPECT_GE(scene_->cage.faceCount(), 200);
  for (int n : scene_->cage.faceVertexCounts) EXPECT_EQ(n, 4);
  for (const std::string& w : rig_->diagnostics(0).warnings) ADD_FAILURE() << w;
}

TEST_F(WalkExample, TheHandTellsLeftStepsFromRightSteps) {
  // α of each instance over the shot: 1 at its own frame and a cycle later
  // (the deformation repeats on every step), small on the other foot's step.
  const auto range = rig_->frames();
  Eigen::VectorXd a(rig_->instanceCount(0));
  for (int i = 0; i < rig_->instanceCount(0); ++i) {
    const std::string& name = rig_->instanceName(0, EnabledInstanceIndex(i));
    const bool left = name.rfind("left", 0) == 0;
    ASSERT_TRUE(left || name.rfind("right", 0) == 0) << name;
    const int taught = rig_->instanceFrame(0, EnabledInstanceIndex(i));
    for (int repeat = taught; repeat <= range.last; repeat += kCycle) {
      rig_->alphas(0, repeat, a);
      EXPECT_NEAR(a[i], 1.0, 1e-6) << name << " at frame " << repeat;
    }
    // Steps: frames 1..12 (+24) put the left foot forward, 13..24 the right.
    // The frames either side of the change-over (the passing pose) blend both.
    for (int f = range.first; f <= range.last; ++f) {
      const int inCycle = (f - range.first) % kCycle;
      const bool leftStep = inCycle < kCycle / 2;
      const bool core = inCycle % (kCycle / 2) >= 2 && inCycle % (kCycle / 2) <= kCycle / 2 - 2;
      if (!core || leftStep == left) continue;
      rig_->alphas(0, f, a);
      EXPECT_LT(std::abs(a[i]), 0.3) << name << " active at frame " << f << " (other foot's step)";
    }
  }
}

TEST_F(WalkExample, SquashAndStretchRepeatOnEveryStep) {
  Sampler s{*rig_};
  const auto range = rig_->frames();
  for (int i = 0; i < rig_->instanceCount(0); ++i) {
    const std::string name = rig_->instanceName(0, EnabledInstanceIndex(i));
    const bool left = name.rfind("left", 0) == 0;
    const bool squash = name.find("squash") != std::string::npos;
    for (int f = rig_->instanceFrame(0, EnabledInstanceIndex(i)); f <= range.last; f += kCycle) {
      const Points3d& d = s.at(f);
      const Points3d u = s.undeformed(f);
      const double height = extent(d, 1) / extent(u, 1);
      if (squash) {
        EXPECT_LT(height, 0.92) << name << " at frame " << f;
      } else {
        EXPECT_GT(height, 1.05) << name << " at frame " << f;
      }
      // The squash leans over the stance foot: left (+X) on a left step.
      if (squash) {
        const double lean = d.col(0).mean() - u.col(0).mean();
        EXPECT_GT(left ? lean : -lean, 0.005) << name << " at frame " << f;
      }
    }
  }
  // The second cycle is the first one again, frame for frame.
  for (int f = range.first; f + kCycle <= range.last; ++f) {
    const Points3d first = s.at(f);
    EXPECT_LT((s.at(f + kCycle) - first).cwiseAbs().maxCoeff(), 1e-5) << "frame " << f;
  }
}

// ----------------------------------------------------------------- punch

class PunchExample : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(squashpose::scene::loadScene(assetPath("punch/punch.json")));
    rig_ = new Rig(Rig::compile(*scene_, cageOnly()));
  }
  static void TearDownTestSuite() {
    delete rig_;
    delete scene_;
  }
  /// The fist's vertices: the layer's tracker is their centroid.
  static const std::vector<int>& fist() { return scene_->layers[0].poseSpace.tracker.vertices; }
  static Scene* scene_;
  static Rig* rig_;
};
Scene* PunchExample::scene_ = nullptr;
Rig* PunchExample::rig_ = nullptr;

TEST_F(PunchExample, HasTheAgreedShape) {
  ASSERT_EQ(rig_->layerCount(), 1);
  ASSERT_EQ(rig_->instanceCount(0), 5);
  ASSERT_NE(rig_->lattice(0), nullptr);
  EXPECT_EQ(rig_->lattice(0)->pointCount(), 5 * 3 * 3);
  const char* order[] = {"guard", "inflate-drawing-back", "drawn-back", "stretch-strike", "squash-slowing"};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(rig_->instanceName(0, EnabledInstanceIndex(i)), order[i]);
  for (int i = 1; i < 5; ++i)
    EXPECT_LT(rig_->instanceFrame(0, EnabledInstanceIndex(i - 1)), rig_->instanceFrame(0, EnabledInstanceIndex(i)));
  EXPECT_FALSE(fist().empty());
  for (const std::string& w : rig_->diagnostics(0).warnings) ADD_FAILURE() << w;
}

TEST_F(PunchExample, InflatedWhileDrawingBackStretchedDuringTheStrike) {
  const Points3d& rest = scene_->cage.restPositions;
  const double fistThick = extentOf(rest, fist(), 1);
  const double length = extent(rest, 0);
  Sampler s{*rig_};

  const int inflate = instanceFrame(*rig_, 0, "inflate-drawing-back");
  EXPECT_GT(extentOf(s.at(inflate), fist(), 1), 1.25 * fistThick);
  EXPECT_GT(extentOf(s.at(inflate), fist(), 2), 1.25 * fistThick);
  // Inflated over the draw-back, not on its one frame only.
  EXPECT_GT(extentOf(s.at(inflate - 2), fist(), 1), 1.1 * fistThick);
  EXPECT_GT(extentOf(s.at(inflate + 2), fist(), 1), 1.1 * fistThick);

  const int stretch = instanceFrame(*rig_, 0, "stretch-strike");
  EXPECT_GT(extent(s.at(stretch), 0), 1.1 * length);
  EXPECT_LT(extentOf(s.at(stretch), fist(), 1), 0.95 * fistThick);

  const int squash = instanceFrame(*rig_, 0, "squash-slowing");
  EXPECT_LT(extent(s.at(squash), 0), 0.97 * length);
  EXPECT_GT(extentOf(s.at(squash), fist(), 1), 1.15 * fistThick);

  // Nulls: the guard and the drawn-back hold are the plain arm.
  EXPECT_LT(s.deformation(instanceFrame(*rig_, 0, "guard")), 1e-9);
  EXPECT_LT(s.deformation(instanceFrame(*rig_, 0, "drawn-back")), 1e-9);
  // Back at guard at the end, the arm is plain again.
  EXPECT_LT(s.deformation(rig_->frames().last), 1e-3);
}

TEST_F(PunchExample, TheInflationIsOnTheHand) {
  // The lattice is a carrier for the fist's deformation: at the inflate frame
  // the fist moves much more than the elbow end of the forearm.
  Sampler s{*rig_};
  const int inflate = instanceFrame(*rig_, 0, "inflate-drawing-back");
  const Points3d& d = s.at(inflate);
  const Points3d u = s.undeformed(inflate);
  const Eigen::VectorXd moved = (d - u).rowwise().norm();
  const Points3d& rest = scene_->cage.restPositions;
  const double elbowX = rest.col(0).minCoeff();
  double elbow = 0.0, hand = 0.0;
  for (Eigen::Index v = 0; v < rest.rows(); ++v)
    if (rest(v, 0) < elbowX + 0.05) elbow = std::max(elbow, moved[v]);
  for (int v : fist()) hand = std::max(hand, moved[v]);
  EXPECT_GT(hand, 5 * elbow);
}

}  // namespace
