#pragma once
// Internal to the GLB exporter: the GLB container written around a tinygltf
// model whose binary buffer stays in the exporter's own arrays. The buffer is
// described as a list of pieces (one per bufferView, in order) pointing at
// those arrays, and the pieces go straight to the output after the JSON
// chunk: the binary chunk is never copied into one block. The bytes are those
// tinygltf's WriteGltfSceneToStream(model, stream, false, true) writes for the
// model holding the buffer itself.
#include <tiny_gltf.h>

#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "cage/cage.h"

namespace squashpose::bake::detail {

/// Where the GLB's bytes go, in order (a file, or a string for tests).
using ByteSink = std::function<void(std::string_view)>;

/// The model's single binary buffer as pieces. Every view is 4-byte aligned
/// (all components are 4 bytes), so the pieces follow one another unpadded.
/// The arrays given must outlive the write (writeGlb).
class GlbBinary {
 public:
  /// Gives `model` its buffer 0 (a placeholder, see writeGlb).
  explicit GlbBinary(tinygltf::Model& model);

  /// One bufferView and one accessor over count × components 4-byte values at `bytes`.
  int addAccessor(const void* bytes, std::size_t count, int componentType, int type, int components,
                  int target, std::vector<double> minValues = {}, std::vector<double> maxValues = {});
  /// Float VEC3 rows, with min/max when `bounds` (POSITION requires them).
  int addVec3(const cage::Points3f& rows, int target, bool bounds);
  /// Holds an array made only for the file until the write.
  const std::vector<std::uint32_t>& keep(std::vector<std::uint32_t> values);

  std::uint64_t size() const { return size_; }
  const std::vector<std::string_view>& pieces() const { return pieces_; }

 private:
  tinygltf::Model& model_;
  std::vector<std::string_view> pieces_;
  std::vector<std::vector<std::uint32_t>> kept_;
  std::uint64_t size_ = 0;
};

/// Writes `model` with `binary` as its buffer 0 as GLB to `out`. Throws
/// InputError when tinygltf cannot serialise the model.
void writeGlb(const tinygltf::Model& model, const GlbBinary& binary, const ByteSink& out);

}  // namespace squashpose::bake::detail
