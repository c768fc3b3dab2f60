#include "bake/export_glb_stream.h"

#include <algorithm>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

#include "base/error.h"

namespace squashpose::bake::detail {

namespace {

// tinygltf serialises buffer 0 of a GLB as {"byteLength": data.size()} and
// copies its data into the binary chunk. The model carries a one-byte
// placeholder instead of the real data; the JSON tinygltf writes for it is
// then the real one but for this text, whose 1 becomes the real length.
// Escaped strings cannot contain it (their quotes are \"), and nlohmann's
// sorted keys put "buffers" at the top level once.
constexpr std::string_view kPlaceholderBuffers = "\"buffers\":[{\"byteLength\":1}]";

// The longest text nlohmann's shortest round-trip form gives a double: sign,
// 17 significant digits, point, "e-" and three exponent digits (24
// characters). Bounds at this value make the model's JSON as long as any
// bounds can make it.
constexpr double kWidestNumber = -1.2345678901234567e-300;

constexpr std::uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

void putU32(std::string& out, std::uint32_t value) {
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>((value >> (8 * b)) & 0xFF));
}

// Bytes of one component: 2 for the skin's unsigned-short JOINTS, 4 for the rest.
std::size_t componentBytes(int componentType) {
  return componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2 : 4;
}

std::uint64_t roundUpTo4(std::uint64_t n) { return (n + 3) / 4 * 4; }

std::uint32_t readU32(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int b = 3; b >= 0; --b) value = value << 8 | static_cast<unsigned char>(bytes[at + b]);
  return value;
}

// The JSON chunk tinygltf writes for `model` (with its placeholder buffer),
// the placeholder's length replaced by `binaryBytes`.
std::string modelJson(const tinygltf::Model& model, std::uint64_t binaryBytes) {
  tinygltf::TinyGLTF writer;
  std::ostringstream stream;
  if (!writer.WriteGltfSceneToStream(&model, stream, false, true) || !stream)
    throw InputError("GLB export: tinygltf could not serialise the model");
  const std::string glb = std::move(stream).str();
  std::string json = glb.substr(20, readU32(glb, 12));
  while (!json.empty() && json.back() == ' ') json.pop_back();  // chunk padding; JSON ends in '}'
  const std::size_t at = json.find(kPlaceholderBuffers);
  if (at == std::string::npos || json.find(kPlaceholderBuffers, at + 1) != std::string::npos)
    throw std::logic_error("GLB export: the buffer's placeholder is not in tinygltf's JSON once");
  json.replace(at, kPlaceholderBuffers.size(), "\"buffers\":[{\"byteLength\":" + std::to_string(binaryBytes) + "}]");
  return json;
}

}  // namespace

GlbBinary::GlbBinary(tinygltf::Model& model) : model_(model) {
  model_.buffers.assign(1, tinygltf::Buffer{});
  model_.buffers[0].data.assign(1, 0);
}

int GlbBinary::addView(std::size_t length, std::size_t count, int componentType, int type, int target,
                       std::vector<double> minValues, std::vector<double> maxValues) {
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = size_;
  view.byteLength = length;
  view.target = target;
  model_.bufferViews.push_back(view);
  size_ += length;

  tinygltf::Accessor accessor;
  accessor.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
  accessor.componentType = componentType;
  accessor.count = count;
  accessor.type = type;
  accessor.minValues = std::move(minValues);
  accessor.maxValues = std::move(maxValues);
  model_.accessors.push_back(accessor);
  return static_cast<int>(model_.accessors.size()) - 1;
}

int GlbBinary::addAccessor(const void* bytes, std::size_t count, int componentType, int type, int components,
                           int target, std::vector<double> minValues, std::vector<double> maxValues) {
  if (unproduced_ > 0) throw std::logic_error("GLB export: an array follows views without their producer");
  const std::size_t length = count * static_cast<std::size_t>(components) * componentBytes(componentType);
  pieces_.push_back({std::string_view(static_cast<const char*>(bytes), length), {}, length});
  return addView(length, count, componentType, type, target, std::move(minValues), std::move(maxValues));
}

int GlbBinary::addLaterAccessor(std::size_t count, int componentType, int type, int components, int target,
                                std::vector<double> minValues, std::vector<double> maxValues) {
  const std::size_t length = count * static_cast<std::size_t>(components) * componentBytes(componentType);
  unproduced_ += length;
  return addView(length, count, componentType, type, target, std::move(minValues), std::move(maxValues));
}

int GlbBinary::addLaterAccessorWithBounds(std::size_t count, int componentType, int type, int components, int target) {
  const std::vector<double> widest(static_cast<std::size_t>(components), kWidestNumber);
  const int accessor = addLaterAccessor(count, componentType, type, components, target, widest, widest);
  laterBounds_.push_back({accessor, components, false});
  return accessor;
}

void GlbBinary::setBounds(int accessor, std::vector<double> minValues, std::vector<double> maxValues) {
  // laterBounds_ is in accessor order (accessors are only appended): one
  // target's lookup does not grow with the number of targets.
  const auto later = std::lower_bound(laterBounds_.begin(), laterBounds_.end(), accessor,
                                      [](const LaterBounds& l, int a) { return l.accessor < a; });
  if (later == laterBounds_.end() || later->accessor != accessor)
    throw std::logic_error("GLB export: bounds for an accessor that does not take them later");
  const std::size_t components = static_cast<std::size_t>(later->components);
  if (minValues.size() != components || maxValues.size() != components)
    throw std::logic_error("GLB export: bounds of the wrong size for their accessor");
  model_.accessors[static_cast<std::size_t>(accessor)].minValues = std::move(minValues);
  model_.accessors[static_cast<std::size_t>(accessor)].maxValues = std::move(maxValues);
  later->set = true;
}

void GlbBinary::widenLaterBounds() {
  for (LaterBounds& later : laterBounds_) {
    tinygltf::Accessor& accessor = model_.accessors[static_cast<std::size_t>(later.accessor)];
    accessor.minValues.assign(static_cast<std::size_t>(later.components), kWidestNumber);
    accessor.maxValues = accessor.minValues;
    later.set = false;
  }
}

void GlbBinary::addProducer(BytesProducer producer) {
  pieces_.push_back({{}, std::move(producer), unproduced_});
  unproduced_ = 0;
}

void GlbBinary::emit(const ByteSink& out) {
  if (unproduced_ > 0) throw std::logic_error("GLB export: views laid out without a producer");
  for (const Piece& piece : pieces_) {
    if (!piece.producer) {
      if (!piece.bytes.empty()) out(piece.bytes);
      continue;
    }
    std::uint64_t sent = 0;
    piece.producer([&](std::string_view bytes) {
      sent += bytes.size();
      if (sent > piece.length) throw std::logic_error("GLB export: a producer sent more bytes than its views hold");
      if (!bytes.empty()) out(bytes);
    });
    if (sent != piece.length) throw std::logic_error("GLB export: a producer sent fewer bytes than its views hold");
  }
  for (const LaterBounds& later : laterBounds_)
    if (!later.set) throw std::logic_error("GLB export: a producer left its bounds unset");
}

int GlbBinary::addVec3(const cage::Points3f& rows, int target, bool bounds) {
  std::vector<double> lo, hi;
  if (bounds) {
    lo.assign(3, 0.0);
    hi.assign(3, 0.0);
    if (rows.rows() > 0) {
      for (int c = 0; c < 3; ++c) {
        lo[c] = static_cast<double>(rows.col(c).minCoeff());
        hi[c] = static_cast<double>(rows.col(c).maxCoeff());
      }
    }
  }
  return addAccessor(rows.data(), rows.rows(), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3, target,
                     std::move(lo), std::move(hi));
}

// The container as tinygltf writes it: header, JSON chunk padded with spaces,
// binary chunk (when not empty) padded with zeros, lengths little-endian. The
// JSON chunk's room is its length with every later bounds at its widest; the
// JSON itself is written there last.
void writeGlb(GlbBinary& binary, const GlbOutput& out) {
  binary.widenLaterBounds();
  const std::uint64_t room = roundUpTo4(modelJson(binary.model(), binary.size()).size());
  const std::uint64_t binPadding = roundUpTo4(binary.size()) - binary.size();
  const std::uint64_t total = 12 + 8 + room + (binary.size() > 0 ? 8 + binary.size() + binPadding : 0);
  if (total > 0xFFFFFFFFull) throw InputError("GLB export: the file would exceed glTF's 4 GiB limit");

  std::string head;
  head.reserve(28 + room);
  putU32(head, kGlbMagic);
  putU32(head, 2);
  putU32(head, static_cast<std::uint32_t>(total));
  putU32(head, static_cast<std::uint32_t>(room));
  putU32(head, kJsonChunk);
  head.append(room, ' ');
  if (binary.size() > 0) {
    putU32(head, static_cast<std::uint32_t>(binary.size() + binPadding));
    putU32(head, kBinChunk);
  }
  out.append(head);
  binary.emit(out.append);
  if (binPadding > 0) out.append(std::string_view("\0\0\0", binPadding));

  std::string json = modelJson(binary.model(), binary.size());
  if (json.size() > room) throw std::logic_error("GLB export: the JSON outgrew the room kept for it");
  json.append(room - json.size(), ' ');
  out.overwrite(20, json);
}

}  // namespace squashpose::bake::detail
