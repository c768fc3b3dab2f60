#include <algorithm>

#include "viewer/core/session.h"
#include "viewer/core/session_caches.h"

// Views over the shot for the active layer: the tracker's path, ghosts of the
// nearest instances, the pose plot, and bounding boxes for the camera.
namespace squashpose::viewer {

const std::vector<Eigen::Vector3d>& Session::trackerPath() {
  Caches& c = *caches_;
  if (rig_ && (c.pathKey != rigVersion_ || c.pathLayer != activeLayer_)) {
    const deformer::Trajectory& path = rig_->trackerPath(activeLayer_);
    c.trackerPath.clear();
    for (Eigen::Index f = 0; f < path.rows(); ++f) c.trackerPath.push_back(path.row(f).transpose());
    c.pathKey = rigVersion_;
    c.pathLayer = activeLayer_;
  }
  return c.trackerPath;
}

std::vector<Ghost> Session::ghosts(int k) {
  std::vector<Ghost> out;
  if (!rig_) return out;
  Caches& c = *caches_;
  if (c.ghostKey != rigVersion_ || c.ghostLayer != activeLayer_ || c.ghostTopology != topologyVersion_) {
    c.ghostMeshes.clear();
    c.ghostKey = rigVersion_;
    c.ghostLayer = activeLayer_;
    c.ghostTopology = topologyVersion_;
  }
  struct Candidate {
    int rigIndex;
    double distance;
  };
  std::vector<Candidate> candidates;
  for (int i = 0; i < rig_->instanceCount(activeLayer_); ++i)
    candidates.push_back(
        {i, rig_->poseDistance(activeLayer_, rig_->instanceFrame(activeLayer_, i), timeline_.frame())});
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  if (k > 0 && static_cast<int>(candidates.size()) > k) candidates.resize(k);
  const scene::Layer& layer = scene_.layers[activeLayer_];
  for (const Candidate& cand : candidates) {
    const int i = cand.rigIndex;
    const int frame = rig_->instanceFrame(activeLayer_, i);
    auto it = c.ghostMeshes.find(i);
    if (it == c.ghostMeshes.end()) {
      // The sculpt as stored: base(frame) plus its own delta alone, placed by M(frame).
      c.ghostCage.resize(rig_->cageVertexCount(), 3);
      const deformer::Rig::LayerEdit alone{activeLayer_, &rig_->instanceCarrierDelta(activeLayer_, i), false};
      rig_->evaluateEditedCage(frame, alone, *workspace_, c.ghostCage);
      Caches::Mesh mesh;
      mesh.positions.resize(refiner_->outputVertexCount(), 3);
      mesh.normals.resize(refiner_->outputVertexCount(), 3);
      refiner_->evaluate(c.ghostCage, mesh.positions, mesh.normals);
      it = c.ghostMeshes.emplace(i, std::move(mesh)).first;
    }
    Ghost g;
    g.sceneIndex = rig_->instanceSceneIndex(activeLayer_, i);
    g.name = rig_->instanceName(activeLayer_, i);
    g.frame = frame;
    g.null = layer.instances[g.sceneIndex].kind == scene::InstanceShape::Null;
    g.poseDistance = cand.distance;
    g.positions = &it->second.positions;
    g.normals = &it->second.normals;
    out.push_back(g);
  }
  return out;
}

const PosePlotData& Session::posePlot() {
  Caches& c = *caches_;
  if (rig_ && c.plotKey != rigVersion_) {
    c.plot = deformer::sampleShot(*rig_, rig_->frames());
    c.plotKey = rigVersion_;
  }
  static const PosePlotData kNone;
  if (!rig_ || activeLayer_ >= static_cast<int>(c.plot.layers.size())) return kNone;
  return c.plot.layers[static_cast<std::size_t>(activeLayer_)];
}

Eigen::AlignedBox3d Session::currentBounds() const {
  Eigen::AlignedBox3d box;
  for (int i = 0; i < output_.worldCage.rows(); ++i) box.extend(output_.worldCage.row(i).transpose());
  if (activeIsLattice())
    for (int i = 0; i < output_.carrierWorld.rows(); ++i) box.extend(output_.carrierWorld.row(i).transpose());
  return box;
}

Eigen::AlignedBox3d Session::shotBounds() const {
  Eigen::AlignedBox3d box;
  if (!rig_) return box;
  Points3d cage(rig_->cageVertexCount(), 3);
  for (int f = timeline_.first(); f <= timeline_.last(); ++f) {
    rig_->evaluateUndeformedCage(f, cage);
    for (int i = 0; i < cage.rows(); ++i) box.extend(cage.row(i).transpose());
  }
  return box;
}

}  // namespace squashpose::viewer
