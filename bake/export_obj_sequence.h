#pragma once
// One OBJ per frame of the refined (or limit) surface in world space, with
// normals: `NAME_0001.obj`, `NAME_0002.obj`, … Faces are the refiner's output
// faces (quads for Catmull-Clark, triangles for Loop or when triangulated),
// so a DCC tool can read the frames as a mesh sequence.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cage/cage.h"

namespace squashpose::bake {

/// OBJ text of one frame. positions, normals: #V by 3; faces: verticesPerFace
/// 0-based indices per face. `comment` (one line, may be empty) is written
/// first as `# comment`. Numbers are shortest round-trip floats.
/// `out` is cleared and reused, so a caller looping over frames allocates
/// only while it grows.
void objFrameText(const cage::Points3f& positions, const cage::Points3f& normals, int verticesPerFace,
                  const std::vector<int>& faces, const std::string& comment, std::string& out);

/// The same text in pieces of at most kObjPieceBytes, each handed to `sink`
/// as soon as it is full: a bake writes a frame of any size through one
/// cache-sized buffer, so the bytes are still in cache when they are copied
/// to the file, and memory does not grow with the frame. The writer keeps its
/// buffer between frames; a piece's view is valid only during its sink call.
inline constexpr std::size_t kObjPieceBytes = std::size_t(1) << 18;
class ObjFrameWriter {
 public:
  using Sink = std::function<void(std::string_view)>;
  ObjFrameWriter();
  void write(const cage::Points3f& positions, const cage::Points3f& normals, int verticesPerFace,
             const std::vector<int>& faces, const std::string& comment, const Sink& sink);

 private:
  std::unique_ptr<char[]> buffer_;  // not value-initialised: no zero-fill
};

/// `NAME_0001.obj`: the frame zero-padded to four digits (more when needed;
/// a negative frame keeps its sign: `NAME_-001.obj`).
std::string objFrameFileName(const std::string& name, int frame);

}  // namespace squashpose::bake
