#include <algorithm>

#include "deformer/animation.h"
#include "viewer/core/frame_view.h"

// Views over the shot for the active layer: the tracker's path, ghosts of the
// nearest instances, the pose plot, a channel's curve, and bounding boxes for
// the camera.
namespace squashpose::viewer {

const std::vector<Eigen::Vector3d>& FrameView::trackerPath() {
  if (!document_.hasScene()) return trackerPath_.value();
  const int layer = lastEdit_.layer;
  return trackerPath_.get({document_.rigRevision(), layer}, [&](std::vector<Eigen::Vector3d>& out) {
    const deformer::Trajectory& path = rig().trackerPath(layer);
    out.clear();
    for (Eigen::Index f = 0; f < path.rows(); ++f) out.push_back(path.row(f).transpose());
  });
}

std::vector<Ghost> FrameView::ghosts(int k) {
  std::vector<Ghost> out;
  if (!document_.hasScene()) return out;
  const int layerIndex = lastEdit_.layer;
  auto& meshes = ghostMeshes_.get({document_.rigRevision(), surfaceRevision_, layerIndex}, [](auto& m) { m.clear(); });
  struct Candidate {
    deformer::EnabledInstanceIndex rigIndex;
    double distance;
  };
  std::vector<Candidate> candidates;
  for (const deformer::EnabledInstanceIndex i : rig().enabledInstances(layerIndex))
    candidates.push_back({i, rig().poseDistance(layerIndex, rig().instanceFrame(layerIndex, i), timeline_.frame())});
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  if (k > 0 && static_cast<int>(candidates.size()) > k) candidates.resize(k);
  const scene::Layer& layer = document_.scene().layers[layerIndex];
  for (const Candidate& cand : candidates) {
    const deformer::EnabledInstanceIndex i = cand.rigIndex;
    const int frame = rig().instanceFrame(layerIndex, i);
    auto it = meshes.find(i);
    if (it == meshes.end()) {
      // The sculpt as stored: base(frame) plus its own delta alone, placed by M(frame).
      ghostCage_.resize(rig().cageVertexCount(), 3);
      const deformer::Rig::LayerEdit alone{layerIndex, &rig().instanceCarrierDelta(layerIndex, i), false};
      rig().evaluateEditedCage(frame, alone, workspace(), ghostCage_);
      GhostMesh mesh;
      mesh.positions.resize(refiner_->outputVertexCount(), 3);
      mesh.normals.resize(refiner_->outputVertexCount(), 3);
      refiner_->evaluate(ghostCage_, mesh.positions, mesh.normals);
      it = meshes.emplace(i, std::move(mesh)).first;
    }
    Ghost g;
    g.sceneIndex = rig().instanceSceneIndex(layerIndex, i);
    g.name = rig().instanceName(layerIndex, i);
    g.frame = frame;
    g.null = layer.instances[static_cast<std::size_t>(g.sceneIndex.value())].kind == scene::InstanceShape::Null;
    g.poseDistance = cand.distance;
    g.positions = &it->second.positions;
    g.normals = &it->second.normals;
    out.push_back(g);
  }
  return out;
}

const PosePlotData& FrameView::posePlot() {
  static const PosePlotData kNone;
  if (!document_.hasScene()) return kNone;
  const deformer::ShotSamples& plot = plot_.get(
      document_.rigRevision(), [&](deformer::ShotSamples& p) { p = deformer::sampleShot(rig(), rig().frames()); });
  if (lastEdit_.layer >= static_cast<int>(plot.layers.size())) return kNone;
  return plot.layers[static_cast<std::size_t>(lastEdit_.layer)];
}

std::vector<double> FrameView::channelCurve(const std::string& name) const {
  std::vector<double> values;
  if (!document_.hasScene()) return values;
  const auto& channels = document_.scene().animation.channels;
  const auto found = channels.find(name);
  if (found == channels.end()) return values;
  for (int f = timeline_.first(); f <= timeline_.last(); ++f)
    values.push_back(deformer::evaluateCurve(found->second, f));
  return values;
}

Eigen::AlignedBox3d FrameView::currentBounds() const {
  Eigen::AlignedBox3d box;
  const FrameOutput& out = output();
  for (int i = 0; i < out.worldCage.rows(); ++i) box.extend(out.worldCage.row(i).transpose());
  if (document_.hasScene() && rig().lattice(lastEdit_.layer))
    for (int i = 0; i < out.carrierWorld.rows(); ++i) box.extend(out.carrierWorld.row(i).transpose());
  return box;
}

Eigen::AlignedBox3d FrameView::shotBounds() const {
  Eigen::AlignedBox3d box;
  if (!document_.hasScene()) return box;
  Points3d cage(rig().cageVertexCount(), 3);
  for (int f = timeline_.first(); f <= timeline_.last(); ++f) {
    rig().evaluateUndeformedCage(f, cage);
    for (int i = 0; i < cage.rows(); ++i) box.extend(cage.row(i).transpose());
  }
  return box;
}

}  // namespace squashpose::viewer
