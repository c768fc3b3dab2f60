// The per-frame path allocates nothing: every operator new in this executable
// is counted, and the count must not move while frames are evaluated.
#include <gtest/gtest.h>

#include "deformer/rig.h"
#include "support/allocation_counter.h"
#include "fixtures.h"

using namespace squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;

namespace {

Scene twoLayers() {
  Scene s = test::makeScene(1, 30, [](int f) { return Eigen::Vector3d(std::sin(0.3 * f), 0.1 * f, 0); });
  Layer cageLayer = test::positionLayer("cage", 0.6);
  for (int i = 0; i < 6; ++i) {
    std::string name = "s";
    name += std::to_string(i);  // not "s" + …: GCC 12's -Wrestrict misfires on that
    cageLayer.instances.push_back(test::sculpt(name, 2 + 5 * i, test::scaledCube(1 + 0.1 * i, 1 - 0.05 * i, 1)));
  }
  cageLayer.instances.push_back(test::nullInstance("calm", 29));
  Layer lattice = test::positionLayer("lattice", 0.6);
  lattice.carrier = CarrierKind::Lattice;
  lattice.lattice.basis = LatticeBasis::BSpline;
  const Lattice lat = buildLattice(s.cage.restPositions, lattice.lattice, "l");
  Points3d bent = lat.restPoints;
  bent.col(0) += 0.2 * bent.col(1);
  lattice.instances = {test::sculpt("bend", 10, bent)};
  s.layers = {cageLayer, lattice};
  return s;
}

}  // namespace

TEST(Allocation, EvaluateCageAndAlphasAllocateNothing) {
  RigOptions o;
  o.buildRefiner = false;
  const Rig rig = Rig::compile(twoLayers(), o);
  auto ws = rig.makeWorkspace();
  Points3d world(rig.cageVertexCount(), 3);
  Eigen::VectorXd a(rig.instanceCount(0));
  rig.evaluateCage(1, *ws, world);
  const long before = squashpose::test::allocationCount();
  double checksum = 0;
  for (int f = 1; f <= 30; ++f) {
    rig.evaluateCage(f, *ws, world);
    rig.alphas(0, f, a);
    checksum += world.sum() + a.sum();
  }
  EXPECT_EQ(squashpose::test::allocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(checksum));
  // The counter does count: compiling allocates.
  Rig::compile(twoLayers(), o);
  EXPECT_GT(squashpose::test::allocationCount() - before, 0);
}

TEST(Allocation, EvaluateWithRefinementAllocatesNothing) {
  Scene s = twoLayers();
  s.output.level = 2;
  s.output.limit = true;
  const Rig rig = Rig::compile(s);
  auto ws = rig.makeWorkspace();
  const int n = rig.refiner().outputVertexCount();
  Points3f p(n, 3), nrm(n, 3);
  rig.evaluate(1, *ws, p, nrm);
  const long before = squashpose::test::allocationCount();
  for (int f = 1; f <= 30; ++f) rig.evaluate(f, *ws, p, nrm);
  EXPECT_EQ(squashpose::test::allocationCount() - before, 0);
  EXPECT_TRUE(p.allFinite());
}

TEST(Allocation, EditorPathsAllocateNothing) {
  RigOptions o;
  o.buildRefiner = false;
  const Rig rig = Rig::compile(twoLayers(), o);
  auto ws = rig.makeWorkspace();
  Points3d world(rig.cageVertexCount(), 3);
  std::vector<Points3d> layerDelta;
  for (int l = 0; l < rig.layerCount(); ++l) layerDelta.emplace_back(rig.carrierPointCount(l), 3);
  const long before = squashpose::test::allocationCount();
  double checksum = 0;
  for (int f = 1; f <= 30; ++f)
    for (int l = 0; l < rig.layerCount(); ++l) {
      rig.layerCarrierDelta(l, f, *ws, layerDelta[static_cast<std::size_t>(l)]);
      rig.evaluateEditedCage(f, {l, &layerDelta[static_cast<std::size_t>(l)], true}, *ws, world);
      checksum += world.sum();
      rig.evaluateEditedCage(f, {l, &layerDelta[static_cast<std::size_t>(l)], false}, *ws, world);
      rig.evaluateUndeformedCage(f, world);
      checksum += world.sum() + rig.poseDistance(l, f, 1);
    }
  EXPECT_EQ(squashpose::test::allocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(checksum));
}
