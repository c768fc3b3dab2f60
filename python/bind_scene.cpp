// squashpose.Scene and its parts, and the scene files. Lists of structs
// (Scene.layers, Layer.instances, PoseSpace.features) are Python lists of
// copies: change an element, then assign the list back. Arrays (cage
// positions, instance shapes, per-vertex frames) are read-only copies, for the
// same reason: a view would dangle once the array it views is replaced. A
// Scene is checked as a loaded one is (scene/scene_validation.h) when it is
// compiled, saved or validate()d; its frame range at once.
#include <pybind11/stl.h>

#include "bindings.h"
#include "bind_arrays.h"
#include "bind_enums.h"
#include "scene/names.h"
#include "scene/scene_io.h"
#include "scene/scene_validation.h"
#include "scene/starter_scene.h"

namespace squashpose::python {

using namespace squashpose::scene;

namespace {

std::string maskText(const std::array<bool, 3>& mask) {
  std::string text;
  for (int axis = 0; axis < 3; ++axis)
    if (mask[axis]) text += static_cast<char>('x' + axis);
  return text;
}

std::array<bool, 3> parseMask(const std::string& text) {
  std::array<bool, 3> mask = {false, false, false};
  for (char c : text) {
    if (c < 'x' || c > 'z') throw InputError("mask: expected letters from \"xyz\", got \"" + text + "\"");
    mask[c - 'x'] = true;
  }
  if (text.empty()) throw InputError("mask: expected at least one of x, y, z");
  return mask;
}

/// A list property whose elements are copies. def_readwrite would hand out
/// references into the C++ vector, which dangle once the list is assigned
/// (`i = layer.instances[0]; layer.instances = []` freed `i`'s memory).
template <typename Class, typename Element>
void defListOfCopies(py::class_<Class>& cls, const char* name, std::vector<Element> Class::*member) {
  cls.def_property(
      name, [member](const Class& c) { return std::vector<Element>(c.*member); },
      [member](Class& c, std::vector<Element> value) { c.*member = std::move(value); },
      "list of copies: change an element, then assign the list back");
}

void bindEnums(py::module_& m) {
  bindNamedEnum(m, "Interpolation", kInterpolationNames);
  bindNamedEnum(m, "TrackerKind", kTrackerNames);
  bindNamedEnum(m, "FeatureKind", kFeatureKindNames);
  // An explicit normalisation is written as its array of scales, so the table has no name for it.
  bindNamedEnum(m, "Normalisation", kNormalisationNames).value("EXPLICIT", Normalisation::Explicit);
  bindNamedEnum(m, "Difference", kDifferenceNames);
  bindNamedEnum(m, "WeightMode", kWeightModeNames);
  bindNamedEnum(m, "CarrierKind", kCarrierNames);
  bindNamedEnum(m, "LatticeBasis", kLatticeBasisNames);
  bindNamedEnum(m, "InstanceKind", kInstanceShapeNames);
}

void bindPoseSpace(py::module_& m) {
  py::class_<Tracker>(
      m, "Tracker",
      "ORIGIN, VERTEX (one vertex), CENTROID (of vertices), 0-based, or JOINT (a glTF joint named by joint).")
      .def(py::init([](TrackerKind kind, std::vector<int> vertices) {
             return Tracker{kind, std::move(vertices)};
           }),
           py::arg("kind") = TrackerKind::Origin, py::arg("vertices") = std::vector<int>{})
      .def_readwrite("kind", &Tracker::kind)
      .def_readwrite("vertices", &Tracker::vertices)
      .def_readwrite("joint", &Tracker::joint);
  py::class_<Feature>(m, "Feature", "A pose feature; mask is a string of axes (\"y\", \"xz\").")
      .def(py::init([](FeatureKind kind, const std::string& mask, std::string channel) {
             return Feature{kind, parseMask(mask), std::move(channel)};
           }),
           py::arg("kind"), py::arg("mask") = "xyz", py::arg("channel") = "")
      .def_readwrite("kind", &Feature::kind)
      .def_property(
          "mask", [](const Feature& f) { return maskText(f.mask); },
          [](Feature& f, const std::string& text) { f.mask = parseMask(text); })
      .def_readwrite("channel", &Feature::channel);
  py::class_<PoseSpaceSpec> poseClass(m, "PoseSpace");
  poseClass
      .def(
          py::init([](Tracker tracker, std::vector<Feature> features, Normalisation normalisation,
                      std::vector<double> scales, VelocityDifference difference) {
            return PoseSpaceSpec{std::move(tracker), std::move(features), normalisation, std::move(scales), difference};
          }),
          py::arg("tracker") = Tracker{}, py::arg("features") = std::vector<Feature>{},
          py::arg("normalisation") = Normalisation::StdDev, py::arg("scales") = std::vector<double>{},
          py::arg("difference") = VelocityDifference::Central)
      .def_readwrite("difference", &PoseSpaceSpec::difference)
      .def_readwrite("tracker", &PoseSpaceSpec::tracker)
      .def_readwrite("normalisation", &PoseSpaceSpec::normalisation)
      .def_readwrite("scales", &PoseSpaceSpec::scales);
  defListOfCopies(poseClass, "features", &PoseSpaceSpec::features);
  py::class_<LatticeSpec>(m, "LatticeSpec")
      .def(py::init([](std::array<int, 3> points, double padding, LatticeBasis basis) {
             return LatticeSpec{points, padding, basis};
           }),
           py::arg("points") = std::array<int, 3>{4, 4, 4}, py::arg("padding") = 0.1,
           py::arg("basis") = LatticeBasis::Bernstein)
      .def_readwrite("points", &LatticeSpec::points)
      .def_readwrite("padding", &LatticeSpec::padding)
      .def_readwrite("basis", &LatticeSpec::basis);
}

void bindLayer(py::module_& m) {
  py::class_<PoseInstance>(m, "PoseInstance",
                           "`shape` is a read-only (dofs, 3) float64 copy (assign an array to change it): "
                           "sculpted positions for SCULPT, the delta for DELTA, empty for NULL.")
      .def(py::init([](std::string name, int frame, InstanceShape kind, const py::object& shape, bool enabled,
                       std::string sculptFile) {
             PoseInstance i{std::move(name), frame, enabled, kind, {}, std::move(sculptFile)};
             if (!shape.is_none()) i.shape = toPoints3d(shape, -1, "shape");
             return i;
           }),
           py::arg("name"), py::arg("frame"), py::arg("kind") = InstanceShape::Null, py::arg("shape") = py::none(),
           py::arg("enabled") = true, py::arg("sculpt_file") = "")
      .def_readwrite("name", &PoseInstance::name)
      .def_readwrite("frame", &PoseInstance::frame)
      .def_readwrite("enabled", &PoseInstance::enabled)
      .def_readwrite("kind", &PoseInstance::kind)
      .def_property(
          "shape", [](const PoseInstance& i) { return readOnlyCopy(i.shape); },
          [](PoseInstance& i, const py::handle& value) { i.shape = toPoints3d(value, -1, "shape"); },
          "read-only copy; assign to change")
      .def_readwrite("sculpt_file", &PoseInstance::sculptFile);
  py::class_<Layer> layerClass(m, "Layer");
  layerClass
      .def(py::init([](std::string name, PoseSpaceSpec pose, std::vector<PoseInstance> instances,
                       std::optional<double> sigma, double lambda, CarrierKind carrier, LatticeSpec lattice,
                       bool enabled, WeightMode weights) {
             Layer layer;
             layer.name = std::move(name);
             layer.enabled = enabled;
             layer.poseSpace = std::move(pose);
             layer.sigma = sigma;
             layer.lambda = lambda;
             layer.weights = weights;
             layer.carrier = carrier;
             layer.lattice = lattice;
             layer.instances = std::move(instances);
             return layer;
           }),
           py::arg("name"), py::arg("pose_space") = PoseSpaceSpec{}, py::arg("instances") = std::vector<PoseInstance>{},
           py::arg("sigma") = py::none(), py::arg("lambda_") = 0.0, py::arg("carrier") = CarrierKind::Cage,
           py::arg("lattice") = LatticeSpec{}, py::arg("enabled") = true, py::arg("weights") = WeightMode::Exact)
      .def_readwrite("name", &Layer::name)
      .def_readwrite("enabled", &Layer::enabled)
      .def_readwrite("pose_space", &Layer::poseSpace)
      .def_readwrite("sigma", &Layer::sigma, "None = the suggestion")
      .def_readwrite("lambda_", &Layer::lambda)
      .def_readwrite("weights", &Layer::weights, "what is done with α after the solve")
      .def_readwrite("carrier", &Layer::carrier)
      .def_readwrite("lattice", &Layer::lattice);
  defListOfCopies(layerClass, "instances", &Layer::instances);
}

void setTransformKeys(Scene& s, const std::vector<double>& frames, const py::object& translations,
                      const py::object& quaternions, const py::object& eulerDegrees, const py::object& scales,
                      Interpolation interpolation) {
  const py::ssize_t n = static_cast<py::ssize_t>(frames.size());
  TransformTrack track;
  track.interpolation = interpolation;
  track.keys.resize(frames.size());
  for (py::ssize_t k = 0; k < n; ++k) track.keys[k].frame = frames[k];
  if (!translations.is_none()) {
    const auto t = rows3<double>(translations, n, "translations");
    for (py::ssize_t k = 0; k < n; ++k) track.keys[k].translation = {t.at(k, 0), t.at(k, 1), t.at(k, 2)};
  }
  if (!scales.is_none()) {
    const auto a = rows3<double>(scales, n, "scales");
    for (py::ssize_t k = 0; k < n; ++k) track.keys[k].scale = {a.at(k, 0), a.at(k, 1), a.at(k, 2)};
  }
  if (!eulerDegrees.is_none()) {
    const auto a = rows3<double>(eulerDegrees, n, "euler_degrees");
    for (py::ssize_t k = 0; k < n; ++k)
      track.keys[k].rotation.eulerXyzDegrees = Eigen::Vector3d(a.at(k, 0), a.at(k, 1), a.at(k, 2));
  }
  if (!quaternions.is_none()) {
    auto q = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(quaternions);
    if (!q || q.ndim() != 2 || q.shape(0) != n || q.shape(1) != 4)
      throw InputError("quaternions: expected shape (" + std::to_string(n) + ", 4) as w, x, y, z");
    for (py::ssize_t k = 0; k < n; ++k)
      track.keys[k].rotation.quaternion = Eigen::Quaterniond(q.at(k, 0), q.at(k, 1), q.at(k, 2), q.at(k, 3));
  }
  s.animation.transform = std::move(track);
}

py::dict transformKeys(const Scene& s) {
  const auto& keys = s.animation.transform.keys;
  const py::ssize_t n = static_cast<py::ssize_t>(keys.size());
  py::array_t<double> frames(n), t({n, py::ssize_t{3}}), sc({n, py::ssize_t{3}});
  py::array_t<double> q({n, py::ssize_t{4}});
  auto f = frames.mutable_unchecked<1>();
  auto tt = t.mutable_unchecked<2>(), ss = sc.mutable_unchecked<2>(), qq = q.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < n; ++k) {
    f(k) = keys[k].frame;
    for (int a = 0; a < 3; ++a) tt(k, a) = keys[k].translation[a], ss(k, a) = keys[k].scale[a];
    Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
    if (keys[k].rotation.quaternion)
      r = *keys[k].rotation.quaternion;
    else if (keys[k].rotation.eulerXyzDegrees) {
      const Eigen::Vector3d e = *keys[k].rotation.eulerXyzDegrees * (EIGEN_PI / 180.0);
      r = Eigen::AngleAxisd(e.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(e.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(e.x(), Eigen::Vector3d::UnitX());
    }
    qq(k, 0) = r.w(), qq(k, 1) = r.x(), qq(k, 2) = r.y(), qq(k, 3) = r.z();
  }
  py::dict out;
  out["frames"] = frames, out["translations"] = t, out["quaternions"] = q, out["scales"] = sc;
  out["interpolation"] = s.animation.transform.interpolation;
  return out;
}

void setPerVertex(Scene& s, int firstFrame, const py::handle& positions, const std::string& pattern) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(positions);
  const py::ssize_t v = s.cage.vertexCount();
  if (!a || a.ndim() != 3 || a.shape(2) != 3 || a.shape(1) != v)
    throw InputError("positions: expected shape (frames, " + std::to_string(v) + ", 3), got " +
                     (a ? describeArray(a) : std::string("no array")));
  PerVertexAnimation anim;
  anim.pattern = pattern;
  anim.firstFrame = firstFrame;
  anim.positions.resize(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t f = 0; f < a.shape(0); ++f) anim.positions[f] = Eigen::Map<const Points3d>(a.data(f, 0, 0), v, 3);
  s.animation.perVertex = std::move(anim);
}

py::array perVertexPositions(const Scene& s, int frame) {
  const PerVertexAnimation& pv = s.animation.perVertex;
  const long long i = static_cast<long long>(frame) - pv.firstFrame;
  if (i < 0 || i >= static_cast<long long>(pv.positions.size()))
    throw InputError("frame " + std::to_string(frame) + " has no per-vertex positions" +
                     (pv.empty()
                          ? std::string(" (the scene has none)")
                          : " (they cover frames " + std::to_string(pv.firstFrame) + ".." +
                                std::to_string(pv.firstFrame + static_cast<long long>(pv.positions.size()) - 1) + ")"));
  return readOnlyCopy(pv.positions[static_cast<std::size_t>(i)]);
}

void setChannel(Scene& s, const std::string& name, const std::vector<double>& frames, const std::vector<double>& values,
                Interpolation interpolation) {
  if (frames.size() != values.size())
    throw InputError("channel " + name + ": " + std::to_string(frames.size()) + " frames but " +
                     std::to_string(values.size()) + " values");
  ScalarCurve curve;
  curve.interpolation = interpolation;
  for (std::size_t k = 0; k < frames.size(); ++k) curve.keys.push_back({frames[k], values[k], {}, {}});
  s.animation.channels[name] = std::move(curve);
}

py::tuple channel(const Scene& s, const std::string& name) {
  const auto it = s.animation.channels.find(name);
  if (it == s.animation.channels.end()) throw py::key_error(name);
  std::vector<double> frames, values;
  for (const ScalarKey& k : it->second.keys) frames.push_back(k.frame), values.push_back(k.value);
  return py::make_tuple(frames, values, it->second.interpolation);
}

/// A shot's frames, refused at once when no shot may have them (the loader's limit).
FrameRange shotFrames(std::pair<int, int> frames) {
  if (const auto problem = frameRangeProblem(frames.first, frames.second)) throw InputError("frames: " + *problem);
  return {frames.first, frames.second};
}

Scene makeScene(cage::Cage cage, double fps, std::pair<int, int> frames) {
  shotFrames(frames);
  Scene s;
  s.cage = std::move(cage);
  s.animation.fps = fps;
  s.animation.range = {frames.first, frames.second};
  return s;
}

void bindSceneClass(py::module_& m) {
  py::class_<Scene> sceneClass(m, "Scene",
                               "A shot's authoring data. Lists of layers/instances/features and arrays are copies.");
  defListOfCopies(sceneClass, "layers", &Scene::layers);
  sceneClass
      .def(py::init(&makeScene), py::arg("cage"), py::arg("fps") = 24.0, py::arg("frames") = std::pair<int, int>{1, 1})
      .def_readwrite("path", &Scene::path)
      .def_readwrite("cage_path", &Scene::cagePath, "where save_scene writes the cage (relative to the scene)")
      .def_readwrite("cage", &Scene::cage, "the scene's own Cage (not a copy; it keeps the scene alive)")
      .def_readwrite("scheme_override", &Scene::schemeOverride)
      .def_property(
          "fps", [](const Scene& s) { return s.animation.fps; }, [](Scene& s, double f) { s.animation.fps = f; })
      .def_property(
          "frames", [](const Scene& s) { return std::make_pair(s.animation.range.first, s.animation.range.last); },
          [](Scene& s, std::pair<int, int> r) { s.animation.range = shotFrames(r); },
          "(first, last), inclusive; at most 1,000,000 frames")
      .def("set_transform_keys", &setTransformKeys, py::arg("frames"), py::arg("translations") = py::none(),
           py::arg("quaternions") = py::none(), py::arg("euler_degrees") = py::none(), py::arg("scales") = py::none(),
           py::arg("interpolation") = Interpolation::Linear,
           "Replaces the object transform track: K frames, (K, 3) translations, (K, 4) quaternions "
           "(w, x, y, z) or (K, 3) Euler XYZ degrees, (K, 3) scales. Copies.")
      .def("transform_keys", &transformKeys, "The track as arrays (rotations as quaternions). Copies.")
      .def("set_per_vertex", &setPerVertex, py::arg("first_frame"), py::arg("positions"), py::arg("pattern") = "",
           "Per-frame object-local cages, (frames, V, 3); `pattern` names the files save_scene "
           "writes (e.g. \"frames/shot_%04d.obj\"). Copies.")
      .def_property_readonly("per_vertex_first_frame", [](const Scene& s) { return s.animation.perVertex.firstFrame; })
      .def_property_readonly("per_vertex_frame_count",
                             [](const Scene& s) { return s.animation.perVertex.positions.size(); })
      .def("per_vertex_positions", &perVertexPositions, py::arg("frame"), "(V, 3) read-only copy.")
      .def("set_channel", &setChannel, py::arg("name"), py::arg("frames"), py::arg("values"),
           py::arg("interpolation") = Interpolation::Linear)
      .def("channel", &channel, py::arg("name"), "(frames, values, interpolation)")
      .def_property_readonly("channel_names",
                             [](const Scene& s) {
                               std::vector<std::string> names;
                               for (const auto& [name, curve] : s.animation.channels) names.push_back(name);
                               return names;
                             })
      .def_property(
          "output_level", [](const Scene& s) { return s.output.level; }, [](Scene& s, int l) { s.output.level = l; })
      .def_property(
          "output_limit", [](const Scene& s) { return s.output.limit; }, [](Scene& s, bool l) { s.output.limit = l; })
      .def_property(
          "output_formats", [](const Scene& s) { return s.output.formats; },
          [](Scene& s, std::vector<std::string> f) { s.output.formats = std::move(f); })
      .def_property(
          "output_name", [](const Scene& s) { return s.output.name; },
          [](Scene& s, std::string n) { s.output.name = std::move(n); })
      .def(
          "to_json",
          [](const Scene& s) {
            validateScene(s);  // no text the loader would refuse
            return sceneToJson(s);
          },
          "The scene file's text (sculpts referenced by file name); InputError for a scene the loader would "
          "refuse.")
      .def(
          "validate", [](const Scene& s) { validateScene(s); },
          "Raises InputError for what the scene loader would refuse, one line per problem naming its JSON "
          "path (as Rig() and save_scene do).");
}

}  // namespace

void bindScene(py::module_& m) {
  bindEnums(m);
  bindPoseSpace(m);
  bindLayer(m);
  bindSceneClass(m);
  m.def("new_layer", &scene::makeStarterLayer, py::arg("name"),
        "A layer with what every new layer starts with (the bouncing-ball pose space, "
        "normalised weights, no instances), as `squashpose init` and the viewer make it.");
  m.def("load_scene", &loadScene, py::arg("path"), "Reads a scene file and what it refers to.");
  m.def("parse_scene", &parseScene, py::arg("text"), py::arg("path"),
        "A scene from JSON text; `path` names it in messages and is the base of its relative paths.");
  m.def("save_scene", &saveScene, py::arg("scene"), py::arg("path"),
        "Writes the scene file and its changed sculpt files atomically (not the cage or per-vertex frames: "
        "save_obj those). Raises InputError, writing nothing, for a scene the loader would refuse.");
  m.def(
      "default_sculpt_file",
      [](const Scene& scene, int layer, int instance) {
        if (layer < 0 || layer >= static_cast<int>(scene.layers.size()))
          throw py::index_error("layer " + std::to_string(layer) + " out of range (the scene has " +
                                std::to_string(scene.layers.size()) + ")");
        const auto count = scene.layers[static_cast<std::size_t>(layer)].instances.size();
        if (instance < 0 || instance >= static_cast<int>(count))
          throw py::index_error("instance " + std::to_string(instance) + " out of range (layer " +
                                std::to_string(layer) + " has " + std::to_string(count) + ")");
        return defaultSculptFile(scene, layer, instance);
      },
      py::arg("scene"), py::arg("layer"), py::arg("instance"));
}

}  // namespace squashpose::python
