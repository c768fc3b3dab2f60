// Tutorial 1: compile a scene into a Rig.
//
// Compiling does every expensive step once: the pose of every layer at every
// frame, the RBF solve of each layer, lattice weights and the refiner's
// tables. The Rig is immutable afterwards; its diagnostics say how well each
// layer's solve is conditioned and which σ it used.
//
//   tutorial_1_compile assets/ball/ball.json
#include <iostream>

#include "base/error.h"
#include "deformer/rig.h"
#include "scene/scene_io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: tutorial_1_compile SCENE.json\n";
    return 2;
  }
  namespace sp = squashpose;
  try {
    const sp::scene::Scene scene = sp::scene::loadScene(argv[1]);
    // buildRefiner = false: pose, weights and cage only, no subdivision tables.
    sp::deformer::RigOptions options;
    options.buildRefiner = false;
    const sp::deformer::Rig rig = sp::deformer::Rig::compile(scene, options);
    for (int layer = 0; layer < rig.layerCount(); ++layer) {
      const sp::deformer::LayerDiagnostics& d = rig.diagnostics(layer);
      std::cout << "layer " << layer << ": " << rig.instanceCount(layer) << " instances, sigma " << d.sigma
                << " (suggested " << d.suggestedSigma << "), condition " << d.conditionEstimate << "\n";
      for (const std::string& warning : d.warnings) std::cout << "  warning: " << warning << "\n";
    }
  } catch (const sp::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
