#pragma once
// Internal to the GLB exporter: the GLB container around a tinygltf model whose
// binary buffer is streamed piece by piece, so it is never whole in memory
// (why, and how the JSON chunk is written last: docs/bake.md, "How the files are written").
#include <tiny_gltf.h>

#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "cage/cage.h"

namespace squashpose::bake::detail {

/// Bytes in order.
using ByteSink = std::function<void(std::string_view)>;

/// Where the GLB's bytes go (a file, or a string for tests): appended in
/// order, then the JSON chunk's text over the room kept for it.
struct GlbOutput {
  ByteSink append;
  std::function<void(std::uint64_t offset, std::string_view bytes)> overwrite;
};

/// Makes the bytes of the views laid out since the previous piece, in order.
using BytesProducer = std::function<void(const ByteSink&)>;

/// The model's single binary buffer as pieces. Every view is 4-byte aligned
/// (components are 4 bytes, but for the skin's JOINTS: 4 unsigned shorts, 8
/// bytes an element), so the pieces follow one another unpadded.
/// The arrays given must outlive the write (writeGlb).
class GlbBinary {
 public:
  /// Gives `model` its buffer 0 (a placeholder, see writeGlb).
  explicit GlbBinary(tinygltf::Model& model);

  /// One bufferView and one accessor over count × components 4-byte values at `bytes`.
  int addAccessor(const void* bytes, std::size_t count, int componentType, int type, int components, int target,
                  std::vector<double> minValues = {}, std::vector<double> maxValues = {});
  /// Float VEC3 rows, with min/max when `bounds` (POSITION requires them).
  int addVec3(const cage::Points3f& rows, int target, bool bounds);

  /// An accessor laid out now whose bytes a later addProducer() makes.
  int addLaterAccessor(std::size_t count, int componentType, int type, int components, int target,
                       std::vector<double> minValues = {}, std::vector<double> maxValues = {});
  /// As addLaterAccessor(), with min/max (`components` values each) that the
  /// producer gives through setBounds() when it makes the bytes.
  int addLaterAccessorWithBounds(std::size_t count, int componentType, int type, int components, int target);
  /// The min/max of an accessor of addLaterAccessorWithBounds(), from its producer.
  void setBounds(int accessor, std::vector<double> minValues, std::vector<double> maxValues);
  /// The producer of every view addLaterAccessor() laid out since the
  /// previous piece; it must send exactly their bytes, in order.
  void addProducer(BytesProducer producer);

  const tinygltf::Model& model() const { return model_; }
  std::uint64_t size() const { return size_; }
  /// Puts every bounds a producer gives at its widest placeholder text, so
  /// that the model's JSON is as long as it can get (writeGlb's room).
  void widenLaterBounds();
  /// Every piece to `out`, in order. Throws std::logic_error if a producer
  /// sends more or fewer bytes than its views hold, one is missing, or one
  /// leaves its bounds unset.
  void emit(const ByteSink& out);

 private:
  struct Piece {
    std::string_view bytes;  ///< an array of the exporter, or
    BytesProducer producer;  ///< bytes made at write time
    std::uint64_t length = 0;
  };
  int addView(std::size_t length, std::size_t count, int componentType, int type, int target,
              std::vector<double> minValues, std::vector<double> maxValues);

  tinygltf::Model& model_;
  std::vector<Piece> pieces_;
  std::uint64_t size_ = 0;
  std::uint64_t unproduced_ = 0;  ///< bytes laid out by addLaterAccessor() without a producer yet
  struct LaterBounds {
    int accessor = -1;
    int components = 0;
    bool set = false;  ///< by its producer, since the last widenLaterBounds()
  };
  std::vector<LaterBounds> laterBounds_;  ///< accessors whose producer gives their bounds
};

/// Writes the binary's model with the binary as its buffer 0 as GLB to `out`.
/// Throws InputError when tinygltf cannot serialise the model.
void writeGlb(GlbBinary& binary, const GlbOutput& out);

}  // namespace squashpose::bake::detail
