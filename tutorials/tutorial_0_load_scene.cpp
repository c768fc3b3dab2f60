// Tutorial 0: load a scene file and look at what it holds.
//
// A Scene is the authoring data of one shot: the control cage, its animation
// and the layers of pose instances the artist sculpted. Loading checks
// everything; a bad file throws squashpose::InputError with one line that
// names the file and the JSON path.
//
//   tutorial_0_load_scene assets/ball/ball.json
#include <iostream>

#include "base/error.h"
#include "scene/scene_io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: tutorial_0_load_scene SCENE.json\n";
    return 2;
  }
  try {
    const squashpose::scene::Scene scene = squashpose::scene::loadScene(argv[1]);
    std::cout << "cage: " << scene.cagePath << ", " << scene.cage.vertexCount() << " vertices\n";
    std::cout << "frames " << scene.animation.range.first << ".." << scene.animation.range.last << " at "
              << scene.animation.fps << " fps\n";
    for (const squashpose::scene::Layer& layer : scene.layers)
      std::cout << "layer " << layer.name << ": " << layer.instances.size() << " pose instances\n";
  } catch (const squashpose::InputError& e) {
    std::cerr << e.what() << "\n";  // already names the file and the place in it
    return 2;
  }
  return 0;
}
