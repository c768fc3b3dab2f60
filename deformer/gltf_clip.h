#pragma once
// A glTF clip sampled at a time, as the glTF 2.0 specification defines it
// (§3.11 and Appendix C): STEP holds a key; LINEAR interpolates translation,
// scale and morph weights per component and slerps rotations along the shorter
// arc; CUBICSPLINE is the cubic Hermite spline with the keys' in- and
// out-tangents scaled by the key interval, rotations normalised after it.
// Before the first key a channel holds its first value, after the last its
// last. Nodes no channel animates keep their rest TRS (or matrix).
#include <Eigen/Core>
#include <vector>

#include "cage/gltf.h"

namespace squashpose::deformer {

struct GltfPose {
  std::vector<Eigen::Matrix4d> world;  ///< per node, its global transform (parents' applied)
  std::vector<double> morphWeights;    ///< the mesh's morph target weights
};

/// The character at `seconds` into clip `clip` (-1: the rest pose).
GltfPose sampleGltfPose(const cage::GltfCharacter& character, int clip, double seconds);

/// One channel at `seconds`: `out` gets channel.width values (rotations x, y, z, w, normalised).
void sampleGltfChannel(const cage::GltfChannel& channel, double seconds, double* out);

}  // namespace squashpose::deformer
