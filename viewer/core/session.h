#pragma once
// The editing session behind the viewer window: the scene being authored, its
// compiled rig, the current frame and the sculpt in progress, undo, saving.
// No GL and no window: the window feeds it user actions and draws what it
// exposes, so every rule here is unit-tested without a GPU.
//
// Sculpting follows the paper's workflow: go to a frame, reshape the active
// layer's carrier (cage vertices or lattice points), press I to store the shape
// as a pose instance at that frame. What is being sculpted is the layer's delta
// at the frame as the rig interpolates it, plus the artist's changes; storing it
// re-solves the layer (Rig::recompileLayer) and re-evaluates the frame.
//
// Every shape shown comes from the Rig (evaluateCage, evaluateEditedCage for a
// sculpt in progress, evaluateUndeformedCage); the session adds no pose, RBF or
// blend arithmetic of its own. Its methods live in files by concern:
// session.cpp (scene, display, time, layers), session_edits.cpp (picking,
// transform, instance edits, undo), session_structure.cpp (adding, removing,
// renaming, moving layers; channels), session_item.cpp (typed median, reset
// to original, where a new instance starts), session_save.cpp,
// session_evaluation.cpp (the frame and its caches), session_views.cpp
// (ghosts, plot, path, bounds).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "subdiv/refiner.h"
#include "deformer/rig.h"
#include "deformer/shot_samples.h"
#include "scene/scene.h"
#include "viewer/core/camera.h"
#include "viewer/core/edit_state.h"
#include "viewer/core/selection.h"
#include "viewer/core/motion_policy.h"
#include "viewer/core/timeline.h"
#include "viewer/core/transform_tool.h"
#include "viewer/core/undo_stack.h"

namespace squashpose::viewer {

using cage::Points3f;
using cage::Points3d;

/// How the surface is shown. The level is the scene's viewport level
/// (output.viewportLevel, else output.level), kept apart from the bake's level
/// as Blender's "Levels Viewport" is from "Render"; the limit setting is a
/// view setting only.
struct DisplaySettings {
  int level = 2;       ///< refinement level 0..5; default the scene's viewport level (clamped)
  bool limit = true;   ///< limit surface or level-L vertices; default the scene's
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

/// One pose instance as a ghost: its sculpt at its frame, refined.
struct Ghost {
  int sceneIndex = 0;       ///< in the active layer's instances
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

class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // ---------------------------------------------------------------- scene
  /// Loads and compiles a scene file, or starts a new scene from a bare cage
  /// (.obj, .off, .ply: openCage). On failure returns false, error() says why
  /// (one line, naming the file or JSON path) and the session keeps what it had
  /// (possibly nothing).
  bool open(const std::string& path);
  /// File > New from cage: the starter scene of `squashpose init`
  /// (scene::makeStarterScene) for the cage, untitled until saved as a scene
  /// file. Same failure rules as open().
  bool openCage(const std::string& cagePath);
  /// A scene from a bare cage that has no scene file yet: save() refuses,
  /// saveAs() asks where (scene().path is the suggestion, beside the cage).
  bool untitled() const { return untitled_; }
  /// Takes an already loaded scene (tests, tools). Same failure rules as open().
  bool setScene(scene::Scene scene);
  bool hasScene() const { return rig_ != nullptr; }
  const scene::Scene& scene() const { return scene_; }
  const deformer::Rig& rig() const { return *rig_; }

  /// The last error (load, compile, save, refused edit); empty when none.
  const std::string& error() const { return error_; }
  void clearError() { error_.clear(); }
  /// The last informational message ("stored pose-10", "saved ball.json").
  const std::string& message() const { return message_; }
  void setMessage(const std::string& message) { message_ = message; }
  /// Every warning about the shot, one line each naming its layer: the
  /// library's own list (deformer::shotWarnings), as bake and inspect give it.
  std::vector<std::string> warnings() const;

  // -------------------------------------------------------------- display
  const DisplaySettings& display() const { return display_; }
  /// Rebuilds the display refiner. Returns false (error() set) if it cannot.
  /// A level other than the scene's viewport level becomes it (an unsaved
  /// edit, saved as output.viewportLevel) unless `keepInScene` is false (a
  /// level given on the command line for one session).
  bool setDisplay(const DisplaySettings& display, bool keepInScene = true);
  /// The policy while playing or scrubbing; a view setting, never saved.
  void setMotionPolicy(MotionPolicy policy, int movingLevel);
  /// The level the surface is shown at now: display().level, or movingLevel
  /// while the frame is changing under MotionPolicy::LowerLevel.
  int shownLevel() const { return lowered_ ? display_.movingLevel : display_.level; }
  const subdiv::Refiner& refiner() const { return *refiner_; }
  /// Triangles of the display surface (3 indices each), fixed per refiner.
  const std::vector<std::uint32_t>& triangles() const { return triangles_; }
  std::uint64_t topologyVersion() const { return topologyVersion_; }
  /// Bumps whenever the rig is re-solved (ghosts, plots and paths follow it).
  std::uint64_t rigVersion() const { return rigVersion_; }

  // ----------------------------------------------------------------- time
  Timeline& timeline() { return timeline_; }
  const Timeline& timeline() const { return timeline_; }
  int frame() const { return timeline_.frame(); }
  /// Goes to a frame. An unstored sculpt is left behind, with an undo step that
  /// brings it back. Returns true if the frame changed.
  bool setFrame(int frame);
  /// Advances playback; see Timeline::tick.
  bool tick(double seconds);
  /// Frames of the active layer's instances (all, enabled or not).
  std::vector<int> instanceFrames() const;

  // --------------------------------------------------------------- layers
  int activeLayer() const { return activeLayer_; }
  void setActiveLayer(int layer);
  bool activeIsLattice() const;
  /// The lattice of the active layer, or nullptr.
  const deformer::Lattice* activeLattice() const;

  // -------------------------------------------------- layers and channels
  // Edits of the scene's structure (session_structure.cpp): each is one undo
  // step, re-compiles the rig, and is refused as a whole (error() says why,
  // nothing changes) when scene/scene_edits.h or the rig refuses it.

  /// A layer the Layers panel adds: its carrier (the cage, or a lattice with
  /// its points, padding and basis) and a name ("" = "layer", made unique).
  struct NewLayer {
    std::string name;
    scene::CarrierKind carrier = scene::CarrierKind::Cage;
    scene::LatticeSpec lattice;  ///< Lattice carrier only
  };
  /// Adds a layer with the starter pose space (scene::makeStarterLayer) after
  /// the active one, and makes it the active layer.
  bool addLayer(const NewLayer& layer);
  /// Refused for the only layer: there is always one to sculpt on.
  bool removeLayer(int layer);
  bool renameLayer(int layer, const std::string& name);
  /// Moves layers[from] to position `to`; the active layer stays active.
  bool moveLayer(int from, int to);

  /// A new channel keyed `value` at the current frame.
  bool addChannel(const std::string& name, double value, scene::Interpolation interpolation);
  /// Renames the channel and every feature that reads it.
  bool renameChannel(const std::string& from, const std::string& to);
  /// Refused, naming them, while features read the channel.
  bool removeChannel(const std::string& name);
  /// Keys `value` at the current frame (a new key, or the frame's key).
  bool keyChannel(const std::string& name, double value);
  /// Removes the current frame's key (refused for the channel's last key).
  bool removeChannelKey(const std::string& name);
  bool setChannelInterpolation(const std::string& name, scene::Interpolation interpolation);
  /// Makes feature `feature` of `layer` a channel feature reading `channel`.
  /// An empty name creates a new channel for it (keyed 0 at the current
  /// frame): a channel feature never names a channel that does not exist.
  bool readChannel(int layer, int feature, const std::string& channel);
  /// The channel's value at every frame of the shot (first frame first), as
  /// the pose features read it (deformer::evaluateCurve); empty if none.
  std::vector<double> channelCurve(const std::string& name) const;

  // ------------------------------------------------- editable carrier points
  /// The active layer's editable points in world space at the current frame,
  /// with the sculpt in progress: cage vertices (= the deformed cage) or lattice points.
  const Points3d& carrierWorld() const { return output_.carrierWorld; }
  int carrierPointCount() const { return static_cast<int>(output_.carrierWorld.rows()); }
  /// The points as the picker sees them: where they are drawn, deformed or
  /// (`deformed` false, the "without" view) undeformed. Cage vertices facing
  /// away from the camera are not pickable unless xray; lattice points always are.
  std::vector<PickablePoint> pickablePoints(const OrbitCamera& camera, const Viewport& viewport,
                                            bool xray, bool deformed = true);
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
  enum class SculptStart { CurrentBlend, Original };
  SculptStart sculptStart() const { return sculptStart_; }
  void setSculptStart(SculptStart start) { sculptStart_ = start; }

  /// True when the carrier has changes not yet stored with I.
  bool editPending() const { return editPending_; }
  const Points3d& editDelta() const { return editDelta_; }

  // ------------------------------------------------------------ transform
  void beginTransform(TransformMode mode, const Eigen::Vector2d& mouse, const OrbitCamera& camera,
                      const Viewport& viewport);
  TransformTool& tool() { return tool_; }
  const TransformTool& tool() const { return tool_; }
  /// After changing the tool (mouse, axis, typed value, radius): preview it.
  void updateTransform();
  void confirmTransform();
  void cancelTransform();
  ProportionalSettings& proportional() { return proportional_; }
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

  // ------------------------------------------------------- instance edits
  /// I: stores the carrier's current shape as the active layer's instance at
  /// this frame (new, or updating the frame's instance). Returns false with
  /// error() set if the layer cannot be solved with it (the edit is undone).
  bool storeInstance();
  /// Shift+I: a null instance at this frame.
  bool storeNullInstance();
  bool removeInstance(int sceneIndex);
  bool renameInstance(int sceneIndex, const std::string& name);
  bool retimeInstance(int sceneIndex, int frame);
  bool setInstanceEnabled(int sceneIndex, bool enabled);
  /// Any other edit of a layer (pose space, σ, λ, carrier, enable): applies
  /// `change` to a copy, re-solves, and keeps it only if it solves.
  bool editLayer(int layer, const std::function<void(scene::Layer&)>& change,
                 const std::string& label);
  /// Starts / ends a continuous edit (a slider drag) that is one undo step.
  void beginContinuousEdit(const std::string& label);
  void endContinuousEdit();

  // ----------------------------------------------------------------- undo
  bool canUndo() const { return undo_.canUndo(); }
  bool canRedo() const { return undo_.canRedo(); }
  /// Steps there are to undo.
  int undoSteps() const { return static_cast<int>(undo_.undoCount()); }
  bool undo();
  bool redo();

  // ----------------------------------------------------------------- save
  /// Unsaved edits since open / the last save.
  bool modified() const { return modified_; }
  bool save();
  bool saveAs(const std::string& path);
  /// Sculpt files this session created (absolute paths), each with the scene
  /// file it was written for. After a save, those the saved scene no longer
  /// refers to (the instance was renamed or removed) are deleted; no other file
  /// ever is.
  const std::map<std::string, std::string>& ownSculptFiles() const { return ownSculptFiles_; }
  /// "<dir>/<stem>.autosave.json" beside the scene file ("" when unsaved).
  std::string autosavePath() const;
  /// Writes the autosave if there are edits it does not have yet. The
  /// autosave is self-contained (sculpts are inlined as deltas), so it never
  /// writes over the scene's own files.
  bool autosave();

  // ----------------------------------------------------------- evaluation
  /// Brings output() up to date with the frame and the edits; cheap if nothing changed.
  void evaluate();
  const FrameOutput& output() const { return output_; }
  /// The frame without any layer's deformation (for the with/without
  /// comparison): surface, cage, the active layer's carrier at rest, volume
  /// ratio 1. Computed on first request per frame.
  const FrameOutput& undeformed();
  /// Per-frame volume ratios over the shot (NaN where not computed yet).
  const std::vector<double>& volumeCurve() const { return volumeCurve_; }
  /// Computes more of the volume curve for up to `budgetMs`; false when complete.
  bool advanceVolumeCurve(double budgetMs);
  /// The tracker of the active layer over the shot, world space, one per frame.
  const std::vector<Eigen::Vector3d>& trackerPath();
  /// The k instances of the active layer nearest in pose space to this frame
  /// (all when k <= 0), nearest first, with refined meshes.
  std::vector<Ghost> ghosts(int k);
  const PosePlotData& posePlot();
  /// World-space bounding box of the deformed cage at the current frame.
  Eigen::AlignedBox3d currentBounds() const;
  /// Of the undeformed cage over the whole shot (for Home).
  Eigen::AlignedBox3d shotBounds() const;

 private:
  bool stepHistory(bool forward);  ///< undo (false) or redo (true)
  bool editStructure(const std::function<void(scene::Scene&)>& change, const std::string& label,
                     int activeAfter, bool keepSculpt);
  bool editChannel(const std::string& name, const std::function<void(scene::ScalarCurve&)>& change,
                   const std::string& label);
  void startSculpt();
  bool finishPointEdit(EditState before, const std::string& label);
  struct Caches;
  EditState snapshot() const;
  void restore(EditState state);
  void pushUndo(const std::string& label);
  bool compileAll(std::string* error);
  bool resolveLayer(int layer, const std::vector<int>* edited, std::string* error);
  void invalidateRig();
  void refreshFrameCache();
  void composeCage();
  void placeCarrier(int frame, const Points3d& carrierDelta, FrameOutput& out) const;
  void refine(FrameOutput& out) const;
  void refineCurrent();
  double undeformedVolume(int frame);
  void avoidForeignFiles(scene::Scene& copy) const;
  /// Adds the instance `add` makes in the active layer at this frame (it returns
  /// its index), re-solves, and records one undo step labelled "VERB NAME at frame F".
  bool addInstance(const EditState& undoState, const std::string& verb,
                   const std::function<int(scene::Layer&, int frame)>& add);
  bool commitLayers(std::vector<scene::Layer> before, int layer, const std::vector<int>* edited,
                    const std::string& label);

  scene::Scene scene_;
  std::unique_ptr<deformer::Rig> rig_;
  std::unique_ptr<deformer::Rig::Workspace> workspace_;
  std::unique_ptr<subdiv::Refiner> refiner_;
  std::vector<std::uint32_t> triangles_;
  // The other of the display and moving surfaces (built on first use), swapped
  // with refiner_/triangles_ when playback or scrubbing starts or stops.
  std::unique_ptr<subdiv::Refiner> parkedRefiner_;
  std::vector<std::uint32_t> parkedTriangles_;
  bool lowered_ = false;  ///< refiner_ is the moving surface
  void followMotion();            ///< swaps the surfaces as timeline().moving() asks
  void forgetMovingSurface();     ///< after a display change or a new scene
  void surfaceChanged();          ///< everything refined from the surface is stale
  DisplaySettings display_;
  Timeline timeline_;
  int activeLayer_ = 0;
  Selection selection_;
  Points3d editDelta_;
  bool editPending_ = false;
  TransformTool tool_;
  Points3d editBeforeTransform_, transformStart_;
  bool editPendingBeforeTransform_ = false;
  Eigen::Matrix3d transformLinearInverse_ = Eigen::Matrix3d::Identity();
  ProportionalSettings proportional_;
  PivotSettings pivot_;
  SculptStart sculptStart_ = SculptStart::CurrentBlend;
  /// Identifies the layers' order and the channels as compiled: a fresh value
  /// at every structural edit, so undo knows when it must compile again.
  std::uint64_t structureId_ = 0, structureSerial_ = 0;
  UndoStack<EditState> undo_;
  std::optional<EditState> continuousBefore_;
  std::string continuousLabel_;
  bool modified_ = false;
  bool untitled_ = false;
  bool autosaved_ = true;
  std::string error_, message_;

  std::map<std::string, std::string> ownSculptFiles_;

  // Per-frame state (rebuilt when the frame, the rig or the active layer change).
  std::uint64_t rigVersion_ = 0, topologyVersion_ = 0;
  int cachedFrame_ = -1, cachedLayer_ = -1;
  std::uint64_t cachedRigVersion_ = ~0ull;
  bool cageDirty_ = true;
  FrameOutput output_, undeformed_;
  int undeformedFrame_ = -1;
  std::uint64_t undeformedRig_ = ~0ull;
  std::vector<double> volumeCurve_, undeformedVolumes_;
  std::unique_ptr<Caches> caches_;
};

}  // namespace squashpose::viewer
