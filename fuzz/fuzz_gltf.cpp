// The glTF reader: GLB when the bytes start with the GLB magic, else glTF
// JSON, no external files. Oracle: a character that loads is consistent — every
// file vertex maps to a cage vertex, every skin weight names a joint and the
// weights of a vertex sum to 1, every clip channel names a node.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "base/error.h"
#include "cage/gltf.h"

namespace {

using squashpose::InputError;
namespace cage = squashpose::cage;

void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "inconsistent character: %s\n", what);
  std::abort();
}

void checkCharacter(const cage::GltfCharacter& c) {
  for (int v : c.cageVertexOfFileVertex) require(v >= 0 && v < c.cage.vertexCount(), "file vertex mapping");
  if (c.skinned) {
    require(c.skin.offsets.size() == static_cast<std::size_t>(c.cage.vertexCount()) + 1, "skin offsets");
    for (int v = 0; v < c.cage.vertexCount(); ++v) {
      double sum = 0;
      for (int k = c.skin.offsets[v]; k < c.skin.offsets[v + 1]; ++k) {
        require(c.skin.joints[k] >= 0 && c.skin.joints[k] < static_cast<int>(c.jointNodes.size()), "joint");
        sum += c.skin.weights[k];
      }
      require(std::abs(sum - 1.0) < 1e-9, "weights sum to 1");
    }
  }
  for (const cage::GltfClip& clip : c.clips)
    for (const cage::GltfChannel& ch : clip.channels) {
      require(ch.node >= 0 && ch.node < static_cast<int>(c.nodes.size()), "channel node");
      const std::size_t perKey = ch.interpolation == cage::GltfInterpolation::CubicSpline ? 3 : 1;
      require(ch.values.size() == ch.times.size() * perKey * static_cast<std::size_t>(ch.width), "channel values");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const bool binary = std::string_view(bytes).starts_with("glTF");
    checkCharacter(cage::parseGltf(bytes, binary, binary ? "fuzz.glb" : "fuzz.gltf", ""));
  } catch (const InputError& e) {
    if (std::string_view(e.what()).find('\n') != std::string_view::npos) {
      std::fprintf(stderr, "multi-line error: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
