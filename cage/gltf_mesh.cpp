// The glTF mesh as a cage: its triangle primitives' vertices, skin weights and
// morph displacements read per file vertex, then vertices equal in all of
// these welded (engines split a vertex at every UV seam and hard edge; the
// Fox is split per triangle), and the result validated as a manifold cage.
#include <algorithm>
#include <map>

#include "base/error.h"
#include "base/text_quote.h"
#include "cage/gltf_accessor.h"
#include "cage/gltf_parts.h"

namespace squashpose::cage {
namespace {

/// What the file says per vertex, primitives concatenated.
struct FileVertices {
  std::vector<double> positions;                          ///< 3 per vertex
  std::vector<std::vector<std::pair<int, double>>> skin;  ///< per vertex, by joint, normalised
  std::vector<std::vector<double>> targets;               ///< per target, 3 per vertex
  std::vector<int> triangles;                             ///< 3 file vertices each
};

std::string meshPath(int mesh) { return "meshes[" + std::to_string(mesh) + "]"; }

/// options.mesh as a name or an index; "" the first mesh a skinned node uses,
/// else the first mesh a node uses, else mesh 0.
int chooseMesh(const tinygltf::Model& model, const std::string& file, const std::string& wanted) {
  const int count = static_cast<int>(model.meshes.size());
  if (count == 0) throw InputError(file + ": meshes: the file has no mesh");
  if (wanted.empty()) {
    for (const tinygltf::Node& n : model.nodes)
      if (n.mesh >= 0 && n.mesh < count && n.skin >= 0) return n.mesh;
    for (const tinygltf::Node& n : model.nodes)
      if (n.mesh >= 0 && n.mesh < count) return n.mesh;
    return 0;
  }
  for (int m = 0; m < count; ++m)
    if (model.meshes[static_cast<std::size_t>(m)].name == wanted) return m;
  if (wanted.find_first_not_of("0123456789") == std::string::npos && wanted.size() < 9 && std::stoi(wanted) < count)
    return std::stoi(wanted);
  std::vector<std::string> names;
  for (int m = 0; m < count; ++m) {
    const std::string& name = model.meshes[static_cast<std::size_t>(m)].name;
    names.push_back(name.empty() ? std::to_string(m) : name);
  }
  throw InputError(file + ": meshes: no mesh named " + quotedToken(wanted) + " (the file has: " + gltfNamesText(names) +
                   ")");
}

/// The node that places the mesh: the first with a skin, else the first at all.
int meshNodeOf(const tinygltf::Model& model, int mesh) {
  int first = -1;
  for (std::size_t n = 0; n < model.nodes.size(); ++n)
    if (model.nodes[n].mesh == mesh) {
      if (model.nodes[n].skin >= 0) return static_cast<int>(n);
      if (first < 0) first = static_cast<int>(n);
    }
  return first;
}

/// The triangles of one primitive as its own vertex indices (strips and fans unrolled).
std::vector<int> primitiveTriangles(const tinygltf::Model& model, const tinygltf::Primitive& p, std::size_t vertexCount,
                                    const std::string& file, const std::string& where) {
  std::vector<int> index;
  if (p.indices >= 0) {
    const std::vector<double> raw = readAccessor(model, p.indices, {1, false, false}, file, where + ".indices");
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] < 0 || raw[i] >= static_cast<double>(vertexCount))
        throw InputError(file + ": " + where + ".indices: index " + std::to_string(i) + " is " +
                         std::to_string(static_cast<long long>(raw[i])) + ", out of range (the primitive has " +
                         std::to_string(vertexCount) + " vertices)");
      index.push_back(static_cast<int>(raw[i]));
    }
  } else {
    for (std::size_t i = 0; i < vertexCount; ++i) index.push_back(static_cast<int>(i));
  }
  const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
  std::vector<int> tri;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (index.size() % 3 != 0)
      throw InputError(file + ": " + where + ": " + std::to_string(index.size()) +
                       " triangle corners are not a whole number of triangles");
    return index;
  }
  for (std::size_t i = 2; i < index.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {  // every other triangle reversed, so all wind alike
      const bool even = i % 2 == 0;
      tri.insert(tri.end(), {index[i - 2], even ? index[i - 1] : index[i], even ? index[i] : index[i - 1]});
    } else {
      tri.insert(tri.end(), {index[0], index[i - 1], index[i]});
    }
  }
  return tri;
}

/// Every JOINTS_n/WEIGHTS_n set of one primitive merged per vertex, normalised.
void readSkin(const tinygltf::Model& model, const tinygltf::Primitive& p, std::size_t vertexCount, int joints,
              std::size_t firstVertex, const std::string& file, const std::string& where, FileVertices& out) {
  out.skin.resize(firstVertex + vertexCount);
  for (int set = 0;; ++set) {
    const auto j = p.attributes.find("JOINTS_" + std::to_string(set));
    const auto w = p.attributes.find("WEIGHTS_" + std::to_string(set));
    if (j == p.attributes.end() && w == p.attributes.end()) break;
    const std::string jw = where + ".attributes.JOINTS_" + std::to_string(set);
    const std::string ww = where + ".attributes.WEIGHTS_" + std::to_string(set);
    if (j == p.attributes.end() || w == p.attributes.end())
      throw InputError(file + ": " + (j == p.attributes.end() ? jw : ww) +
                       ": missing (JOINTS_n and WEIGHTS_n go in pairs)");
    const std::vector<double> js = readAccessor(model, j->second, {4, false, false}, file, jw);
    const std::vector<double> ws = readAccessor(model, w->second, {4, true, false}, file, ww);
    if (js.size() != 4 * vertexCount || ws.size() != 4 * vertexCount)
      throw InputError(file + ": " + jw + ": " + std::to_string(js.size() / 4) + " joints and " +
                       std::to_string(ws.size() / 4) + " weights for " + std::to_string(vertexCount) + " vertices");
    for (std::size_t v = 0; v < vertexCount; ++v)
      for (std::size_t k = 0; k < 4; ++k) {
        const double weight = ws[4 * v + k];
        if (weight == 0.0) continue;  // a padding slot: its joint is not read (Blender's rule too)
        if (weight < 0.0)
          throw InputError(file + ": " + ww + ": vertex " + std::to_string(v) + " has a negative weight");
        const double joint = js[4 * v + k];
        if (joint >= joints)
          throw InputError(file + ": " + jw + ": vertex " + std::to_string(v) + " names joint " +
                           std::to_string(static_cast<long long>(joint)) + ", out of range (the skin has " +
                           std::to_string(joints) + " joints)");
        out.skin[firstVertex + v].push_back({static_cast<int>(joint), weight});
      }
  }
  for (std::size_t v = 0; v < vertexCount; ++v) {
    auto& influences = out.skin[firstVertex + v];
    std::sort(influences.begin(), influences.end());
    std::vector<std::pair<int, double>> merged;  // a joint named twice adds its weights
    double sum = 0.0;
    for (const auto& [joint, weight] : influences) {
      if (!merged.empty() && merged.back().first == joint)
        merged.back().second += weight;
      else
        merged.push_back({joint, weight});
      sum += weight;
    }
    if (sum <= 0.0)
      throw InputError(file + ": " + where + ".attributes.WEIGHTS_0: vertex " + std::to_string(v) +
                       " has no joint weight (a skinned vertex needs one)");
    for (auto& entry : merged) entry.second /= sum;
    influences = std::move(merged);
  }
}

void readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& p, const std::string& file,
                   const std::string& where, const GltfCharacter& character, FileVertices& out) {
  const auto position = p.attributes.find("POSITION");
  if (position == p.attributes.end())
    throw InputError(file + ": " + where + ".attributes.POSITION: missing (a cage needs positions)");
  const std::vector<double> xyz =
      readAccessor(model, position->second, {3, false, true}, file, where + ".attributes.POSITION");
  const std::size_t count = xyz.size() / 3;
  const std::size_t first = out.positions.size() / 3;
  for (int t : primitiveTriangles(model, p, count, file, where)) out.triangles.push_back(static_cast<int>(first) + t);
  out.positions.insert(out.positions.end(), xyz.begin(), xyz.end());
  if (character.skinned)
    readSkin(model, p, count, static_cast<int>(character.jointNodes.size()), first, file, where, out);
  if (out.targets.empty() && first == 0) out.targets.resize(p.targets.size());
  if (p.targets.size() != out.targets.size())
    throw InputError(file + ": " + where + ".targets: " + std::to_string(p.targets.size()) +
                     " morph targets, the mesh's first primitive has " + std::to_string(out.targets.size()));
  for (std::size_t t = 0; t < p.targets.size(); ++t) {
    const auto d = p.targets[t].find("POSITION");
    const std::string tw = where + ".targets[" + std::to_string(t) + "].POSITION";
    std::vector<double> delta(3 * count, 0.0);
    if (d != p.targets[t].end()) delta = readAccessor(model, d->second, {3, true, false}, file, tw);
    if (delta.size() != 3 * count)
      throw InputError(file + ": " + tw + ": " + std::to_string(delta.size() / 3) + " displacements for " +
                       std::to_string(count) + " vertices");
    out.targets[t].insert(out.targets[t].end(), delta.begin(), delta.end());
  }
}

/// The weld key of file vertex v: everything that must be equal for two
/// vertices to be one cage vertex (position, skin, morph displacements).
std::vector<double> weldKey(const FileVertices& in, std::size_t v) {
  std::vector<double> key(in.positions.begin() + static_cast<std::ptrdiff_t>(3 * v),
                          in.positions.begin() + static_cast<std::ptrdiff_t>(3 * v + 3));
  if (!in.skin.empty())
    for (const auto& [joint, weight] : in.skin[v]) key.insert(key.end(), {static_cast<double>(joint), weight});
  for (const std::vector<double>& t : in.targets) key.insert(key.end(), t.begin() + 3 * v, t.begin() + 3 * v + 3);
  return key;
}

void weld(const FileVertices& in, GltfCharacter& out) {
  const std::size_t fileVertices = in.positions.size() / 3;
  std::map<std::vector<double>, int> cageVertexOfKey;
  std::vector<std::size_t> firstFileVertex;  // per cage vertex
  out.cageVertexOfFileVertex.resize(fileVertices);
  for (std::size_t v = 0; v < fileVertices; ++v) {
    const auto [it, added] = cageVertexOfKey.try_emplace(weldKey(in, v), static_cast<int>(firstFileVertex.size()));
    if (added) firstFileVertex.push_back(v);
    out.cageVertexOfFileVertex[v] = it->second;
  }
  const Eigen::Index n = static_cast<Eigen::Index>(firstFileVertex.size());
  out.weldedVertices = static_cast<int>(fileVertices) - static_cast<int>(n);
  out.cage.restPositions.resize(n, 3);
  out.morphTargets.assign(in.targets.size(), Points3d(n, 3));
  out.skin = {};
  out.skin.offsets.push_back(0);
  for (Eigen::Index c = 0; c < n; ++c) {
    const std::size_t v = firstFileVertex[static_cast<std::size_t>(c)];
    for (int k = 0; k < 3; ++k) out.cage.restPositions(c, k) = in.positions[3 * v + static_cast<std::size_t>(k)];
    for (std::size_t t = 0; t < in.targets.size(); ++t)
      for (int k = 0; k < 3; ++k) out.morphTargets[t](c, k) = in.targets[t][3 * v + static_cast<std::size_t>(k)];
    if (!in.skin.empty()) {
      for (const auto& [joint, weight] : in.skin[v]) {
        out.skin.joints.push_back(joint);
        out.skin.weights.push_back(weight);
      }
      out.skin.offsets.push_back(static_cast<int>(out.skin.joints.size()));
    }
  }
  if (in.skin.empty()) out.skin.offsets.clear();
  out.cage.faceVertexCounts.assign(in.triangles.size() / 3, 3);
  out.cage.faceVertexIndices.clear();
  for (int v : in.triangles)
    out.cage.faceVertexIndices.push_back(out.cageVertexOfFileVertex[static_cast<std::size_t>(v)]);
}

/// The morph weights a player starts from: the node's, else the mesh's, else 0.
std::vector<double> defaultMorphWeights(const tinygltf::Model& model, const GltfCharacter& c, std::size_t targets,
                                        const std::string& file) {
  std::vector<double> w = model.meshes[static_cast<std::size_t>(c.meshIndex)].weights;
  if (c.meshNode >= 0 && !model.nodes[static_cast<std::size_t>(c.meshNode)].weights.empty())
    w = model.nodes[static_cast<std::size_t>(c.meshNode)].weights;
  if (w.empty()) w.assign(targets, 0.0);
  if (w.size() != targets)
    throw InputError(file + ": " + meshPath(c.meshIndex) + ".weights: " + std::to_string(w.size()) + " weights for " +
                     std::to_string(targets) + " morph targets");
  for (double x : w)
    if (!std::isfinite(x)) throw InputError(file + ": " + meshPath(c.meshIndex) + ".weights: not a finite number");
  return w;
}

/// validateCage, with what it would only warn about for a hand-made cage
/// (non-manifold edges and vertices, inconsistent winding) refused: a game
/// mesh that does not weld into a manifold cage would refine into creases.
void validateWelded(const GltfCharacter& c, const std::string& file, LoadReport* report) {
  const std::string where = file + ": " + meshPath(c.meshIndex);
  LoadReport found;
  validateCage(c.cage, where, &found);
  if (found.nonManifold > 0)
    for (const std::string& w : found.warnings)
      if (w.find("non-manifold") != std::string::npos || w.find("inconsistent winding") != std::string::npos)
        throw InputError(w.substr(0, w.find("; OpenSubdiv")) + "; after welding " + std::to_string(c.weldedVertices) +
                         " vertices the mesh is not a manifold cage");
  if (report) {
    report->warnings.insert(report->warnings.end(), found.warnings.begin(), found.warnings.end());
    report->warnings.push_back(where + ": welded " + std::to_string(c.weldedVertices) + " of " +
                               std::to_string(c.cageVertexOfFileVertex.size()) + " vertices into " +
                               std::to_string(c.cage.vertexCount()) + " cage vertices");
  }
}

}  // namespace

void readGltfMesh(const tinygltf::Model& model, const std::string& file, const GltfReadOptions& options,
                  GltfCharacter& out, LoadReport* report) {
  out.meshIndex = chooseMesh(model, file, options.mesh);
  const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(out.meshIndex)];
  out.meshName = mesh.name;
  out.meshNode = meshNodeOf(model, out.meshIndex);
  readGltfSkin(model, file, out);
  FileVertices vertices;
  std::size_t triangles = 0;
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
    const tinygltf::Primitive& prim = mesh.primitives[p];
    const std::string where = meshPath(out.meshIndex) + ".primitives[" + std::to_string(p) + "]";
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      if (report)
        report->warnings.push_back(file + ": " + where + ": points or lines, not faces; left out of the cage");
      continue;
    }
    readPrimitive(model, prim, file, where, out, vertices);
    triangles = vertices.triangles.size();
  }
  if (triangles == 0) throw InputError(file + ": " + meshPath(out.meshIndex) + ": the mesh has no triangles");
  out.cage.scheme = options.scheme;
  weld(vertices, out);
  out.morphWeights = defaultMorphWeights(model, out, vertices.targets.size(), file);
  validateWelded(out, file, report);
}

}  // namespace squashpose::cage
