// The GLB's mesh: the refined rest cage as triangles with normals, and the
// accessors of its morph targets.
#include <algorithm>
#include <cstdint>
#include <map>

#include "bake/export_glb_parts.h"

namespace squashpose::bake::detail {

namespace {

using tinygltf::Value;

// The refiner's faces as triangle indices, fanned (0,1,2), (0,2,3) — the
// refiner's own split — a block of faces at a time into a small reused
// buffer, so the GLB never holds its indices whole.
void sendTriangles(const subdiv::Refiner& refiner, const ByteSink& out) {
  constexpr std::size_t kBlockFaces = 4096;
  const std::vector<int>& faces = refiner.outputFaceIndices();
  const std::size_t n = static_cast<std::size_t>(refiner.outputVerticesPerFace());
  std::vector<std::uint32_t> block;
  block.reserve(kBlockFaces * (n - 2) * 3);
  for (std::size_t f = 0; f + n <= faces.size();) {
    block.clear();
    for (std::size_t end = std::min(faces.size() / n * n, f + kBlockFaces * n); f < end; f += n)
      for (std::size_t k = 1; k + 1 < n; ++k) {
        block.push_back(static_cast<std::uint32_t>(faces[f]));
        block.push_back(static_cast<std::uint32_t>(faces[f + k]));
        block.push_back(static_cast<std::uint32_t>(faces[f + k + 1]));
      }
    out({reinterpret_cast<const char*>(block.data()), block.size() * sizeof(std::uint32_t)});
  }
}

// One target's POSITION and NORMAL accessors, their bytes made by `targets`.
std::map<std::string, int> addTarget(GlbBinary& bin, int vertexCount, MorphTargets& targets, std::size_t j) {
  std::map<std::string, int> attributes;
  const int position = bin.addLaterAccessorWithBounds(vertexCount, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3,
                                                      TINYGLTF_TARGET_ARRAY_BUFFER);
  attributes["POSITION"] = position;
  attributes["NORMAL"] = bin.addLaterAccessor(vertexCount, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3,
                                              TINYGLTF_TARGET_ARRAY_BUFFER);
  bin.addProducer([&bin, &targets, j, position](const ByteSink& out) { targets.produce(j, bin, position, out); });
  return attributes;
}

}  // namespace

tinygltf::Mesh glbMesh(GlbBinary& bin, const subdiv::Refiner& refiner, const cage::Points3f& basePositions,
                       const cage::Points3f& baseNormals, int triangleCount, MorphTargets& targets,
                       const std::string& name) {
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = bin.addVec3(basePositions, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  primitive.attributes["NORMAL"] = bin.addVec3(baseNormals, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  primitive.indices = bin.addLaterAccessor(std::size_t(triangleCount) * 3, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                           TINYGLTF_TYPE_SCALAR, 1, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  bin.addProducer([&refiner](const ByteSink& out) { sendTriangles(refiner, out); });
  Value::Array targetNames;
  for (std::size_t j = 0; j < targets.jobs().size(); ++j) {
    primitive.targets.push_back(addTarget(bin, refiner.outputVertexCount(), targets, j));
    targetNames.push_back(Value(targets.jobs()[j].name));
  }
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(std::move(primitive));
  if (targets.count() > 0) {
    Value::Object extras;
    extras["targetNames"] = Value(std::move(targetNames));  // read by Blender and three.js
    mesh.extras = Value(std::move(extras));
  }
  return mesh;
}

}  // namespace squashpose::bake::detail
