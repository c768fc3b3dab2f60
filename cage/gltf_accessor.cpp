// readAccessor: the glTF 2.0 accessor rules that decide what numbers come out
// (specification §3.6: byte offsets and strides, little-endian components,
// normalised integers), with every read bounded by the buffer's bytes.
#include "cage/gltf_accessor.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "base/error.h"

namespace squashpose::cage {
namespace {

int widthOfType(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

std::size_t componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

/// One component at `p` (little-endian, as glTF stores it; this project builds
/// for little-endian machines only, as OpenSubdiv's and tinygltf's users do).
double component(const unsigned char* p, int componentType, bool normalised) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t u;
      std::memcpy(&u, p, 4);
      return normalised ? u / 4294967295.0 : u;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t u;
      std::memcpy(&u, p, 2);
      return normalised ? u / 65535.0 : u;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t s;
      std::memcpy(&s, p, 2);
      return normalised ? std::max(s / 32767.0, -1.0) : s;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalised ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto s = static_cast<std::int8_t>(*p);
      return normalised ? std::max(s / 127.0, -1.0) : s;
    }
    default:
      return 0.0;
  }
}

}  // namespace

std::size_t accessorCount(const tinygltf::Model& model, int accessor, const std::string& file,
                          const std::string& where) {
  if (accessor < 0 || accessor >= static_cast<int>(model.accessors.size()))
    throw InputError(file + ": " + where + ": accessor " + std::to_string(accessor) + " does not exist (the file has " +
                     std::to_string(model.accessors.size()) + ")");
  return model.accessors[static_cast<std::size_t>(accessor)].count;
}

std::vector<double> readAccessor(const tinygltf::Model& model, int index, const AccessorShape& shape,
                                 const std::string& file, const std::string& where) {
  const std::size_t count = accessorCount(model, index, file, where);
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  const std::string at = file + ": " + where + " (accessors[" + std::to_string(index) + "]): ";
  const int width = widthOfType(a.type);
  if (width != shape.width)
    throw InputError(at + "has " + std::to_string(width) + " components per element, " + std::to_string(shape.width) +
                     " expected");
  const std::size_t bytes = componentBytes(a.componentType);
  if (bytes == 0) throw InputError(at + "component type " + std::to_string(a.componentType) + " is not a glTF type");
  if (shape.floatOnly && a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw InputError(at + "must be FLOAT (5126), is " + std::to_string(a.componentType));
  if (a.sparse.isSparse) throw InputError(at + "sparse accessors are not read; store the values densely");
  std::vector<double> out(count * static_cast<std::size_t>(width), 0.0);
  if (a.bufferView < 0) return out;  // the specification: all zeros
  if (a.bufferView >= static_cast<int>(model.bufferViews.size()))
    throw InputError(at + "bufferView " + std::to_string(a.bufferView) + " does not exist");
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size()))
    throw InputError(at + "bufferViews[" + std::to_string(a.bufferView) + "].buffer " + std::to_string(view.buffer) +
                     " does not exist");
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  const std::size_t element = bytes * static_cast<std::size_t>(width);
  // A stride on non-vertex data is an error to the validator, but its meaning
  // is plain and Blender honours it (the Fox sample relies on it).
  const std::size_t stride = view.byteStride != 0 ? view.byteStride : element;
  if (count == 0) return out;
  // Bounds in 64-bit arithmetic: a stride or count from the file cannot wrap.
  const unsigned __int128 span = static_cast<unsigned __int128>(stride) * (count - 1) + element;
  const unsigned __int128 end = static_cast<unsigned __int128>(a.byteOffset) + span;
  if (end > view.byteLength)
    throw InputError(at + "reads " + std::to_string(static_cast<unsigned long long>(end)) + " bytes of bufferViews[" +
                     std::to_string(a.bufferView) + "], which has " + std::to_string(view.byteLength));
  if (static_cast<unsigned __int128>(view.byteOffset) + view.byteLength > data.size())
    throw InputError(at + "bufferViews[" + std::to_string(a.bufferView) + "] ends at byte " +
                     std::to_string(view.byteOffset + view.byteLength) + " but buffers[" + std::to_string(view.buffer) +
                     "] has " + std::to_string(data.size()) + " bytes (truncated buffer)");
  const unsigned char* base = data.data() + view.byteOffset + a.byteOffset;
  for (std::size_t i = 0; i < count; ++i)
    for (int c = 0; c < width; ++c) {
      const double v = component(base + i * stride + static_cast<std::size_t>(c) * bytes, a.componentType,
                                 shape.integersNormalised || a.normalized);
      if (!std::isfinite(v)) throw InputError(at + "element " + std::to_string(i) + " is not a finite number");
      out[i * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)] = v;
    }
  return out;
}

}  // namespace squashpose::cage
