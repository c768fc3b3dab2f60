// Tutorial 2: evaluate one frame: the pose, the instance weights α and the
// deformed cage.
//
// The per-frame path allocates nothing: the caller owns a Workspace (one per
// thread) and the output matrix, and Rig::evaluateCage fills it with
// M(t)·(base(t) + Σ α_i d_i), world space, one row per cage vertex.
//
//   tutorial_2_evaluate_frame assets/ball/ball.json 12
#include <Eigen/Core>
#include <iostream>
#include <string>

#include "base/error.h"
#include "deformer/rig.h"
#include "scene/scene_io.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: tutorial_2_evaluate_frame SCENE.json FRAME\n";
    return 2;
  }
  namespace sp = squashpose;
  try {
    const sp::scene::Scene scene = sp::scene::loadScene(argv[1]);
    const int frame = std::stoi(argv[2]);
    sp::deformer::RigOptions options;
    options.buildRefiner = false;
    const sp::deformer::Rig rig = sp::deformer::Rig::compile(scene, options);

    for (int layer = 0; layer < rig.layerCount(); ++layer) {
      Eigen::VectorXd alpha(rig.instanceCount(layer));
      rig.alphas(layer, frame, alpha);
      std::cout << "layer " << layer << " pose " << rig.rawPose(layer, frame).transpose() << "\n";
      // alpha's rows are the layer's enabled instances, in scene order.
      for (const sp::deformer::EnabledInstanceIndex i : rig.enabledInstances(layer))
        std::cout << "  alpha[" << rig.instanceName(layer, i) << "] = " << alpha[i.value()] << "\n";
    }

    auto workspace = rig.makeWorkspace();
    sp::cage::Points3d cage(rig.cageVertexCount(), 3);
    rig.evaluateCage(frame, *workspace, cage);
    std::cout << "deformed cage: lowest point " << cage.col(1).minCoeff() << ", highest " << cage.col(1).maxCoeff()
              << "\n";
  } catch (const sp::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
