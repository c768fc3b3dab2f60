#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "base/error.h"
#include "deformer/rbf.h"
#include "deformer/rig.h"
#include "fixtures.h"

using namespace squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;
using test::makeScene;
using test::nullInstance;
using test::positionLayer;
using test::scaledCube;
using test::sculpt;

namespace {

RigOptions noRefiner() {
  RigOptions o;
  o.buildRefiner = false;
  return o;
}

// A wandering 3-D path, so that every frame has a distinct position pose.
Eigen::Vector3d wander(int f) { return {std::sin(0.2 * f) * 2, 0.05 * f * f - f, std::cos(0.13 * f)}; }

/// Object-local deformed cage: M(t)⁻¹ · evaluateCage.
Points3d localCage(const Rig& rig, int frame) {
  auto ws = rig.makeWorkspace();
  Points3d world(rig.cageVertexCount(), 3);
  rig.evaluateCage(frame, *ws, world);
  const Eigen::Affine3d inv = rig.objectTransform(frame).inverse();
  Points3d local(world.rows(), 3);
  for (Eigen::Index v = 0; v < world.rows(); ++v) local.row(v) = (inv * world.row(v).transpose()).transpose();
  return local;
}

/// The layer's delta Σ α_i d_i at frame.
Points3d layerDelta(const Rig& rig, int layer, int frame) {
  Eigen::VectorXd a(rig.instanceCount(layer));
  rig.alphas(layer, frame, a);
  Points3d d = Points3d::Zero(rig.cageVertexCount(), 3);
  for (int i = 0; i < rig.instanceCount(layer); ++i) d += a[i] * rig.instanceCageDelta(layer, EnabledInstanceIndex(i));
  return d;
}

double relErr(const Points3d& got, const Points3d& want) { return (got - want).norm() / std::max(want.norm(), 1e-300); }

std::string compileError(const Scene& s) {
  try {
    Rig::compile(s, noRefiner());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

Scene threeSculpts() {
  Scene s = makeScene(1, 40, wander);
  Layer l = positionLayer("squash-stretch", 0.7);
  l.instances = {sculpt("stretch", 5, scaledCube(0.8, 1.4, 0.8)), sculpt("squash", 20, scaledCube(1.3, 0.6, 1.3)),
                 sculpt("twist", 33, scaledCube(1.0, 1.0, 1.0))};
  l.instances[2].shape(3, 0) += 0.2;
  s.layers.push_back(l);
  return s;
}

}  // namespace

TEST(Rig, ExactAtInstancePosesOnTheCage) {
  const Scene s = threeSculpts();
  const Rig rig = Rig::compile(s, noRefiner());
  ASSERT_EQ(rig.instanceCount(0), 3);
  for (int i = 0; i < 3; ++i) {
    const PoseInstance& inst = s.layers[0].instances[i];
    const Points3d delta = inst.shape - s.cage.restPositions;
    EXPECT_LT(relErr(layerDelta(rig, 0, inst.frame), delta), 1e-9) << inst.name;
    EXPECT_LT(relErr(localCage(rig, inst.frame), inst.shape), 1e-9) << inst.name;
  }
  // Between instances it is a blend, not any one of them.
  EXPECT_GT(relErr(localCage(rig, 12), s.layers[0].instances[0].shape), 1e-3);
}

TEST(Rig, ExactAtInstancePosesOnALattice) {
  for (LatticeBasis basis : {LatticeBasis::Bernstein, LatticeBasis::BSpline}) {
    Scene s = makeScene(1, 40, wander);
    Layer l = positionLayer("lattice", 0.7);
    l.carrier = CarrierKind::Lattice;
    l.lattice.basis = basis;
    l.lattice.points = {4, 5, 4};
    const Lattice lat = buildLattice(s.cage.restPositions, l.lattice, "l");
    Points3d bulge = lat.restPoints, pinch = lat.restPoints;
    bulge.col(1) *= 1.5;
    pinch.col(0) *= 0.7;
    pinch(7, 2) += 0.3;
    l.instances = {sculpt("bulge", 8, bulge), sculpt("pinch", 30, pinch)};
    PoseInstance d;
    d.name = "delta";
    d.frame = 18;
    d.kind = InstanceShape::Delta;
    d.shape = Points3d::Constant(lat.pointCount(), 3, 0.01);
    l.instances.push_back(d);
    s.layers.push_back(l);
    const Rig rig = Rig::compile(s, noRefiner());
    ASSERT_NE(rig.lattice(0), nullptr);
    EXPECT_EQ(rig.lattice(0)->pointCount(), 80);
    EXPECT_LT(relErr(localCage(rig, 8), applyLattice(lat, bulge)), 1e-9);
    EXPECT_LT(relErr(localCage(rig, 30), applyLattice(lat, pinch)), 1e-9);
    EXPECT_LT(relErr(layerDelta(rig, 0, 18), applyLattice(lat, d.shape)), 1e-9);
  }
}

TEST(Rig, FadesAwayFromInstancesAndSigmaSpreadsIt) {
  // The object travels along x; one instance at frame 10.
  Scene s = makeScene(0, 100, [](int f) { return Eigen::Vector3d(f, 0, 0); });
  Layer l;
  l.name = "fade";
  l.poseSpace.features = {{FeatureKind::Position, {true, false, false}, ""}};
  l.instances = {sculpt("stretch", 10, scaledCube(1, 2, 1))};
  const double full = (l.instances[0].shape - s.cage.restPositions).norm();
  double previous = 0;
  for (double sigma : {0.05, 0.1, 0.2, 0.4, 0.8}) {
    l.sigma = sigma;
    s.layers = {l};
    const Rig rig = Rig::compile(s, noRefiner());
    // Frame 90 is 80 frames = 2.75 standard deviations of x away.
    if (sigma <= 0.4) {
      EXPECT_LT(layerDelta(rig, 0, 90).norm(), 1e-9 * full) << sigma;
    }
    const double at20 = layerDelta(rig, 0, 20).norm();
    EXPECT_GT(at20, previous) << sigma;
    EXPECT_LT(at20, full);
    previous = at20;
  }
  l.sigma = 0.05;
  s.layers = {l};
  EXPECT_LT(layerDelta(Rig::compile(s, noRefiner()), 0, 60).norm(), 1e-12 * full);
}

TEST(Rig, NullInstancesPinTheDeltaToZero) {
  Scene s = makeScene(0, 40, [](int f) { return Eigen::Vector3d(f, 0, 0); });
  Layer l = positionLayer("pinned", 0.3);
  l.instances = {sculpt("stretch", 10, scaledCube(1, 2, 1)), nullInstance("calm", 14)};
  s.layers = {l};
  const Rig rig = Rig::compile(s, noRefiner());
  EXPECT_LT(layerDelta(rig, 0, 14).norm(), 1e-12);
  EXPECT_LT(relErr(localCage(rig, 14), s.cage.restPositions), 1e-12);
  EXPECT_GT(layerDelta(rig, 0, 12).norm(), 1e-3);
  // Without the null instance frame 14 would still be deformed.
  l.instances.pop_back();
  s.layers = {l};
  EXPECT_GT(layerDelta(Rig::compile(s, noRefiner()), 0, 14).norm(), 1e-2);
}

TEST(Rig, OneFactorisationPerLayerWhateverTheDofs) {
  for (int copies : {1, 500}) {
    Scene s = threeSculpts();
    // A cage with many more vertices (positions only matter here, no refiner).
    Points3d big(8 * copies, 3);
    for (int c = 0; c < copies; ++c) big.middleRows(8 * c, 8) = s.cage.restPositions * (1 + c);
    s.cage.restPositions = big;
    for (auto& inst : s.layers[0].instances) {
      Points3d shape(8 * copies, 3);
      for (int c = 0; c < copies; ++c) shape.middleRows(8 * c, 8) = inst.shape * (1 + c);
      inst.shape = shape;
    }
    Layer second = s.layers[0];
    second.name = "second";
    s.layers.push_back(second);
    const auto before = detail::rbfFactorisationCount();
    const Rig rig = Rig::compile(s, noRefiner());
    EXPECT_EQ(detail::rbfFactorisationCount() - before, 2u) << copies;
    auto ws = rig.makeWorkspace();
    Points3d out(rig.cageVertexCount(), 3);
    rig.evaluateCage(7, *ws, out);
    EXPECT_EQ(detail::rbfFactorisationCount() - before, 2u);  // evaluation never solves
  }
}

TEST(Rig, LayersAdd) {
  Scene s = threeSculpts();
  Layer wobble;
  wobble.name = "wobble";
  wobble.sigma = 0.5;
  wobble.poseSpace.features = {{FeatureKind::Speed, {true, true, true}, ""}};
  wobble.instances = {sculpt("wobble", 25, scaledCube(1.1, 1.0, 0.9))};
  Scene both = s;
  both.layers.push_back(wobble);
  Scene only = s;
  only.layers = {wobble};
  const Rig a = Rig::compile(s, noRefiner()), b = Rig::compile(only, noRefiner()), ab = Rig::compile(both, noRefiner());
  for (int f = 1; f <= 40; f += 3) {
    const Points3d sum = s.cage.restPositions + layerDelta(a, 0, f) + layerDelta(b, 0, f);
    EXPECT_LT((localCage(ab, f) - sum).cwiseAbs().maxCoeff(), 1e-12) << f;
  }
}

TEST(Rig, DisabledInstancesAndLayersAreLeftOut) {
  Scene s = threeSculpts();
  s.layers[0].instances[1].enabled = false;
  const Rig rig = Rig::compile(s, noRefiner());
  ASSERT_EQ(rig.instanceCount(0), 2);
  EXPECT_EQ(rig.instanceName(0, EnabledInstanceIndex(1)), "twist");
  EXPECT_EQ(rig.instanceSceneIndex(0, EnabledInstanceIndex(1)), SceneInstanceIndex(2));
  EXPECT_EQ(rig.instanceFrame(0, EnabledInstanceIndex(1)), 33);
  std::vector<int> sceneIndices;
  for (const EnabledInstanceIndex i : rig.enabledInstances(0))
    sceneIndices.push_back(rig.instanceSceneIndex(0, i).value());
  EXPECT_EQ(sceneIndices, (std::vector<int>{0, 2}));
  s.layers[0].enabled = false;
  s.layers[0].sigma = -1;  // a disabled layer is checked as the loader checks it (a file could not hold it)
  EXPECT_EQ(compileError(s), "scene: layers[0].sigma: must be > 0, got -1 (omit it to use the suggested σ)");
  s.layers[0].sigma = 1.0;
  s.layers[0].instances[0].frame = 33;  // the same pose as "twist": a disabled layer is not solved
  const Rig off = Rig::compile(s, noRefiner());
  EXPECT_EQ(off.instanceCount(0), 0);
  EXPECT_LT(relErr(localCage(off, 5), s.cage.restPositions), 1e-15);
}

// The two numberings of a layer's instances do not mix: neither converts to
// the other or to and from a plain int without saying which it is.
static_assert(!std::is_convertible_v<EnabledInstanceIndex, SceneInstanceIndex>);
static_assert(!std::is_convertible_v<SceneInstanceIndex, EnabledInstanceIndex>);
static_assert(!std::is_constructible_v<SceneInstanceIndex, EnabledInstanceIndex>);
static_assert(!std::is_convertible_v<int, EnabledInstanceIndex> && !std::is_convertible_v<EnabledInstanceIndex, int>);
static_assert(!std::is_convertible_v<int, SceneInstanceIndex> && !std::is_convertible_v<SceneInstanceIndex, int>);

TEST(Rig, DuplicatePosesGiveTheNamedError) {
  Scene s = threeSculpts();
  s.layers[0].instances[2].frame = 20;  // same pose as "squash"
  const std::string m = compileError(s);
  EXPECT_NE(m.find("layers[0] \"squash-stretch\": instances[1] \"squash\" (frame 20) and "
                   "instances[2] \"twist\" (frame 20) have the same pose"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("remove one of them, add a pose dimension that tells them apart, or set lambda"), std::string::npos)
      << m;
  s.layers[0].lambda = 1e-6;  // regularised: allowed, and finite
  const Rig rig = Rig::compile(s, noRefiner());
  EXPECT_TRUE(localCage(rig, 20).allFinite());
}

// Two pairs of instances on frames of two linear segments of the transform
// (same velocity within each pair, to rounding), σ left to the suggestion:
// refused with both pairs named, as with σ = 1. With λ > 0 the suggestion is
// the distance between the segments' poses, not the rounding.
TEST(Rig, RoundingLevelDuplicatePosesAreRefusedWhenSigmaIsSuggested) {
  Scene s = makeScene(1, 40, [](int f) { return Eigen::Vector3d(f <= 20 ? 0.1 * f : 2.0 + 0.3 * (f - 20), 0, 0); });
  Layer l;
  l.name = "run";
  l.poseSpace.features.push_back({FeatureKind::Velocity, {true, false, false}, ""});
  l.instances = {sculpt("slow-a", 4, scaledCube(1.1, 1, 1)), sculpt("slow-b", 6, scaledCube(1.2, 1, 1)),
                 sculpt("fast-a", 24, scaledCube(1.3, 1, 1)), sculpt("fast-b", 25, scaledCube(1.4, 1, 1))};
  s.layers.push_back(l);

  // The set-up: each pair differs, but only by rounding.
  s.layers[0].lambda = 1e-6;
  const Rig regularised = Rig::compile(s, noRefiner());
  for (auto [a, b] : {std::pair{4, 6}, std::pair{24, 25}}) {
    const double d = (regularised.normalisedPose(0, a) - regularised.normalisedPose(0, b)).norm();
    EXPECT_GT(d, 0.0) << a << " " << b;
    EXPECT_LT(d, 1e-12 * regularised.normalisedPose(0, a).norm()) << a << " " << b;
  }
  const double between = (regularised.normalisedPose(0, 4) - regularised.normalisedPose(0, 24)).norm();
  EXPECT_NEAR(regularised.diagnostics(0).suggestedSigma, between, 1e-9 * between);

  s.layers[0].lambda = 0;
  for (std::optional<double> sigma : {std::optional<double>(), std::optional<double>(1.0)}) {
    s.layers[0].sigma = sigma;
    const std::string m = compileError(s);
    EXPECT_NE(m.find("layers[0] \"run\": instances[0] \"slow-a\" (frame 4) and instances[1] \"slow-b\" "
                     "(frame 6) have the same pose"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("instances[2] \"fast-a\" (frame 24) and instances[3] \"fast-b\" (frame 25) have the same pose"),
              std::string::npos)
        << m;
  }
}

// What the scene loader refuses is refused in its words, with the JSON path a
// scene file would have (scene/scene_validation.h); what only compiling finds
// names the layer and instance.
TEST(Rig, ValidationMessagesNameLayerAndInstance) {
  const Scene good = threeSculpts();
  Scene s = good;
  s.layers[0].sigma = -1;
  EXPECT_EQ(compileError(s), "scene: layers[0].sigma: must be > 0, got -1 (omit it to use the suggested σ)");
  s.layers[0].sigma = std::nan("");
  EXPECT_EQ(compileError(s), "scene: layers[0].sigma: must be > 0, got nan (omit it to use the suggested σ)");
  s = good;
  s.layers[0].lambda = -0.5;
  EXPECT_EQ(compileError(s), "scene: layers[0].lambda: must be >= 0, got -0.5");
  s = good;
  s.layers[0].instances[1].shape.conservativeResize(7, 3);
  EXPECT_EQ(compileError(s),
            "scene: layers[0].instances[1].sculpt: the sculpt has 7 points, the carrier has 8 "
            "cage vertices");
  s = good;
  s.layers[0].instances[2].frame = 41;
  EXPECT_EQ(compileError(s),
            "layers[0] \"squash-stretch\": instances[2] \"twist\": frame 41 is "
            "outside the shot (1..40)");
  s = good;
  s.layers[0].poseSpace.features = {{FeatureKind::Channel, {true, true, true}, "exhale"}};
  EXPECT_EQ(compileError(s), "scene: layers[0].pose.features[0].name: no channel \"exhale\" in animation.channels");
  s = good;
  s.layers[0].poseSpace.tracker = {TrackerKind::Vertex, {9}};
  EXPECT_EQ(compileError(s),
            "scene: layers[0].pose.tracker.vertex: vertex 9 out of range (the cage has vertices "
            "0..7)");
  s = good;
  s.layers[0].poseSpace.features.clear();
  EXPECT_EQ(compileError(s), "scene: layers[0].pose.features: a pose space needs at least one feature");
  s = good;
  s.layers[0].carrier = CarrierKind::Lattice;
  const std::string lattice = compileError(s);
  EXPECT_EQ(lattice.substr(0, lattice.find('\n')),
            "scene: layers[0].instances[0].sculpt: the sculpt has 8 points, the carrier has 64 lattice points "
            "(4x4x4)");
  s = good;
  s.layers[0].instances[0].shape(0, 0) = std::nan("");
  EXPECT_EQ(compileError(s), "scene: layers[0].instances[0].sculpt: the shape contains NaN or infinity");
  s = good;
  s.animation.fps = 0;
  EXPECT_NE(compileError(s).find("animation.fps"), std::string::npos);
}

TEST(Rig, DiagnosticsReportSigmaConditionAndWarnings) {
  Scene s = makeScene(0, 100, [](int f) { return Eigen::Vector3d(f, 0, 0); });
  Layer l;
  l.name = "near";
  l.poseSpace.features = {{FeatureKind::Position, {true, false, false}, ""}};
  l.instances = {sculpt("a", 10, scaledCube(1, 2, 1)), sculpt("b", 11, scaledCube(1, 1.5, 1))};
  s.layers = {l};
  const Rig suggested = Rig::compile(s, noRefiner());
  const LayerDiagnostics& d = suggested.diagnostics(0);
  const double spacing = 1.0 / suggested.poseSpace(0).scales[0];
  EXPECT_NEAR(d.suggestedSigma, spacing, 1e-12);
  EXPECT_EQ(d.sigma, d.suggestedSigma);
  EXPECT_NEAR(d.poseDistances(0, 1), spacing, 1e-12);
  EXPECT_GE(d.conditionEstimate, 1.0);
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_EQ(suggested.poseSpace(0).dimensionNames, std::vector<std::string>{"position.x"});

  // Neighbours nearly indistinguishable: condition (1+φ)/(1-φ) ≈ 4σ²/d² ≈ 4e9.
  s.layers[0].sigma = 3e4 * spacing;
  const Rig wide = Rig::compile(s, noRefiner());
  const auto& w = wide.diagnostics(0).warnings;
  EXPECT_GT(wide.diagnostics(0).conditionEstimate, 1e8);
  bool ill = false, far = false;
  for (const auto& m : w) {
    ill = ill || m.find("ill-conditioned") != std::string::npos;
    far = far || m.find("far from the suggested") != std::string::npos;
  }
  EXPECT_TRUE(ill);
  EXPECT_TRUE(far);
  EXPECT_TRUE(localCage(wide, 50).allFinite());
}

TEST(Rig, RecompileLayerChangesOnlyThatLayerAndMatchesACompile) {
  Scene s = threeSculpts();
  Layer lat = positionLayer("lattice", 0.5);
  lat.carrier = CarrierKind::Lattice;
  const Lattice l0 = buildLattice(s.cage.restPositions, lat.lattice, "l");
  Points3d bent = l0.restPoints;
  bent.col(0) += 0.3 * bent.col(1);
  lat.instances = {sculpt("bend", 15, bent)};
  s.layers.push_back(lat);
  Rig rig = Rig::compile(s, noRefiner());
  const Lattice* weightsBefore = rig.lattice(1);
  // A copy: a recompile that rebuilds the weights frees what weightsBefore points to.
  const auto boxSizeBefore = weightsBefore->boxSize;
  const Points3d layer0At12 = layerDelta(rig, 0, 12);

  // Edit layer 1: another instance, another σ.
  s.layers[1].sigma = 0.8;
  Points3d shear = l0.restPoints;
  shear.col(2) += 0.2 * shear.col(0);
  s.layers[1].instances.push_back(sculpt("shear", 35, shear));
  const auto before = detail::rbfFactorisationCount();
  rig.recompileLayer(s, 1);
  EXPECT_EQ(detail::rbfFactorisationCount() - before, 1u);
  EXPECT_EQ(rig.lattice(1), weightsBefore);  // spec unchanged: weights kept
  EXPECT_EQ(layerDelta(rig, 0, 12), layer0At12);
  const Rig fresh = Rig::compile(s, noRefiner());
  for (int f = 1; f <= 40; ++f) EXPECT_LT((localCage(rig, f) - localCage(fresh, f)).norm(), 1e-13) << f;

  // A lattice spec change rebuilds the weights.
  s.layers[1].lattice.padding = 0.3;
  rig.recompileLayer(s, 1);
  EXPECT_NE(rig.lattice(1)->boxSize, boxSizeBefore);

  // An in-place sculpt edit, announced: only that delta is redone, result as a compile.
  s.layers[0].instances[1].shape(0, 1) -= 0.25;
  const SceneInstanceIndex edited[] = {SceneInstanceIndex(1)};
  rig.recompileLayer(s, 0, edited);
  const Rig fresh2 = Rig::compile(s, noRefiner());
  for (int f = 1; f <= 40; ++f) EXPECT_LT((localCage(rig, f) - localCage(fresh2, f)).norm(), 1e-13) << f;
  EXPECT_LT(relErr(layerDelta(rig, 0, 20), s.layers[0].instances[1].shape - s.cage.restPositions), 1e-9);

  // Instances removed and moved in time are noticed without being listed.
  s.layers[0].instances.erase(s.layers[0].instances.begin());
  s.layers[0].instances[1].frame = 30;
  rig.recompileLayer(s, 0, std::span<const SceneInstanceIndex>());
  const Rig fresh3 = Rig::compile(s, noRefiner());
  for (int f = 1; f <= 40; ++f) EXPECT_LT((localCage(rig, f) - localCage(fresh3, f)).norm(), 1e-13) << f;

  // On an error the rig is unchanged.
  Scene bad = s;
  bad.layers[0].sigma = 0;
  EXPECT_THROW(rig.recompileLayer(bad, 0), InputError);
  EXPECT_LT((localCage(rig, 9) - localCage(fresh3, 9)).norm(), 1e-13);
  bad = s;
  bad.layers.pop_back();
  EXPECT_THROW(rig.recompileLayer(bad, 0), InputError);
}

TEST(Rig, PerVertexAnimationIsTheBase) {
  Scene s = makeScene(1, 12, wander);
  s.animation.perVertex.pattern = "inline";
  s.animation.perVertex.firstFrame = 1;
  for (int f = 1; f <= 12; ++f) {
    Points3d p = s.cage.restPositions;
    p.col(1) *= 1 + 0.05 * f;  // breathing
    s.animation.perVertex.positions.push_back(p);
  }
  Layer l = positionLayer("pv", 0.7);
  Points3d sc = s.animation.perVertex.positions[5 - 1];
  sc(2, 0) += 0.4;
  l.instances = {sculpt("poke", 5, sc)};
  Layer lat = positionLayer("lat", 0.7);
  lat.carrier = CarrierKind::Lattice;
  lat.lattice.points = {2, 2, 2};
  const Lattice box = buildLattice(s.cage.restPositions, lat.lattice, "l");
  Points3d lp = box.restPoints;
  lp(0, 0) -= 0.5;
  lat.instances = {sculpt("corner", 9, lp)};
  s.layers = {l};
  Rig rig = Rig::compile(s, noRefiner());
  EXPECT_LT(relErr(localCage(rig, 5), sc), 1e-9);
  EXPECT_EQ(rig.baseCage(7), s.animation.perVertex.positions[6]);
  // The lattice delta rides on the frame's base cage through the rest weights.
  s.layers = {lat};
  rig = Rig::compile(s, noRefiner());
  const Points3d want = s.animation.perVertex.positions[8] + applyLattice(box, lp - box.restPoints);
  EXPECT_LT(relErr(localCage(rig, 9), want), 1e-9);
  s.animation.perVertex.positions.pop_back();
  EXPECT_NE(compileError(s).find("do not cover the shot"), std::string::npos);
}
