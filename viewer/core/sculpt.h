#pragma once
// The sculpt in progress, as the paper's workflow has it: go to a frame,
// reshape the active layer's carrier (cage vertices or lattice points), press
// I to store the shape as a pose instance at that frame. What is being
// sculpted is the layer's delta at the frame as the rig interpolates it, plus
// the artist's changes; storing it re-solves the layer (through the Document)
// and the FrameView shows the result.
//
// It holds where the artist is (the active layer; the frame is the
// FrameView's timeline, changed here so that an unstored sculpt is left
// behind with an undo step), which points are selected, the transform tool
// with its proportional and pivot settings, and the delta being sculpted. It is
// the Document's Editor: its state is part of every undo step.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "deformer/rig.h"
#include "viewer/core/cached.h"
#include "viewer/core/camera.h"
#include "viewer/core/document.h"
#include "viewer/core/frame_view.h"
#include "viewer/core/selection.h"
#include "viewer/core/status.h"
#include "viewer/core/transform_tool.h"

namespace squashpose::viewer {

class Sculpt final : public Document::Editor {
 public:
  Sculpt(Document& document, FrameView& view, Status& status);
  ~Sculpt() override;

  /// After a new scene: the first layer, nothing selected or pending, no tool.
  /// Evaluates the first frame.
  void reset();
  /// Brings the FrameView up to date with the frame, the rig and the sculpt.
  void evaluate();

  // ------------------------------------------------------- where the artist is
  int activeLayer() const override { return activeLayer_; }
  void setActiveLayer(int layer);
  /// The lattice of the active layer, or nullptr.
  const deformer::Lattice* activeLattice() const;
  bool activeIsLattice() const { return activeLattice() != nullptr; }
  /// Goes to a frame. An unstored sculpt is left behind, with an undo step that
  /// brings it back. Returns true if the frame changed.
  bool setFrame(int frame);
  /// Advances playback; see Timeline::tick.
  bool tick(double seconds);
  /// Frames of the active layer's instances (all, enabled or not).
  std::vector<int> instanceFrames() const;

  // ------------------------------------------------- editable carrier points
  /// The points as the picker sees them: where they are drawn, deformed or
  /// (`deformed` false, the "without" view) undeformed. Cage vertices facing
  /// away from the camera are not pickable unless xray; lattice points always are.
  std::vector<PickablePoint> pickablePoints(const OrbitCamera& camera, const Viewport& viewport, bool xray,
                                            bool deformed = true);
  Selection& selection() { return selection_; }
  const Selection& selection() const { return selection_; }
  /// Selection edits that are undoable as Blender's are (A, Alt+A, click, box).
  void changeSelection(const std::function<void(Selection&)>& change);

  /// The selection's median in world space (Blender's N panel "Median"), or
  /// nullopt when nothing is selected.
  std::optional<Eigen::Vector3d> selectionMedian() const;
  /// Moves the selected points together so that their median is `world`:
  /// one undo step, a sculpt in progress like a move with G.
  bool setSelectionMedian(const Eigen::Vector3d& world);
  /// The selected points back to the original shape at this frame: the active
  /// layer's delta there becomes zero, so the instance being sculpted has the
  /// carrier's undeformed points (the cage as the animation alone puts it, or
  /// the lattice at rest) there. One undo step.
  bool resetSelectionToOriginal();

  /// What the sculpt of a new instance (a frame without one on the active
  /// layer) starts from when the first edit begins, and what I stores there
  /// without edits: the layer's current blend at the frame, or the original
  /// (no delta). A view setting, as the pivot: not saved, not undone.
  enum class Start { CurrentBlend, Original };
  Start start() const { return start_; }
  void setStart(Start start) { start_ = start; }

  /// True when the carrier has changes not yet stored with I.
  bool editPending() const { return editPending_; }
  const Points3d& editDelta() const { return delta_.value(); }

  // ------------------------------------------------------------ transform
  void beginTransform(TransformMode mode, const Eigen::Vector2d& mouse, const OrbitCamera& camera,
                      const Viewport& viewport);
  TransformTool& tool() { return tool_; }
  const TransformTool& tool() const { return tool_; }
  /// After changing the tool (mouse, axis, typed value, radius): preview it.
  void updateTransform();
  void confirmTransform();
  void cancelTransform() override;
  ProportionalSettings& proportional() { return proportional_; }
  const ProportionalSettings& proportional() const { return proportional_; }
  /// What S and R turn about, and the 3D cursor (world space). View settings,
  /// as Blender's pivot point: not saved, not undone.
  struct PivotSettings {
    PivotMode mode = PivotMode::MedianPoint;
    Eigen::Vector3d cursor = Eigen::Vector3d::Zero();
  };
  PivotSettings& pivot() { return pivot_; }
  const PivotSettings& pivot() const { return pivot_; }
  /// The pivot as the tool takes it: the settings, the selection's active
  /// point, the scene's up axis and the active carrier's edges.
  PivotContext pivotContext() const;

  // ------------------------------------------------------------ instances
  /// I: stores the carrier's current shape as the active layer's instance at
  /// this frame (new, or updating the frame's instance). Returns false with
  /// the status error set if the layer cannot be solved with it (the edit is undone).
  bool storeInstance();
  /// Shift+I: a null instance at this frame.
  bool storeNullInstance();

  // ------------------------------------------------------ Document::Editor
  SculptState state() const override;
  bool sculptPending() const override { return editPending_; }
  void edited(int activeLayer, bool keepSculpt) override;
  void shotChanged() override;
  void restore(SculptState state) override;

 private:
  const deformer::Rig& rig() const { return document_.rig(); }
  void startSculpt();
  bool readyForPointEdit();
  bool finishPointEdit(EditState before, const std::string& label);
  static constexpr const char* kSelectFirst = "select points first (click, B, A)";
  void deltaChanged();           ///< the delta was edited in place
  void backToTheRig();           ///< the next evaluate() takes the layer's blend again
  bool showStored(bool stored);  ///< after I / Shift+I: the re-solved layer's shape

  Document& document_;
  FrameView& view_;
  Status& status_;
  int activeLayer_ = 0;
  Selection selection_;
  /// The delta being sculpted: built from the layer's blend at (rig, layer,
  /// frame); while a sculpt is pending a rebuild keeps what was sculpted.
  Cached<Points3d, std::tuple<Revision, int, int>> delta_;
  Revision deltaRevision_ = 0;
  bool editPending_ = false;
  Cached<std::unique_ptr<deformer::Rig::Workspace>, Revision> workspace_;  // by rig
  TransformTool tool_;
  Points3d editBeforeTransform_, transformStart_;
  bool editPendingBeforeTransform_ = false;
  Eigen::Matrix3d transformLinearInverse_ = Eigen::Matrix3d::Identity();
  ProportionalSettings proportional_;
  PivotSettings pivot_;
  Start start_ = Start::CurrentBlend;
};

}  // namespace squashpose::viewer
