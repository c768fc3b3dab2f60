#pragma once
// Scene: the editable authoring data of one shot — cage, animation, layers of
// pose instances. It is plain data: nothing here is evaluated per frame. A Scene
// is compiled into an immutable Rig (rig.h), which is what the per-frame loop
// reads. Field defaults here are the scene file's defaults (docs/scene-format.md).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cage/cage.h"
#include "cage/gltf.h"

namespace squashpose::scene {

using cage::Points3d;

// ---------------------------------------------------------------- animation

enum class Interpolation {
  Step,        ///< hold the previous key
  Linear,      ///< straight lines between keys
  CatmullRom,  ///< smooth through the keys (uniform Catmull-Rom on frame-spaced keys)
  Bezier,      ///< cubic Bézier with per-key tangents (auto-smooth when not given); curves only
  Monotone,    ///< smooth through the keys, never overshooting them (Fritsch-Butland slopes)
};

/// What a scene built in code (a new scene) interpolates with. A scene file
/// that does not say keeps meaning CatmullRom (kFileDefaultInterpolation).
inline constexpr Interpolation kNewSceneInterpolation = Interpolation::Monotone;
inline constexpr Interpolation kFileDefaultInterpolation = Interpolation::CatmullRom;

/// One key of a scalar curve. Tangents are slopes (value per frame) for Bezier.
struct ScalarKey {
  double frame = 0.0;
  double value = 0.0;
  std::optional<double> inSlope;   ///< Bezier only; absent = auto (Catmull-Rom slope)
  std::optional<double> outSlope;  ///< Bezier only; absent = auto
};

struct ScalarCurve {
  std::vector<ScalarKey> keys;  ///< sorted by frame, frames distinct
  Interpolation interpolation = kNewSceneInterpolation;
};

/// Rotation as authored: Euler XYZ in degrees, or a quaternion (w, x, y, z).
/// Both are kept as given so a saved scene says what the loaded one said.
struct Rotation {
  std::optional<Eigen::Vector3d> eulerXyzDegrees;
  std::optional<Eigen::Quaterniond> quaternion;
};

struct TransformKey {
  double frame = 0.0;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< scene units (metres)
  Rotation rotation;                                      ///< absent = identity
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

/// Object transform over time: M(t) = T · R · S. No keys = identity.
struct TransformTrack {
  std::vector<TransformKey> keys;                        ///< sorted by frame
  Interpolation interpolation = kNewSceneInterpolation;  ///< translation, scale, Euler angles; not Bezier
};

/// One cage position set per frame (skinning, simulation, motion capture),
/// object-local, same topology as the cage.
struct PerVertexAnimation {
  std::string pattern;              ///< as written in the scene, e.g. "walk/walk_%04d.obj"; empty = none
  int firstFrame = 1;               ///< frame of positions[0]
  std::vector<Points3d> positions;  ///< loaded frames, each #V by 3
  bool empty() const { return positions.empty(); }
};

/// A character's clip from the glTF file the scene's cage is: the skinned,
/// node-animated and morphed mesh per frame is the object-local base cage of
/// that frame (docs/design.md §3.1). Frame f samples the clip at
/// (f − first frame of the shot) / fps seconds.
struct GltfSource {
  std::string mesh;  ///< the scene's "mesh": a mesh name (or index); "" = the first skinned mesh
  std::string clip;  ///< animation "clip": a clip name (or index when unnamed); "" = the rest pose
  /// The clip the layers' pose-space scales are measured on ("scalesClip"); ""
  /// = `clip`. Set when instances sculpted on one clip are seen on another.
  std::string scalesClip;
  std::shared_ptr<const cage::GltfCharacter> character;  ///< loaded with the cage; null: not a glTF cage
  bool empty() const { return character == nullptr; }
};

struct FrameRange {
  int first = 1;  ///< inclusive
  int last = 1;   ///< inclusive
  int count() const { return last - first + 1; }
  bool operator==(const FrameRange&) const = default;
};

/// The most frames one shot may span (11.5 hours at 24 fps): every frame is
/// sampled and kept for the pose features, so the count bounds the memory a
/// shot costs before anything is allocated (docs/limits.md).
inline constexpr int kMaxShotFrames = 1000000;

struct Animation {
  double fps = 24.0;                            ///< frames per second; Δt = 1/fps
  FrameRange range;                             ///< the shot's frames
  TransformTrack transform;                     ///< object transform (may be empty)
  PerVertexAnimation perVertex;                 ///< may be empty
  GltfSource gltf;                              ///< empty unless the cage is a glTF file
  std::map<std::string, ScalarCurve> channels;  ///< custom scalar channels ("exhale")
};

// --------------------------------------------------------------- pose space

enum class TrackerKind {
  Origin,    ///< the object's origin, M(t)·0
  Vertex,    ///< one cage vertex, in world space
  Centroid,  ///< the centroid of a vertex set, in world space
  Joint,     ///< a glTF joint's world position (its node's origin), M(t) applied
};

struct Tracker {
  TrackerKind kind = TrackerKind::Origin;
  std::vector<int> vertices;  ///< Vertex: exactly one; Centroid: one or more
  std::string joint;          ///< Joint: the joint node's name

  // A constructor, so that {kind, vertices} still reads as it did before the joint.
  Tracker() = default;
  Tracker(TrackerKind k, std::vector<int> v = {}, std::string j = {})
      : kind(k), vertices(std::move(v)), joint(std::move(j)) {}
};

enum class FeatureKind { Position, Velocity, Acceleration, Speed, Direction, Channel };

/// One pose feature. Which kinds take a mask, and how many dimensions each
/// contributes, is kFeatureKindNames in scene/names.h.
struct Feature {
  FeatureKind kind = FeatureKind::Position;
  std::array<bool, 3> mask = {true, true, true};  ///< X/Y/Z; features that take one (names.h)
  std::string channel;                            ///< Channel only: name in Animation::channels
};

enum class Normalisation {
  StdDev,     ///< divide each dimension by its standard deviation over the shot (file default)
  None,       ///< raw units
  Explicit,   ///< divide by PoseSpaceSpec::scales
  Instances,  ///< divide by the dimension's standard deviation over the instance poses (new layers)
};

/// How the tracker's velocity is taken at a frame (docs/design.md §3.2). The
/// acceleration is always the central second difference, the change of velocity
/// across the frame: a contact's impulse lands on the contact frame.
enum class VelocityDifference {
  Central,   ///< (x[t+1] - x[t-1]) / 2Δt: smooth, but averages a bounce's arrival and departure (file default)
  Backward,  ///< (x[t] - x[t-1]) / Δt: the motion arriving at the frame
  Forward,   ///< (x[t+1] - x[t]) / Δt: the motion leaving the frame
};

struct PoseSpaceSpec {
  Tracker tracker;
  std::vector<Feature> features;  ///< at least one
  Normalisation normalisation = Normalisation::StdDev;
  std::vector<double> scales;  ///< Explicit only: one per pose dimension, > 0
  VelocityDifference difference = VelocityDifference::Central;
};

// ------------------------------------------------------------------ carriers

enum class CarrierKind {
  Cage,     ///< degrees of freedom are the cage vertices
  Lattice,  ///< degrees of freedom are FFD lattice points
};

enum class LatticeBasis {
  Bernstein,  ///< Sederberg–Parry trivariate Bernstein (default); reproduces affine maps
  BSpline,    ///< uniform cubic B-spline (local control); needs >= 4 points per axis
};

struct LatticeSpec {
  std::array<int, 3> points = {4, 4, 4};  ///< lattice points per axis, each >= 2
  double padding = 0.1;                   ///< added on every side, as a fraction of the rest bbox's largest extent
  LatticeBasis basis = LatticeBasis::Bernstein;
};

// ------------------------------------------------------------ pose instances

enum class InstanceShape {
  Null,    ///< delta 0: pins the deformation to zero at this pose
  Sculpt,  ///< `shape` holds the sculpted carrier positions (object-local) at `frame`
  Delta,   ///< `shape` holds the delta itself (carrier dofs by 3)
};

struct PoseInstance {
  std::string name;
  int frame = 1;
  bool enabled = true;
  InstanceShape kind = InstanceShape::Null;
  Points3d shape;          ///< carrier dofs by 3 for Sculpt and Delta; empty for Null
  std::string sculptFile;  ///< where `shape` came from / is saved ("" = inline)
};

// ------------------------------------------------------------- weight modes

/// What the layer does with the instance weights α after the solve
/// (docs/scene-format.md, `weights`). The mode is applied where the Rig computes α, so every
/// consumer (viewer, CSV, plot, GLB, Python) sees the same weights.
enum class WeightMode {
  Exact,       ///< α as solved: the paper's interpolation; may leave [0, 1] (default)
  Clamped,     ///< each α limited to [0, 1]: nothing beyond what was sculpted, no inverse shapes
  Normalised,  ///< negatives cut to 0, then divided by max(1, Σα): a convex blend at most
};

struct Layer {
  std::string name;
  bool enabled = true;
  PoseSpaceSpec poseSpace;
  std::optional<double> sigma;             ///< Gaussian width in normalised pose units; absent = suggested
  double lambda = 0.0;                     ///< regularisation, >= 0; 0 = exact interpolation (the paper)
  WeightMode weights = WeightMode::Exact;  ///< what is done with α after the solve
  CarrierKind carrier = CarrierKind::Cage;
  LatticeSpec lattice;  ///< Lattice carrier only
  std::vector<PoseInstance> instances;
};

// ------------------------------------------------------------------- output

struct OutputSettings {
  int level = 2;  ///< refinement level 0..6
  /// The viewer's display level 0..6, as Blender's "Levels Viewport" beside
  /// its render level; absent: `level`. Bakes never read it.
  std::optional<int> viewportLevel;
  bool limit = true;                                         ///< limit surface (true) or level-L vertices
  std::vector<std::string> formats = {"glb", "csv", "png"};  ///< of glb, obj, csv, png
  std::string name;                                          ///< base name of output files; "" = scene file's stem
};

struct Scene {
  std::string path;      ///< the scene file (paths inside are relative to it); "" if unsaved
  std::string cagePath;  ///< as written in the scene
  cage::Cage cage;       ///< loaded from cagePath (scheme override applied)
  std::optional<cage::Scheme> schemeOverride;
  Animation animation;
  std::vector<Layer> layers;
  OutputSettings output;
};

}  // namespace squashpose::scene
