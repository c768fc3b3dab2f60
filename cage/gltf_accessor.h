#pragma once
// Reading one glTF accessor into doubles, checked: every byte it needs inside
// its buffer view and buffer, its component type one the specification allows,
// no NaN or infinity. Private to the glTF reader (gltf_reader.cpp).
#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace squashpose::cage {

/// What the reader expects of an accessor: its element width (1 SCALAR, 3
/// VEC3, 4 VEC4, 16 MAT4), and whether an integer accessor is read as the
/// normalised number (WEIGHTS, rotations) or as the integer (indices, JOINTS).
struct AccessorShape {
  int width = 3;
  bool integersNormalised = false;  ///< true: unsigned x / max, signed max(x / max, -1) as the spec says
  bool floatOnly = false;           ///< POSITION, inverse bind matrices, times: FLOAT only
};

/// The accessor's elements as doubles, `count` × width, row after row. Throws
/// InputError "file: where: what" (`where` is the JSON path that names the
/// accessor, e.g. meshes[0].primitives[0].attributes.POSITION).
std::vector<double> readAccessor(const tinygltf::Model& model, int accessor, const AccessorShape& shape,
                                 const std::string& file, const std::string& where);

/// The accessor's element count, checked to exist (the index in range).
std::size_t accessorCount(const tinygltf::Model& model, int accessor, const std::string& file,
                          const std::string& where);

}  // namespace squashpose::cage
