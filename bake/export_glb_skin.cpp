// A rigged GLB's skin on the refined mesh (docs/design.md §3.1, "A GLB that
// keeps the rig"): the cage's joint weights refined as primvars by the same
// refiner as the positions, three joints per evaluation.
#include <algorithm>
#include <numeric>

#include "bake/export_glb_parts.h"
#include "base/error.h"

namespace squashpose::bake::detail {

namespace {

struct Influence {
  int joint;
  float weight;
};

/// Each refined vertex's influences, in decreasing weight.
std::vector<std::vector<Influence>> refinedInfluences(const subdiv::Refiner& refiner,
                                                      const cage::GltfCharacter& character) {
  const cage::GltfSkinWeights& skin = character.skin;
  const Eigen::Index cageVertices = character.cage.vertexCount();
  const int joints = static_cast<int>(character.jointNodes.size());
  std::vector<std::vector<Influence>> out(static_cast<std::size_t>(refiner.outputVertexCount()));
  cage::Points3d columns(cageVertices, 3);
  cage::Points3f refined(refiner.outputVertexCount(), 3), unusedNormals(refiner.outputVertexCount(), 3);
  for (int first = 0; first < joints; first += 3) {
    columns.setZero();
    bool any = false;
    for (Eigen::Index v = 0; v < cageVertices; ++v)
      for (int k = skin.offsets[static_cast<std::size_t>(v)]; k < skin.offsets[static_cast<std::size_t>(v) + 1]; ++k) {
        const int j = skin.joints[static_cast<std::size_t>(k)];
        if (j >= first && j < first + 3) {
          columns(v, j - first) = skin.weights[static_cast<std::size_t>(k)];
          any = true;
        }
      }
    if (!any) continue;
    refiner.evaluate(columns, refined, unusedNormals);
    for (Eigen::Index r = 0; r < refined.rows(); ++r)
      for (int c = 0; c < 3 && first + c < joints; ++c)
        if (refined(r, c) > 0.0f) out[static_cast<std::size_t>(r)].push_back({first + c, refined(r, c)});
  }
  for (std::vector<Influence>& list : out)
    std::stable_sort(list.begin(), list.end(),
                     [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
  return out;
}

/// Weights that sum to 1 in float: divided by their sum, the rounding left on the largest.
void normalise(std::vector<Influence>& list) {
  double sum = 0.0;
  for (const Influence& i : list) sum += i.weight;
  if (list.empty() || !(sum > 0.0)) return;
  for (Influence& i : list) i.weight = static_cast<float>(i.weight / sum);
  float rest = 1.0f;
  for (std::size_t k = 1; k < list.size(); ++k) rest -= list[k].weight;
  list[0].weight = rest;
}

}  // namespace

int maxSkinSets(const cage::GltfCharacter& character) {
  return character.skinned ? std::max<int>(1, (static_cast<int>(character.jointNodes.size()) + 3) / 4) : 0;
}

RefinedSkin refineSkin(const subdiv::Refiner& refiner, const cage::GltfCharacter& character) {
  RefinedSkin skin;
  if (!character.skinned) return skin;
  if (character.jointNodes.size() > 65535)
    throw InputError("GLB export: " + std::to_string(character.jointNodes.size()) +
                     " joints, over the 65,535 a glTF JOINTS attribute can index");
  std::vector<std::vector<Influence>> influences = refinedInfluences(refiner, character);
  std::size_t most = 1;
  for (std::vector<Influence>& list : influences) {
    normalise(list);
    most = std::max(most, list.size());
  }
  skin.sets = static_cast<int>((most + 3) / 4);
  const std::size_t vertices = influences.size();
  skin.joints.assign(static_cast<std::size_t>(skin.sets), std::vector<std::uint16_t>(4 * vertices, 0));
  skin.weights.assign(static_cast<std::size_t>(skin.sets), std::vector<float>(4 * vertices, 0.0f));
  for (std::size_t r = 0; r < vertices; ++r) {
    const std::vector<Influence>& list = influences[r];
    for (std::size_t slot = 0; slot < 4 * static_cast<std::size_t>(skin.sets); ++slot) {
      const std::size_t set = slot / 4, at = 4 * r + slot % 4;
      if (slot < list.size()) {
        skin.joints[set][at] = static_cast<std::uint16_t>(list[slot].joint);
        skin.weights[set][at] = list[slot].weight;
      }  // an empty slot: joint 0 at weight 0, as the validator asks
    }
  }
  return skin;
}

}  // namespace squashpose::bake::detail
