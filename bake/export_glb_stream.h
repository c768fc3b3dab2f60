#pragma once
// Internal to the GLB exporter: the GLB container written around a tinygltf
// model whose binary buffer is never in the model. The buffer is described as
// a list of pieces, in order: arrays of the exporter (pointed at, not copied)
// and producers that make their bytes only when the file is written (a morph
// target, refined again into a reused buffer). The pieces go straight to the
// output after the JSON chunk, so the binary chunk is never in memory whole.
// The bytes are those tinygltf's WriteGltfSceneToStream(model, stream, false,
// true) writes for the model holding the buffer itself.
#include <tiny_gltf.h>

#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "cage/cage.h"

namespace squashpose::bake::detail {

/// Where the GLB's bytes go, in order (a file, or a string for tests).
using ByteSink = std::function<void(std::string_view)>;

/// Makes the bytes of the views laid out since the previous piece, in order.
using BytesProducer = std::function<void(const ByteSink&)>;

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

  /// An accessor laid out now whose bytes a later addProducer() makes.
  int addLaterAccessor(std::size_t count, int componentType, int type, int components, int target,
                       std::vector<double> minValues = {}, std::vector<double> maxValues = {});
  /// The producer of every view addLaterAccessor() laid out since the
  /// previous piece; it must send exactly their bytes, in order.
  void addProducer(BytesProducer producer);

  std::uint64_t size() const { return size_; }
  /// Every piece to `out`, in order. Throws std::logic_error if a producer
  /// sends more or fewer bytes than its views hold, or one is missing.
  void emit(const ByteSink& out) const;

 private:
  struct Piece {
    std::string_view bytes;   ///< an array of the exporter, or
    BytesProducer producer;   ///< bytes made at write time
    std::uint64_t length = 0;
  };
  int addView(std::size_t length, std::size_t count, int componentType, int type, int target,
              std::vector<double> minValues, std::vector<double> maxValues);

  tinygltf::Model& model_;
  std::vector<Piece> pieces_;
  std::vector<std::vector<std::uint32_t>> kept_;
  std::uint64_t size_ = 0;
  std::uint64_t unproduced_ = 0;  ///< bytes laid out by addLaterAccessor() without a producer yet
};

/// Writes `model` with `binary` as its buffer 0 as GLB to `out`. Throws
/// InputError when tinygltf cannot serialise the model.
void writeGlb(const tinygltf::Model& model, const GlbBinary& binary, const ByteSink& out);

}  // namespace squashpose::bake::detail
