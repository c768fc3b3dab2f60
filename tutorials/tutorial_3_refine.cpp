// Tutorial 3: refine the deformed cage into the smooth surface.
//
// A Rig compiled with its refiner (the default) evaluates all the way to
// OpenSubdiv's output: the level-L vertices, or the limit surface at them,
// with normals. Outputs are float, #output vertices by 3, world space.
//
//   tutorial_3_refine assets/ball/ball.json 12 3
#include <iostream>
#include <string>

#include "base/error.h"
#include "deformer/rig.h"
#include "scene/scene_io.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: tutorial_3_refine SCENE.json FRAME LEVEL\n";
    return 2;
  }
  namespace sp = squashpose;
  try {
    const sp::scene::Scene scene = sp::scene::loadScene(argv[1]);
    sp::deformer::RigOptions options;
    options.level = std::stoi(argv[3]);  // instead of the scene's output level
    options.limit = true;                // limit-surface positions and normals
    const sp::deformer::Rig rig = sp::deformer::Rig::compile(scene, options);

    const int count = rig.refiner().outputVertexCount();
    sp::cage::Points3f positions(count, 3), normals(count, 3);
    auto workspace = rig.makeWorkspace();
    rig.evaluate(std::stoi(argv[2]), *workspace, positions, normals);
    std::cout << count << " surface points; first at " << positions.row(0) << ", normal " << normals.row(0) << "\n";
  } catch (const sp::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
