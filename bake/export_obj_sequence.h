#pragma once
// One OBJ per frame of the refined (or limit) surface in world space, with
// normals: `NAME_0001.obj`, `NAME_0002.obj`, … Faces are the refiner's output
// faces (quads for Catmull-Clark, triangles for Loop or when triangulated),
// so a DCC tool can read the frames as a mesh sequence.
#include <cstddef>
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
void objFrameText(const cage::Points3f& positions, const cage::Points3f& normals,
                  int verticesPerFace, const std::vector<int>& faces,
                  const std::string& comment, std::string& out);

/// The same text, formatted into a buffer the formatter keeps: sized for the
/// largest frame so far and never cleared, so a loop over frames writes each
/// frame's bytes once (objFrameText also zero-fills its string's growth and
/// the caller copies it). The view is valid until the next call.
class ObjFrameFormatter {
 public:
  std::string_view format(const cage::Points3f& positions, const cage::Points3f& normals,
                          int verticesPerFace, const std::vector<int>& faces, const std::string& comment);

 private:
  std::unique_ptr<char[]> buffer_;  // not value-initialised: no zero-fill
  std::size_t capacity_ = 0;
};

/// `NAME_0001.obj`: the frame zero-padded to four digits (more when needed;
/// a negative frame keeps its sign: `NAME_-001.obj`).
std::string objFrameFileName(const std::string& name, int frame);

}  // namespace squashpose::bake
