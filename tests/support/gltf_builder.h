#pragma once
// Small glTF 2.0 files built in a test: accessors appended to one buffer, the
// document edited as JSON, written as .gltf (buffer embedded as a data URI,
// or beside it as a .bin) or .glb. Written apart from the reader under test.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace squashpose::test {

class GltfBuilder {
 public:
  using Json = nlohmann::json;
  Json doc;
  std::string bin;

  GltfBuilder() {
    doc = {{"asset", {{"version", "2.0"}}}, {"bufferViews", Json::array()}, {"accessors", Json::array()}};
  }

  /// A FLOAT accessor of `type` ("SCALAR", "VEC3", "VEC4", "MAT4") over `values`.
  int floats(const std::vector<float>& values, const std::string& type) {
    return add(values.data(), values.size() * 4, 5126, values.size() / width(type), type);
  }
  int ushorts(const std::vector<std::uint16_t>& values, const std::string& type) {
    return add(values.data(), values.size() * 2, 5123, values.size() / width(type), type);
  }
  int ubytes(const std::vector<std::uint8_t>& values, const std::string& type) {
    return add(values.data(), values.size(), 5121, values.size() / width(type), type);
  }

  /// The buffer as a data URI (or `binFile`'s name) and the document's text.
  std::string gltfText(const std::string& binFile = "") const {
    Json d = doc;
    Json buffer = {{"byteLength", bin.size()}};
    buffer["uri"] = binFile.empty() ? "data:application/octet-stream;base64," + base64(bin) : binFile;
    d["buffers"] = Json::array({buffer});
    return d.dump();
  }

  std::string glbBytes() const {
    Json d = doc;
    d["buffers"] = Json::array({{{"byteLength", bin.size()}}});
    std::string json = d.dump();
    while (json.size() % 4) json += ' ';
    std::string body = bin;
    while (body.size() % 4) body += '\0';
    std::string out;
    auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    u32(0x46546C67);  // "glTF"
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + body.size()));
    u32(static_cast<std::uint32_t>(json.size()));
    u32(0x4E4F534A);  // "JSON"
    out += json;
    u32(static_cast<std::uint32_t>(body.size()));
    u32(0x004E4942);  // "BIN\0"
    out += body;
    return out;
  }

  static void write(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
  }

  static std::string base64(const std::string& in) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
      const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                         static_cast<unsigned char>(in[i + 2]);
      for (int s = 18; s >= 0; s -= 6) out += table[(v >> s) & 63];
    }
    if (i < in.size()) {
      unsigned v = static_cast<unsigned char>(in[i]) << 16;
      if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
      out += table[(v >> 18) & 63];
      out += table[(v >> 12) & 63];
      out += i + 1 < in.size() ? table[(v >> 6) & 63] : '=';
      out += '=';
    }
    return out;
  }

 private:
  static std::size_t width(const std::string& type) {
    return type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
  }
  int add(const void* data, std::size_t bytes, int componentType, std::size_t count, const std::string& type) {
    while (bin.size() % 4) bin += '\0';
    const std::size_t offset = bin.size();
    bin.append(static_cast<const char*>(data), bytes);
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
    doc["accessors"].push_back({{"bufferView", doc["bufferViews"].size() - 1},
                                {"componentType", componentType},
                                {"count", count},
                                {"type", type}});
    return static_cast<int>(doc["accessors"].size() - 1);
  }
};

/// A closed tetrahedron: 4 corners, 4 outward-wound triangles.
inline const std::vector<float>& tetraCorners() {
  static const std::vector<float> p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  return p;
}
inline const std::vector<std::uint16_t>& tetraTriangles() {
  static const std::vector<std::uint16_t> t = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  return t;
}

}  // namespace squashpose::test
