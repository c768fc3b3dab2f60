#pragma once
// The pieces of the glTF reader, each in its own file: the mesh and its weld
// (gltf_mesh.cpp), the nodes, skin and clips (gltf_scene.cpp). Private.
#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "cage/gltf.h"

namespace squashpose::cage {

/// "'A', 'B', 'C'": the names of a file's meshes or clips in a message, each
/// quoted (quotedToken) and at most kMaxListedProblems of them, then a count.
std::string gltfNamesText(const std::vector<std::string>& names);

/// The nodes with parents filled in; throws on a child out of range, a node
/// with two parents or a cycle.
void readGltfNodes(const tinygltf::Model& model, const std::string& file, GltfCharacter& out);

/// Chooses the mesh (options.mesh, or the first skinned one), reads its
/// primitives, skin weights and morph targets, welds the vertices and
/// validates the cage. Needs the nodes (for the mesh's node and skin).
void readGltfMesh(const tinygltf::Model& model, const std::string& file, const GltfReadOptions& options,
                  GltfCharacter& out, LoadReport* report);

/// The skin of the mesh's node: joints and inverse bind matrices.
void readGltfSkin(const tinygltf::Model& model, const std::string& file, GltfCharacter& out);

/// Every animation, each channel read out of its sampler's accessors.
void readGltfClips(const tinygltf::Model& model, const std::string& file, GltfCharacter& out);

}  // namespace squashpose::cage
