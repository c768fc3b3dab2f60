#pragma once
// A character read from glTF 2.0 (.gltf or .glb): one mesh welded into a cage,
// its skin, the node hierarchy and the animation clips, as plain data. Nothing
// here is evaluated: sampling the clips and skinning belong to the deformer
// (deformer/skinning.h). Everything is in the file's own units and axes (glTF
// is metres, +Y up, -Z forward). The reader follows the glTF 2.0 specification
// where it matters for positions (accessor bounds, normalised integers, sparse
// accessors, the node tree) and tolerates what Blender's importer tolerates
// (byteStride on non-vertex data, missing images, unknown extensions).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "cage/cage.h"
#include "cage/cage_io.h"

namespace squashpose::cage {

struct GltfNode {
  std::string name;  ///< as in the file; may be empty
  int parent = -1;   ///< index into GltfCharacter::nodes, -1 for a root
  std::vector<int> children;
  /// The node's rest TRS (identity when absent). A node given by `matrix` has it
  /// here instead; the specification does not let such a node be animated.
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::optional<Eigen::Matrix4d> matrix;
};

enum class GltfChannelPath { Translation, Rotation, Scale, Weights };
enum class GltfInterpolation { Step, Linear, CubicSpline };

/// One animation channel with its sampler, read out of the accessors.
struct GltfChannel {
  int node = 0;
  GltfChannelPath path = GltfChannelPath::Translation;
  GltfInterpolation interpolation = GltfInterpolation::Linear;
  std::vector<double> times;  ///< seconds, non-decreasing
  /// Per key `width` values; CUBICSPLINE keys hold in-tangent, value, out-tangent
  /// (3 × width per key), as the specification lays out the sampler output.
  std::vector<double> values;
  int width = 3;  ///< 3 (translation, scale), 4 (rotation x, y, z, w), morph target count (weights)
};

struct GltfClip {
  std::string name;  ///< as in the file; may be empty (then named by index)
  std::vector<GltfChannel> channels;
  double duration = 0.0;  ///< the latest key time of any channel, seconds
};

/// Per cage vertex, the joints that move it and their weights (normalised to
/// sum 1), every JOINTS_n/WEIGHTS_n set merged, zero weights dropped.
struct GltfSkinWeights {
  std::vector<int> offsets;     ///< #V + 1: vertex v's entries are [offsets[v], offsets[v+1])
  std::vector<int> joints;      ///< index into GltfCharacter::jointNodes
  std::vector<double> weights;  ///< same length as joints
};

struct GltfCharacter {
  std::string file;      ///< the path read (used in messages)
  int meshIndex = 0;     ///< index of the mesh in the file's meshes
  std::string meshName;  ///< as in the file; may be empty
  int meshNode = -1;     ///< the node that places the mesh (-1: no node uses it)
  Cage cage;             ///< welded vertices, the primitives' triangles in file order
  /// For every vertex of the file's primitives, concatenated in primitive order:
  /// the cage vertex it was welded into.
  std::vector<int> cageVertexOfFileVertex;
  int weldedVertices = 0;  ///< file vertices minus cage vertices

  bool skinned = false;                              ///< the mesh node has a skin
  std::vector<int> jointNodes;                       ///< the skin's joints, node indices
  std::vector<Eigen::Matrix4d> inverseBindMatrices;  ///< one per joint (identity when the file has none)
  GltfSkinWeights skin;                              ///< skinned only

  std::vector<Points3d> morphTargets;  ///< per target, #V by 3 position displacements
  std::vector<double> morphWeights;    ///< default weights (node's, else mesh's, else 0), one per target

  std::vector<GltfNode> nodes;
  std::vector<GltfClip> clips;

  /// The joint's index in jointNodes whose node is named `name`, or -1.
  int jointNamed(const std::string& name) const;
};

/// A clip as the scene names it: its name, or its index when unnamed ("2").
std::string gltfClipLabel(const GltfCharacter& character, int clip);
/// The index of the clip `label` names (gltfClipLabel), or throws InputError
/// "file: animations: no clip named 'X' (the file has: A, B)".
int findGltfClip(const GltfCharacter& character, const std::string& label);

struct GltfReadOptions {
  std::string mesh;  ///< the mesh's name (or index, "0"); "" = the first skinned mesh, else the first mesh
  Scheme scheme = Scheme::CatmullClark;
};

/// Reads a .gltf or .glb file (by extension, case-insensitive; external buffers
/// relative to it). Throws InputError "file: json.path: what" on anything that
/// would give wrong positions: no mesh, an unknown mesh, NaN in an accessor,
/// indices out of range, a buffer shorter than its views, a missing external
/// buffer, a node tree with a cycle, or a mesh that does not weld into a
/// manifold cage (the cage validation's messages). The report says how many
/// vertices were welded.
GltfCharacter loadGltf(const std::string& path, const GltfReadOptions& options = {}, LoadReport* report = nullptr);

/// The same from bytes: `binary` for GLB. `name` stands for the file in
/// messages; external buffers are looked up in `baseDir` ("" = none allowed).
GltfCharacter parseGltf(const std::string& bytes, bool binary, const std::string& name, const std::string& baseDir,
                        const GltfReadOptions& options = {}, LoadReport* report = nullptr);

/// True for the extensions loadGltf reads (.gltf, .glb), case-insensitive.
bool isGltfPath(const std::string& path);

}  // namespace squashpose::cage
