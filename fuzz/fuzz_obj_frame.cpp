// One frame of a per-vertex animation: an OBJ file loaded against a cage (the
// bundled tri_cage), which must keep its vertex count and faces. Oracle: a
// frame that loads has the cage's vertex count.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>

#include "base/error.h"
#include "cage/cage_io.h"
#include "scene/per_vertex_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const squashpose::cage::Cage cage =
      squashpose::cage::loadCage(std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/cages/tri_cage.obj");
  static const std::string dir = [] {
    char name[] = "/tmp/squashpose_fuzz_frame_XXXXXX";
    return std::string(::mkdtemp(name));
  }();
  std::ofstream(dir + "/frame_7.obj", std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const auto frames = squashpose::scene::loadPerVertexSequence("frame_%d.obj", 7, 7, cage, dir);
    if (frames.positions.size() != 1 || frames.positions[0].rows() != cage.vertexCount()) std::abort();
  } catch (const squashpose::InputError& e) {
    if (std::string_view(e.what()).find('\n') != std::string_view::npos) std::abort();
  }
  return 0;
}
