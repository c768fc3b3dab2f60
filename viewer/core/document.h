#pragma once
// The scene being authored, always with its compiled rig: every edit is tried
// on the scene, re-solved (Rig::recompileLayer, or a whole compile for the
// layers' order and the channels) and kept only if it solves; otherwise it is
// refused as a whole, the status says why, and nothing changes. Undo, the
// dirty state (one path: markChanged), saving and the autosave live here too.
//
// The Document knows nothing of the frame being shown or the sculpt in
// progress. An undo step also holds where the artist was and the unstored
// sculpt (edit_state.h); the Document asks its Editor (the Sculpt) for them,
// gives them back on undo, and tells it after each edit so that it shows the
// edited scene.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "deformer/rig.h"
#include "scene/scene.h"
#include "viewer/core/cached.h"
#include "viewer/core/edit_state.h"
#include "viewer/core/status.h"
#include "viewer/core/undo_stack.h"

namespace squashpose::viewer {

class Document {
 public:
  /// The side of an edit the Document does not own (the Sculpt implements it).
  class Editor {
   public:
    virtual ~Editor() = default;
    /// The editor's part of an undo step, as it is now.
    virtual SculptState state() const = 0;
    virtual int activeLayer() const = 0;
    /// True when a sculpt is not stored yet (saving says it is not in the file).
    virtual bool sculptPending() const = 0;
    /// A move in progress ends (cancelled) before a structural edit or an undo.
    virtual void cancelTransform() = 0;
    /// After an edit (or a refused one): `activeLayer` is active; the sculpt
    /// in progress stays unless `keepSculpt` is false. Shows the scene as it is.
    virtual void edited(int activeLayer, bool keepSculpt) = 0;
    /// After the shot's frames changed (another clip shown, or that undone),
    /// before restore(): the timeline spans them.
    virtual void shotChanged() = 0;
    /// After undo or redo restored the scene and compiled it.
    virtual void restore(SculptState state) = 0;
  };

  explicit Document(Status& status);
  ~Document();
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;
  /// Set before any edit (the Sculpt sets itself); every edit and undo tells it.
  void setEditor(Editor* editor) { editor_ = editor; }

  // ------------------------------------------------------------- the scene
  /// The viewer's own compile of `scene` (no refiner: the display surface is
  /// the FrameView's). Throws InputError.
  static std::unique_ptr<deformer::Rig> compile(const scene::Scene& scene);
  /// Takes a scene and its compile(): undo cleared, unmodified, titled.
  void adopt(scene::Scene scene, std::unique_ptr<deformer::Rig> rig);
  bool hasScene() const { return rig_ != nullptr; }
  const scene::Scene& scene() const { return scene_; }
  const deformer::Rig& rig() const { return *rig_; }
  /// Bumps at every compile and re-solve of the rig (what is evaluated from it follows).
  Revision rigRevision() const { return rigRevision_; }
  /// Every warning about the shot, one line each naming its layer: the
  /// library's own list (deformer::shotWarnings), as bake and inspect give it.
  std::vector<std::string> warnings() const;

  // ------------------------------------------------------------ dirty state
  /// Unsaved edits since open / the last save.
  bool modified() const { return modified_; }
  /// The one path by which the scene becomes modified: unsaved, and newer
  /// than the autosave.
  void markChanged();
  /// A scene from a bare cage that has no scene file yet: save() refuses,
  /// saveAs() asks where (scene().path is the suggestion, beside the cage).
  bool untitled() const { return untitled_; }
  /// Nothing of it is on disk yet (File > New from cage).
  void markUntitled();

  // ------------------------------------------------------------ layer edits
  /// Any edit of a layer (pose space, σ, λ, carrier, enable): applies `change`
  /// to the scene, re-solves, and keeps it only if it solves. One undo step
  /// (a continuous edit's steps are one together).
  bool editLayer(int layer, const std::function<void(scene::Layer&)>& change, const std::string& label);
  /// Adds the instance `add` makes in `layer` at `frame` (it returns its index),
  /// re-solves, and records one undo step back to `undoState`, labelled
  /// "VERB NAME at frame F". The editor is not told: it shows the new instance itself.
  bool addInstance(const EditState& undoState, int layer, int frame, const std::string& verb,
                   const std::function<int(scene::Layer&, int frame)>& add);
  /// The instance edits of the Instances panel and Delete; `instance` is its
  /// place in the scene layer's instances (enabled or not).
  bool removeInstance(int layer, deformer::SceneInstanceIndex instance);
  bool renameInstance(int layer, deformer::SceneInstanceIndex instance, const std::string& name);
  bool retimeInstance(int layer, deformer::SceneInstanceIndex instance, int frame);
  bool setInstanceEnabled(int layer, deformer::SceneInstanceIndex instance, bool enabled);
  /// The display level kept in the scene (output.viewportLevel): an unsaved
  /// edit, not an undo step.
  void setViewportLevel(int level);
  /// A glTF scene shown on another clip of its skeleton, as `bake --clip`
  /// shows it (scene::showGltfClip: the instances keep the clip they were
  /// sculpted on): the shot becomes the frames that clip spans. An unsaved
  /// edit and an undo step: undo shows the clip before, with its frames.
  /// Refused (the status says why, nothing changes) when the scene does not
  /// compile on it.
  bool showClip(const std::string& clip);

  // --------------------------------------------------- layers and channels
  // Edits of the scene's structure (document_structure.cpp): each is one undo
  // step, re-compiles the rig, and is refused as a whole (the status says
  // why, nothing changes) when scene/scene_edits.h or the rig refuses it.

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

  /// A new channel keyed `value` at `frame`.
  bool addChannel(const std::string& name, int frame, double value, scene::Interpolation interpolation);
  /// Renames the channel and every feature that reads it.
  bool renameChannel(const std::string& from, const std::string& to);
  /// Refused, naming them, while features read the channel.
  bool removeChannel(const std::string& name);
  /// Keys `value` at `frame` (a new key, or the frame's key).
  bool keyChannel(const std::string& name, int frame, double value);
  /// Removes the key at `frame` (refused for the channel's last key).
  bool removeChannelKey(const std::string& name, int frame);
  bool setChannelInterpolation(const std::string& name, scene::Interpolation interpolation);
  /// Makes feature `feature` of `layer` a channel feature reading `channel`.
  /// An empty name creates a new channel for it (keyed 0 at `frame`): a
  /// channel feature never names a channel that does not exist.
  bool readChannel(int layer, int feature, const std::string& channel, int frame);

  // ------------------------------------------------------------------ undo
  /// The state an edit made now would go back to (the editor's part included).
  EditState snapshot() const;
  /// Records `before` as the undo step of an edit named `label`.
  /// `keepsScene`: the edit leaves the scene as it was (a selection), so undo
  /// and redo across it do not make a saved scene modified.
  void pushUndo(EditState before, const std::string& label, bool keepsScene = false);
  bool canUndo() const { return undo_.canUndo(); }
  bool canRedo() const { return undo_.canRedo(); }
  /// Steps there are to undo.
  int undoSteps() const { return static_cast<int>(undo_.undoCount()); }
  bool undo();
  bool redo();
  /// Starts / ends a continuous edit (a slider drag) that is one undo step.
  void beginContinuousEdit(const std::string& label);
  void endContinuousEdit();

  // ------------------------------------------------------------------ save
  bool save();
  bool saveAs(const std::string& path);
  /// Sculpt files this document created (absolute paths), each with the scene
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

 private:
  bool stepHistory(bool forward);  ///< undo (false) or redo (true)
  void restore(EditState state);
  ClipState snapshotClip() const;
  bool editStructure(const std::function<void(scene::Scene&)>& change, const std::string& label, int activeAfter,
                     bool keepSculpt);
  bool editChannel(const std::string& name, const std::function<void(scene::ScalarCurve&)>& change,
                   const std::string& label);
  bool commitLayers(std::vector<scene::Layer> before, int layer,
                    const std::vector<deformer::SceneInstanceIndex>* edited, const std::string& label);
  bool compileAll(std::string* error);
  bool resolveLayer(int layer, const std::vector<deformer::SceneInstanceIndex>* edited, std::string* error);
  bool validLayer(int layer) const;
  bool validInstance(int layer, deformer::SceneInstanceIndex instance) const;
  void avoidForeignFiles(scene::Scene& copy) const;
  /// The scene as it is now is the one on disk.
  void markSaved();

  Status& status_;
  Editor* editor_ = nullptr;
  scene::Scene scene_;
  std::unique_ptr<deformer::Rig> rig_;
  Revision rigRevision_ = 0;
  /// Identifies the layers' order and the channels as compiled: a fresh value
  /// at every structural edit, so undo knows when it must compile again.
  std::uint64_t structureId_ = 0, structureSerial_ = 0;
  UndoStack<EditState> undo_;
  std::optional<EditState> continuousBefore_;
  std::string continuousLabel_;
  bool modified_ = false;
  /// The undo history's id of the state on disk (UndoStack::currentId), so
  /// that undo or redo back to it is unmodified again; none while an edit
  /// outside the history (the viewport level, an untitled scene) is unsaved.
  std::optional<std::uint64_t> savedId_;
  bool untitled_ = false;
  bool autosaved_ = true;
  std::map<std::string, std::string> ownSculptFiles_;
};

}  // namespace squashpose::viewer
