// Weight modes of a layer (exact, clamped, normalised). The Rig's α is checked
// against an independent route: Φ built here from the instance poses and solved
// by a full-pivot LU (the Rig keeps a Cholesky inverse), then the mode's rule
// written out element by element. The deformed cage must use those same weights,
// and an instance's own pose must still give back its sculpt.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "base/error.h"
#include "deformer/rig.h"
#include "deformer/weight_mode.h"
#include "fixtures.h"
#include "scene/scene_io.h"
#include "scene/names.h"

using namespace squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;

namespace {

constexpr WeightMode kModes[] = {WeightMode::Exact, WeightMode::Clamped, WeightMode::Normalised};

/// "seed 3": appended, since GCC 12's -Wrestrict misfires on `"literal" + std::to_string(n)`.
std::string named(const char* prefix, unsigned n) {
  std::string out = prefix;
  out += std::to_string(n);
  return out;
}

RigOptions cageOnly() {
  RigOptions o;
  o.buildRefiner = false;
  return o;
}

Scene withMode(Scene scene, WeightMode mode) {
  for (Layer& l : scene.layers) l.weights = mode;
  return scene;
}

Scene asset(const std::string& relative) {
  return loadScene(std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/" + relative);
}

/// The solved weights at `frame`, by an LU of Φ + λI assembled from the poses.
Eigen::VectorXd referenceExactAlphas(const Rig& rig, const Layer& layer, int l, int frame) {
  const int n = rig.instanceCount(l);
  const double sigma = rig.diagnostics(l).sigma;
  auto phi = [sigma](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return std::exp(-(a - b).squaredNorm() / (2 * sigma * sigma));
  };
  std::vector<Eigen::VectorXd> poses;
  for (int i = 0; i < n; ++i) poses.push_back(rig.normalisedPose(l, rig.instanceFrame(l, EnabledInstanceIndex(i))));
  Eigen::MatrixXd system(n, n);
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) system(j, k) = phi(poses[j], poses[k]) + (j == k ? layer.lambda : 0.0);
  Eigen::VectorXd rhs(n);
  const Eigen::VectorXd p = rig.normalisedPose(l, frame);
  for (int k = 0; k < n; ++k) rhs[k] = phi(p, poses[k]);
  return system.fullPivLu().solve(rhs);
}

/// The mode's rule, one weight at a time.
Eigen::VectorXd referenceModed(Eigen::VectorXd a, WeightMode mode) {
  if (mode == WeightMode::Clamped)
    for (double& w : a) w = w < 0 ? 0 : (w > 1 ? 1 : w);
  if (mode == WeightMode::Normalised) {
    double sum = 0;
    for (double& w : a) {
      if (w < 0) w = 0;
      sum += w;
    }
    if (sum > 1)
      for (double& w : a) w /= sum;
  }
  return a;
}

/// Object-local deformed cage at frame.
Points3d localCage(const Rig& rig, int frame) {
  auto ws = rig.makeWorkspace();
  Points3d world(rig.cageVertexCount(), 3);
  rig.evaluateCage(frame, *ws, world);
  const Eigen::Affine3d inv = rig.objectTransform(frame).inverse();
  Points3d local(world.rows(), 3);
  for (Eigen::Index v = 0; v < world.rows(); ++v) local.row(v) = (inv * world.row(v).transpose()).transpose();
  return local;
}

/// Checks every frame of every layer: the mode's range, the reference weights,
/// and the cage built from them. Returns the exact weights' range seen.
std::pair<double, double> checkEveryFrame(const Scene& scene, WeightMode mode, const std::string& what) {
  const Rig rig = Rig::compile(scene, cageOnly());
  double lo = INFINITY, hi = -INFINITY;
  for (int f = rig.frames().first; f <= rig.frames().last; ++f) {
    Points3d expected = rig.baseCage(f);
    for (int l = 0; l < rig.layerCount(); ++l) {
      const int n = rig.instanceCount(l);
      if (n == 0) continue;
      EXPECT_EQ(rig.weightMode(l), mode);
      Eigen::VectorXd got(n);
      rig.alphas(l, f, got);
      const Eigen::VectorXd exact = referenceExactAlphas(rig, scene.layers[l], l, f);
      lo = std::min(lo, exact.minCoeff());
      hi = std::max(hi, exact.maxCoeff());
      const Eigen::VectorXd want = referenceModed(exact, mode);
      const double tolerance = 1e-9 * std::max(1.0, rig.diagnostics(l).conditionEstimate * 1e-4);
      EXPECT_LT((got - want).cwiseAbs().maxCoeff(), tolerance) << what << " layer " << l << " frame " << f;
      if (mode == WeightMode::Clamped) {
        EXPECT_GE(got.minCoeff(), 0.0) << what << " frame " << f;
        EXPECT_LE(got.maxCoeff(), 1.0) << what << " frame " << f;
      }
      if (mode == WeightMode::Normalised) {
        EXPECT_GE(got.minCoeff(), 0.0) << what << " frame " << f;
        EXPECT_LE(got.sum(), 1.0 + 1e-15 * n) << what << " frame " << f;
      }
      const LayerDiagnostics& d = rig.diagnostics(l);
      EXPECT_GE(got.minCoeff(), d.weightMin) << what;
      EXPECT_LE(got.maxCoeff(), d.weightMax) << what;
      for (int i = 0; i < n; ++i) expected += got[i] * rig.instanceCageDelta(l, EnabledInstanceIndex(i));
    }
    const double size = std::max(1.0, expected.cwiseAbs().maxCoeff());
    EXPECT_LT((localCage(rig, f) - expected).cwiseAbs().maxCoeff(), 1e-11 * size)
        << what << ": the cage does not use the moded weights at frame " << f;
  }
  return {lo, hi};
}

// A smooth random path: a few random sines per axis.
struct RandomPath {
  Eigen::Matrix<double, 3, 4> amplitude, frequency, phase;
  explicit RandomPath(std::mt19937& rng) {
    std::uniform_real_distribution<double> a(-2, 2), w(0.02, 0.4), p(0, 6.3);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 4; ++k) amplitude(i, k) = a(rng), frequency(i, k) = w(rng), phase(i, k) = p(rng);
  }
  Eigen::Vector3d operator()(int f) const {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 4; ++k) x[i] += amplitude(i, k) * std::sin(frequency(i, k) * f + phase(i, k));
    return x;
  }
};

/// A random shot with one or two layers of random sculpts and nulls.
Scene randomScene(unsigned seed) {
  std::mt19937 rng(seed);
  const int frames = std::uniform_int_distribution<int>(20, 80)(rng);
  Scene scene = test::makeScene(1, frames, RandomPath(rng));
  const int layers = std::uniform_int_distribution<int>(1, 2)(rng);
  std::uniform_real_distribution<double> noise(-0.3, 0.3), unit(0, 1);
  for (int l = 0; l < layers; ++l) {
    Layer layer = test::positionLayer(named("layer", static_cast<unsigned>(l)), 0.3 + 1.5 * unit(rng));
    if (unit(rng) < 0.3) layer.sigma.reset();
    if (unit(rng) < 0.3) layer.lambda = 1e-3;
    layer.poseSpace.features.push_back({FeatureKind::Speed, {true, true, true}, ""});
    std::vector<int> picked(static_cast<std::size_t>(frames));
    for (int f = 0; f < frames; ++f) picked[f] = f + 1;
    std::shuffle(picked.begin(), picked.end(), rng);
    const int count = std::uniform_int_distribution<int>(1, 7)(rng);
    for (int i = 0; i < count; ++i) {
      const std::string name = named("i", static_cast<unsigned>(i));
      if (unit(rng) < 0.25) {
        layer.instances.push_back(test::nullInstance(name, picked[i]));
        continue;
      }
      Points3d shape = scene.cage.restPositions;
      for (double& c : shape.reshaped()) c += noise(rng);
      layer.instances.push_back(test::sculpt(name, picked[i], shape));
    }
    scene.layers.push_back(layer);
  }
  return scene;
}

}  // namespace

TEST(WeightModeRule, ClampedLimitsEachWeightToZeroOne) {
  Eigen::VectorXd a(4);
  a << -0.5, 1.11, 0.3, 1.0;
  applyWeightMode(WeightMode::Clamped, a);
  EXPECT_EQ(a, (Eigen::VectorXd(4) << 0.0, 1.0, 0.3, 1.0).finished());
}

TEST(WeightModeRule, NormalisedCutsNegativesThenDividesByASumAboveOne) {
  Eigen::VectorXd a(3);
  a << -0.5, 0.8, 0.6;
  applyWeightMode(WeightMode::Normalised, a);
  EXPECT_DOUBLE_EQ(a[0], 0.0);
  EXPECT_DOUBLE_EQ(a[1], 0.8 / 1.4);
  EXPECT_DOUBLE_EQ(a[2], 0.6 / 1.4);
  // A sum at most 1 is left as it is: fading out is not scaled back up.
  Eigen::VectorXd b(2);
  b << 0.2, -0.1;
  applyWeightMode(WeightMode::Normalised, b);
  EXPECT_EQ(b, (Eigen::VectorXd(2) << 0.2, 0.0).finished());
}

TEST(WeightModeRule, ExactLeavesTheWeightsAndEmptyListsAreFine) {
  Eigen::VectorXd a(2);
  a << -0.5, 1.5;
  applyWeightMode(WeightMode::Exact, a);
  EXPECT_EQ(a, (Eigen::VectorXd(2) << -0.5, 1.5).finished());
  Eigen::VectorXd none(0);
  for (WeightMode m : kModes) applyWeightMode(m, none);
}

TEST(WeightModes, TheBallsExactWeightsGoNegativeSoTheModesMatter) {
  const auto [lo, hi] =
      checkEveryFrame(withMode(asset("ball/ball.json"), WeightMode::Exact), WeightMode::Exact, "ball exact");
  EXPECT_LT(lo, -0.01);
  EXPECT_GT(hi, 1.0 - 1e-9);  // 1 at each instance's own frame
}

TEST(WeightModes, StayInTheirRangesOnTheExamples) {
  for (const char* file : {"ball/ball.json", "walk/walk.json", "punch/punch.json"})
    for (WeightMode mode : kModes)
      checkEveryFrame(withMode(asset(file), mode), mode, std::string(file) + " " + weightModeName(mode));
}

TEST(WeightModes, StayInTheirRangesOnRandomScenes) {
  int compiled = 0, outOfRange = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const Scene scene = randomScene(seed);
    try {
      Rig::compile(scene, cageOnly());
    } catch (const InputError&) {
      continue;  // two random instances too close to solve: not what is tested here
    }
    ++compiled;
    const auto [lo, hi] = checkEveryFrame(scene, WeightMode::Exact, named("seed ", seed));
    if (lo < 0 || hi > 1) ++outOfRange;
    for (WeightMode mode : {WeightMode::Clamped, WeightMode::Normalised})
      checkEveryFrame(withMode(scene, mode), mode, named("seed ", seed) + " " + weightModeName(mode));
  }
  EXPECT_GE(compiled, 30);
  EXPECT_GE(outOfRange, 10) << "too few random scenes whose exact weights leave [0, 1]";
}

TEST(WeightModes, AnInstancesOwnPoseStillGivesItsSculpt) {
  // λ = 0 interpolates: at an instance's pose its α is 1 and the others 0,
  // so clamping or normalising changes nothing there.
  for (const char* file : {"ball/ball.json", "walk/walk.json"}) {
    for (WeightMode mode : {WeightMode::Clamped, WeightMode::Normalised}) {
      Scene scene = withMode(asset(file), mode);
      for (std::size_t keep = 0; keep < scene.layers.size(); ++keep) {
        Scene one = scene;
        for (std::size_t l = 0; l < one.layers.size(); ++l) one.layers[l].enabled = l == keep;
        const Layer& layer = one.layers[keep];
        if (layer.carrier != CarrierKind::Cage || layer.lambda != 0) continue;
        const Rig rig = Rig::compile(one, cageOnly());
        for (const PoseInstance& inst : layer.instances) {
          if (!inst.enabled || inst.kind != InstanceShape::Sculpt) continue;
          const double size = inst.shape.cwiseAbs().maxCoeff();
          EXPECT_LT((localCage(rig, inst.frame) - inst.shape).cwiseAbs().maxCoeff(), 1e-9 * size)
              << file << " " << weightModeName(mode) << " " << inst.name;
        }
      }
    }
  }
}

TEST(WeightModes, ClampedGivesTheSculptAtItsPoseOnRandomScenes) {
  int checked = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    Scene scene = withMode(randomScene(seed), WeightMode::Clamped);
    scene.layers.resize(1);
    scene.layers[0].lambda = 0;
    try {
      const Rig rig = Rig::compile(scene, cageOnly());
      if (rig.diagnostics(0).conditionEstimate > 1e6) continue;  // exact only to ~cond·ε
      for (const PoseInstance& inst : scene.layers[0].instances) {
        if (inst.kind != InstanceShape::Sculpt) continue;
        EXPECT_LT((localCage(rig, inst.frame) - inst.shape).cwiseAbs().maxCoeff(), 1e-9)
            << "seed " << seed << " " << inst.name;
        ++checked;
      }
    } catch (const InputError&) {
    }
  }
  EXPECT_GE(checked, 40);
}

TEST(WeightModes, DiagnosticsReportBothRanges) {
  const Scene ball = withMode(asset("ball/ball.json"), WeightMode::Exact);
  const Rig exact = Rig::compile(ball, cageOnly());
  const Rig clamped = Rig::compile(withMode(ball, WeightMode::Clamped), cageOnly());
  for (int l = 0; l < exact.layerCount(); ++l) {
    const LayerDiagnostics& e = exact.diagnostics(l);
    const LayerDiagnostics& c = clamped.diagnostics(l);
    EXPECT_EQ(e.weightMin, e.exactWeightMin);
    EXPECT_EQ(e.weightMax, e.exactWeightMax);
    EXPECT_EQ(c.exactWeightMin, e.exactWeightMin);
    EXPECT_EQ(c.exactWeightMax, e.exactWeightMax);
    EXPECT_EQ(c.weightMin, std::max(0.0, e.exactWeightMin));
    EXPECT_EQ(c.weightMax, std::min(1.0, e.exactWeightMax));
  }
  // No instances: a range of nothing is 0..0.
  Scene empty = test::makeScene(1, 3, [](int f) { return Eigen::Vector3d(0, f, 0); });
  empty.layers.push_back(test::positionLayer("empty", 1.0));
  const Rig emptyRig = Rig::compile(empty, cageOnly());
  const LayerDiagnostics& d = emptyRig.diagnostics(0);
  EXPECT_EQ(d.weightMin, 0.0);
  EXPECT_EQ(d.weightMax, 0.0);
}

TEST(WeightModes, ARecompiledLayerTakesItsNewMode) {
  Scene ball = withMode(asset("ball/ball.json"), WeightMode::Exact);
  Rig rig = Rig::compile(ball, cageOnly());
  const int before = rig.diagnostics(0).weightMin < 0 ? 1 : 0;
  ASSERT_EQ(before, 1) << "the ball's first layer should have negative exact weights";
  ball.layers[0].weights = WeightMode::Clamped;
  rig.recompileLayer(ball, 0);
  EXPECT_EQ(rig.weightMode(0), WeightMode::Clamped);
  EXPECT_GE(rig.diagnostics(0).weightMin, 0.0);
}
