// Tutorial 4: write one refined frame as an OBJ file.
//
// bake::objFrameText formats the refiner's output (positions, normals and its
// faces) the way `squashpose bake --formats obj` writes every frame, and
// writeFileAtomically puts it in place without ever leaving half a file.
//
//   tutorial_4_write_obj assets/ball/ball.json 12 frame12.obj
#include <iostream>
#include <string>

#include "bake/export_obj_sequence.h"
#include "base/error.h"
#include "base/file_io.h"
#include "deformer/rig.h"
#include "scene/scene_io.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: tutorial_4_write_obj SCENE.json FRAME OUT.obj\n";
    return 2;
  }
  namespace sp = squashpose;
  try {
    const sp::scene::Scene scene = sp::scene::loadScene(argv[1]);
    const sp::deformer::Rig rig = sp::deformer::Rig::compile(scene);
    const sp::subdiv::Refiner& refiner = rig.refiner();

    sp::cage::Points3f positions(refiner.outputVertexCount(), 3);
    sp::cage::Points3f normals(refiner.outputVertexCount(), 3);
    auto workspace = rig.makeWorkspace();
    rig.evaluate(std::stoi(argv[2]), *workspace, positions, normals);

    std::string text;
    sp::bake::objFrameText(positions, normals, refiner.outputVerticesPerFace(), refiner.outputFaceIndices(),
                           "written by tutorial_4_write_obj", text);
    sp::writeFileAtomically(argv[3], text);
    std::cout << "wrote " << argv[3] << " (" << text.size() << " bytes)\n";
  } catch (const sp::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
