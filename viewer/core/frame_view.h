#pragma once
// What the viewport shows of the current frame, evaluated through the
// Document's Rig: the deformed cage with the sculpt in progress on top, the
// display surface refined from it, the undeformed comparison, and the views
// over the whole shot (volume curve, tracker path, ghosts, pose plot,
// bounds). It owns the display refiners and the timeline. Every shape comes
// from the Rig (evaluateCage, evaluateEditedCage for a sculpt in progress,
// evaluateUndeformedCage); it adds no pose, RBF or blend arithmetic of its
// own. Each cached result is a Cached<T> keyed by what it was built from
// (the rig's and the surface's revisions, the frame, the layer, the edit's).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "subdiv/refiner.h"
#include "deformer/rig.h"
#include "deformer/shot_samples.h"
#include "viewer/core/cached.h"
#include "viewer/core/document.h"
#include "viewer/core/motion_policy.h"
#include "viewer/core/status.h"
#include "viewer/core/timeline.h"

namespace squashpose::viewer {

using cage::Points3d;
using cage::Points3f;

/// How the surface is shown. The level is the scene's viewport level
/// (output.viewportLevel, else output.level), kept apart from the bake's level
/// as Blender's "Levels Viewport" is from "Render"; the limit setting is a
/// view setting only.
struct DisplaySettings {
  int level = 2;      ///< refinement level 0..5; default the scene's viewport level (clamped)
  bool limit = true;  ///< limit surface or level-L vertices; default the scene's
  /// What playing and scrubbing do when a frame takes longer than the scene's
  /// rate: skip frames at this level (the timeline keeps real time), or show
  /// the surface at `movingLevel` until the frame stops changing.
  MotionPolicy whileMoving = MotionPolicy::SkipFrames;
  int movingLevel = 1;  ///< 0..5, used under LowerLevel when below `level`
};

/// The current frame, evaluated. Versions tell the renderer what to re-upload.
struct FrameOutput {
  Points3d worldCage;                  ///< #V by 3, the deformed cage
  Points3d carrierWorld;               ///< the active layer's carrier points (cage vertices or lattice points)
  Points3f positions, normals;         ///< refiner output, world space
  std::uint64_t positionsVersion = 0;  ///< bumps whenever positions change
  double evaluateMs = 0.0;             ///< last compose + refine time
  double volumeRatio = 1.0;            ///< deformed / undeformed volume at this frame
};

/// What the Sculpt shows on top of the rig at the current frame.
struct CarrierEdit {
  int layer = 0;  ///< the active layer
  /// Its carrier delta (carrierPointCount by 3, object-local): what the layer
  /// gives at the frame, or the sculpt in progress. Owned by the caller.
  const Points3d* delta = nullptr;
  /// True while a sculpt is pending or a move is previewed: the delta replaces
  /// the layer's share of the frame (else the frame is exactly the rig's).
  bool replacesLayer = false;
  Revision revision = 0;  ///< bumps whenever *delta changes
};

/// One pose instance as a ghost: its sculpt at its frame, refined.
struct Ghost {
  deformer::SceneInstanceIndex sceneIndex;  ///< in the active layer's instances
  std::string name;
  int frame = 0;
  bool null = false;
  double poseDistance = 0;  ///< normalised pose distance to the current frame
  const Points3f* positions = nullptr;
  const Points3f* normals = nullptr;
};

/// The active layer's pose and α over the whole shot, for the plot panel:
/// deformer::sampleShot's, as the CSV and PNG plot have them.
using PosePlotData = deformer::LayerSamples;

class FrameView {
 public:
  FrameView(Document& document, Status& status);
  ~FrameView();
  FrameView(const FrameView&) = delete;
  FrameView& operator=(const FrameView&) = delete;

  // ---------------------------------------------------------- a new scene
  /// The display surface of a scene about to be opened, built aside. Throws InputError.
  struct Surface {
    std::unique_ptr<subdiv::Refiner> refiner;
    DisplaySettings display;
  };
  /// The scene's viewport level and limit; the policy while moving carries over.
  Surface prepare(const scene::Scene& scene) const;
  /// After the Document adopted the scene `surface` was prepared for: its
  /// shot on the timeline, at the first frame, stopped. Evaluates nothing yet.
  void adopt(Surface surface);
  /// After the shot's frames changed (Document::showClip): the timeline
  /// spans them, at the frame it was on if it is still in the shot.
  void followShotRange();

  // -------------------------------------------------------------- display
  const DisplaySettings& display() const { return display_; }
  /// Rebuilds the display refiner. Returns false (status error set) if it cannot.
  /// A level other than the scene's viewport level becomes it (an unsaved
  /// edit, saved as output.viewportLevel) unless `keepInScene` is false (a
  /// level given on the command line for one session).
  bool setDisplay(const DisplaySettings& display, bool keepInScene = true);
  /// The policy while playing or scrubbing; a view setting, never saved.
  void setMotionPolicy(MotionPolicy policy, int movingLevel);
  /// Swaps to the moving surface and back as timeline().moving() asks.
  void followMotion();
  /// The level the surface is shown at now: display().level, or movingLevel
  /// while the frame is changing under MotionPolicy::LowerLevel.
  int shownLevel() const { return lowered_ ? display_.movingLevel : display_.level; }
  const subdiv::Refiner& refiner() const { return *refiner_; }
  /// Triangles of the display surface (3 indices each), fixed per refiner.
  const std::vector<std::uint32_t>& triangles() const { return triangles_; }
  /// Bumps whenever the display surface (refiner, triangles) changes.
  Revision surfaceRevision() const { return surfaceRevision_; }

  // ----------------------------------------------------------------- time
  /// Play, stop, scrub. Frame changes go through Sculpt::setFrame, which
  /// leaves an unstored sculpt behind first.
  Timeline& timeline() { return timeline_; }
  const Timeline& timeline() const { return timeline_; }
  int frame() const { return timeline_.frame(); }

  // ----------------------------------------------------------- evaluation
  /// Brings output() up to date with the frame and `edit`; cheap if nothing changed.
  void evaluate(const CarrierEdit& edit);
  const FrameOutput& output() const { return output_.value(); }
  /// The active layer's editable points in world space at the current frame,
  /// with the sculpt in progress: cage vertices (= the deformed cage) or lattice points.
  const Points3d& carrierWorld() const { return output().carrierWorld; }
  int carrierPointCount() const { return static_cast<int>(output().carrierWorld.rows()); }
  /// The frame without any layer's deformation (for the with/without
  /// comparison): surface, cage, the active layer's carrier at rest, volume
  /// ratio 1. Computed on first request per frame.
  const FrameOutput& undeformed();
  /// Per-frame volume ratios over the shot (NaN where not computed yet).
  const std::vector<double>& volumeCurve() { return volumes(); }
  /// Computes more of the volume curve for up to `budgetMs`; false when complete.
  bool advanceVolumeCurve(double budgetMs);

  // ------------------------------------------- views over the shot (frame_view_shot.cpp)
  /// The tracker of the active layer over the shot, world space, one per frame.
  const std::vector<Eigen::Vector3d>& trackerPath();
  /// The k instances of the active layer nearest in pose space to this frame
  /// (all when k <= 0), nearest first, with refined meshes.
  std::vector<Ghost> ghosts(int k);
  const PosePlotData& posePlot();
  /// The channel's value at every frame of the shot (first frame first), as
  /// the pose features read it (deformer::evaluateCurve); empty if none.
  std::vector<double> channelCurve(const std::string& name) const;
  /// World-space bounding box of the deformed cage at the current frame.
  Eigen::AlignedBox3d currentBounds() const;
  /// Of the undeformed cage over the whole shot (for Home).
  Eigen::AlignedBox3d shotBounds() const;

 private:
  using RigFrame = std::tuple<Revision, Revision, int, int>;  ///< rig, surface, layer, frame
  bool ready() const { return document_.hasScene() && lastEdit_.delta != nullptr; }
  const deformer::Rig& rig() const { return document_.rig(); }
  deformer::Rig::Workspace& workspace();
  void surfaceChanged();  ///< re-evaluates on the new surface
  void forgetMovingSurface();
  void composeCage(FrameOutput& out);
  void placeCarrier(int frame, const Points3d& carrierDelta, FrameOutput& out) const;
  void refine(FrameOutput& out) const;
  double undeformedVolume(int frame);
  std::vector<double>& undeformedVolumes();
  std::vector<double>& volumes();  ///< the volume curve, for the current rig and surface

  Document& document_;
  Status& status_;
  DisplaySettings display_;
  std::unique_ptr<subdiv::Refiner> refiner_;
  std::vector<std::uint32_t> triangles_;
  // The other of the display and moving surfaces (built on first use), swapped
  // with refiner_/triangles_ when playback or scrubbing starts or stops.
  std::unique_ptr<subdiv::Refiner> parkedRefiner_;
  std::vector<std::uint32_t> parkedTriangles_;
  bool lowered_ = false;  ///< refiner_ is the moving surface
  Revision surfaceRevision_ = 0;
  Timeline timeline_;
  CarrierEdit lastEdit_;  ///< what evaluate() was last given (surface changes re-evaluate it)

  Cached<std::unique_ptr<deformer::Rig::Workspace>, Revision> workspace_;  // by rig
  /// By rig, surface, layer, frame, edit revision, whether the edit replaces the layer.
  Cached<FrameOutput, std::tuple<Revision, Revision, int, int, Revision, bool>> output_;
  Cached<FrameOutput, RigFrame> undeformed_;
  Cached<std::vector<double>, std::tuple<Revision, Revision>> volumeCurve_;     // by rig, surface
  Cached<std::vector<double>, Revision> undeformedVolumes_;                     // by surface
  Cached<double, Revision> restVolume_;                                         // by surface
  Cached<std::unique_ptr<deformer::Rig::Workspace>, Revision> curveWorkspace_;  // by rig
  Points3d curveCage_;
  Points3f curvePositions_, curveNormals_;

  Cached<std::vector<Eigen::Vector3d>, std::tuple<Revision, int>> trackerPath_;  // by rig, layer
  struct GhostMesh {
    Points3f positions, normals;
  };
  /// By rig, surface, layer; the meshes by the rig's (enabled) instance index.
  Cached<std::map<deformer::EnabledInstanceIndex, GhostMesh>, std::tuple<Revision, Revision, int>> ghostMeshes_;
  Points3d ghostCage_;
  Cached<deformer::ShotSamples, Revision> plot_;  // by rig
};

}  // namespace squashpose::viewer
