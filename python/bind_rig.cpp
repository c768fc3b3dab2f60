// squashpose.Rig: a Scene compiled once, evaluated per frame. The Python Rig
// owns one Workspace, so its per-frame calls run one at a time (under the GIL)
// and allocate nothing when given output arrays.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.h"
#include "bind_arrays.h"
#include "bake/bake.h"
#include "base/memory_limit.h"
#include "deformer/diagnostics.h"
#include "deformer/rig.h"
#include "deformer/shot_samples.h"
#include "scene/frame_range.h"
#include "scene/scene_validation.h"

namespace squashpose::python {

using deformer::Rig;

namespace {

/// The Rig and the scratch its per-frame calls use.
struct PyRig {
  Rig rig;
  std::unique_ptr<Rig::Workspace> workspace;
  explicit PyRig(Rig&& r) : rig(std::move(r)), workspace(rig.makeWorkspace()) {}

  void checkLayer(int layer) const {
    if (layer < 0 || layer >= rig.layerCount())
      throw py::index_error("layer " + std::to_string(layer) + " out of range (the rig has " +
                            std::to_string(rig.layerCount()) + ")");
  }
  // A frame is a value, not an index: one outside the shot is bad input.
  void checkFrame(int frame) const {
    const scene::FrameRange r = rig.frames();
    if (frame < r.first || frame > r.last)
      throw InputError("frame " + std::to_string(frame) + ": outside the shot's frames " + scene::frameRangeText(r));
  }
  void checkInstance(int layer, int i) const {
    checkLayer(layer);
    if (i < 0 || i >= rig.instanceCount(layer))
      throw py::index_error("instance " + std::to_string(i) + " out of range (layer " + std::to_string(layer) +
                            " has " + std::to_string(rig.instanceCount(layer)) + " enabled)");
  }
  const subdiv::Refiner& refiner() const {
    if (!rig.hasRefiner()) throw InputError("the rig was compiled without a refiner (build_refiner=False)");
    return rig.refiner();
  }
};

std::unique_ptr<PyRig> compile(const scene::Scene& scene, bool buildRefiner, std::optional<int> level,
                               std::optional<bool> limit, bool triangulate) {
  deformer::RigOptions options;
  options.buildRefiner = buildRefiner;
  options.level = level;
  options.limit = limit;
  options.triangulate = triangulate;
  scene::validateScene(scene);  // before the estimate, which trusts the frame range
  // The estimate `squashpose inspect` prints and `bake` refuses by, before anything is allocated.
  bake::BakeOptions bakeOptions;
  bakeOptions.level = level;
  bakeOptions.limit = limit;
  if (!buildRefiner) bakeOptions.formats = std::vector<std::string>{};  // no surface: the per-frame data only
  checkMemoryEstimate("compiling " + std::to_string(scene.animation.range.count()) + " frames of " +
                          std::to_string(scene.layers.size()) + " layers" +
                          (buildRefiner ? " at level " + std::to_string(level.value_or(scene.output.level)) : ""),
                      bake::estimateBakeMemory(scene, bakeOptions));
  return std::make_unique<PyRig>(Rig::compile(scene, options));
}

py::array evaluateCage(PyRig& r, int frame, std::optional<py::array> out) {
  r.checkFrame(frame);
  py::array result = out ? *out : newRows3<double>(r.rig.cageVertexCount());
  auto map = outputRows3<double>(result, r.rig.cageVertexCount(), "out");
  r.rig.evaluateCage(frame, *r.workspace, map);
  return result;
}

py::tuple evaluate(PyRig& r, int frame, std::optional<py::array> positions, std::optional<py::array> normals) {
  r.checkFrame(frame);
  const py::ssize_t rows = r.refiner().outputVertexCount();
  py::array p = positions ? *positions : newRows3<float>(rows);
  py::array n = normals ? *normals : newRows3<float>(rows);
  auto pm = outputRows3<float>(p, rows, "positions");
  auto nm = outputRows3<float>(n, rows, "normals");
  r.rig.evaluate(frame, *r.workspace, pm, nm);
  return py::make_tuple(p, n);
}

py::array alphas(const PyRig& r, int layer, int frame) {
  r.checkLayer(layer);
  r.checkFrame(frame);
  Eigen::VectorXd a(r.rig.instanceCount(layer));
  r.rig.alphas(layer, frame, a);
  return adoptVector(std::move(a));
}

/// Frame spans as dicts: first, last, peak_frame, peak_weight (and instance, for overshoots).
py::list spanList(const std::vector<deformer::FrameSpan>& spans) {
  py::list out;
  for (const deformer::FrameSpan& s : spans) {
    py::dict item;
    item["first"] = s.first;
    item["last"] = s.last;
    item["peak_frame"] = s.peakFrame;
    item["peak_weight"] = s.peakWeight;
    if (!s.instance.empty()) item["instance"] = s.instance;
    out.append(item);
  }
  return out;
}

py::dict diagnostics(const PyRig& r, int layer) {
  r.checkLayer(layer);
  const deformer::LayerDiagnostics& d = r.rig.diagnostics(layer);
  py::dict out;
  out["sigma"] = d.sigma;
  out["suggested_sigma"] = d.suggestedSigma;
  out["condition_estimate"] = d.conditionEstimate;
  out["pose_distances"] = adoptMatrix(Eigen::MatrixXd(d.poseDistances));
  out["warnings"] = d.warnings;
  out["weight_range"] = py::make_tuple(d.weightMin, d.weightMax);
  out["exact_weight_range"] = py::make_tuple(d.exactWeightMin, d.exactWeightMax);
  out["overshoots"] = spanList(d.overshoots);
  out["overshoot_warning"] = deformer::overshootWarning(d, r.rig.weightMode(layer));
  py::list recurrences;
  for (const deformer::Recurrence& rec : d.recurrences) {
    py::dict item;
    item["instance"] = rec.sceneIndex;
    item["name"] = rec.name;
    item["frame"] = rec.frame;
    item["spans"] = spanList(rec.spans);
    recurrences.append(item);
  }
  out["recurrences"] = recurrences;
  return out;
}

// The scene argument is kept for callers written before the Rig held everything sampling needs.
py::list sample(const PyRig& r, [[maybe_unused]] const scene::Scene& scene, std::optional<std::pair<int, int>> frames) {
  const scene::FrameRange range = frames ? scene::FrameRange{frames->first, frames->second} : r.rig.frames();
  scene::requireFramesInShot(range, r.rig.frames());
  deformer::ShotSamples shot = deformer::sampleShot(r.rig, range);
  py::list layers;
  for (deformer::LayerSamples& l : shot.layers) {
    py::dict d;
    d["name"] = l.name;
    d["dimension_names"] = l.dimensionNames;
    d["instance_names"] = l.instanceNames;
    d["instance_frames"] = l.instanceFrames;
    d["raw"] = adoptMatrix(std::move(l.raw));
    d["normalised"] = adoptMatrix(std::move(l.normalised));
    d["alphas"] = adoptMatrix(std::move(l.alphas));
    layers.append(d);
  }
  return layers;
}

}  // namespace

void bindRig(py::module_& m) {
  py::class_<PyRig>(m, "Rig",
                    "A scene compiled for evaluation. Raises InputError for what compile refuses "
                    "(coincident instance poses, bad σ or λ, a sculpt of the wrong size).")
      .def(py::init(&compile), py::arg("scene"), py::arg("build_refiner") = true, py::arg("level") = py::none(),
           py::arg("limit") = py::none(), py::arg("triangulate") = false)
      .def(
          "recompile_layer",
          [](PyRig& r, const scene::Scene& scene, int layer, std::optional<std::vector<int>> edited) {
            r.checkLayer(layer);
            if (!edited) return r.rig.recompileLayer(scene, layer);
            // Python speaks plain ints: these are places in the scene layer's instances.
            std::vector<deformer::SceneInstanceIndex> indices;
            for (const int i : *edited) indices.emplace_back(i);
            r.rig.recompileLayer(scene, layer, indices);
          },
          py::arg("scene"), py::arg("layer"), py::arg("edited_instances") = py::none(),
          "Redoes one layer after an edit; on an error the rig is unchanged.")
      .def_property_readonly("frames",
                             [](const PyRig& r) { return std::make_pair(r.rig.frames().first, r.rig.frames().last); })
      .def_property_readonly("fps", [](const PyRig& r) { return r.rig.fps(); })
      .def_property_readonly("cage_vertex_count", [](const PyRig& r) { return r.rig.cageVertexCount(); })
      .def_property_readonly("layer_count", [](const PyRig& r) { return r.rig.layerCount(); })
      .def(
          "instance_names",
          [](const PyRig& r, int layer) {
            r.checkLayer(layer);
            std::vector<std::string> names;
            for (const deformer::EnabledInstanceIndex i : r.rig.enabledInstances(layer))
              names.push_back(r.rig.instanceName(layer, i));
            return names;
          },
          py::arg("layer"), "Enabled instances, in the order of α.")
      .def(
          "instance_frames",
          [](const PyRig& r, int layer) {
            r.checkLayer(layer);
            std::vector<int> frames;
            for (const deformer::EnabledInstanceIndex i : r.rig.enabledInstances(layer))
              frames.push_back(r.rig.instanceFrame(layer, i));
            return frames;
          },
          py::arg("layer"))
      .def(
          "instance_scene_indices",
          [](const PyRig& r, int layer) {
            r.checkLayer(layer);
            std::vector<int> indices;
            for (const deformer::EnabledInstanceIndex i : r.rig.enabledInstances(layer))
              indices.push_back(r.rig.instanceSceneIndex(layer, i).value());
            return indices;
          },
          py::arg("layer"), "Index of each α's instance in the scene layer's instances.")
      .def(
          "pose_dimension_names",
          [](const PyRig& r, int layer) {
            r.checkLayer(layer);
            return r.rig.poseSpace(layer).dimensionNames;
          },
          py::arg("layer"))
      .def(
          "pose_scales",
          [](const PyRig& r, int layer) {
            r.checkLayer(layer);
            return adoptVector(Eigen::VectorXd(r.rig.poseSpace(layer).scales));
          },
          py::arg("layer"))
      .def("diagnostics", &diagnostics, py::arg("layer"),
           "dict: sigma, suggested_sigma, condition_estimate, pose_distances (N, N), warnings, "
           "weight_range and exact_weight_range (min, max) over the shot, overshoots (frame spans "
           "where exact weights leave [0, 1]) and overshoot_warning, recurrences (per sculpted "
           "instance, the frame spans away from its own frame where it acts with weight >= 0.5)")
      .def(
          "raw_pose",
          [](const PyRig& r, int layer, int frame) {
            r.checkLayer(layer), r.checkFrame(frame);
            return adoptVector(r.rig.rawPose(layer, frame));
          },
          py::arg("layer"), py::arg("frame"), "Scene units per second.")
      .def(
          "normalised_pose",
          [](const PyRig& r, int layer, int frame) {
            r.checkLayer(layer), r.checkFrame(frame);
            return adoptVector(r.rig.normalisedPose(layer, frame));
          },
          py::arg("layer"), py::arg("frame"))
      .def("alphas", &alphas, py::arg("layer"), py::arg("frame"), "α of the enabled instances at frame.")
      .def("sample", &sample, py::arg("scene"), py::arg("frames") = py::none(),
           "Per layer a dict of (frames, dims) raw and normalised poses and (frames, instances) α.")
      .def(
          "object_transform",
          [](const PyRig& r, int frame) {
            r.checkFrame(frame);
            return Eigen::Matrix4d(r.rig.objectTransform(frame).matrix());
          },
          py::arg("frame"), "M(frame), 4 by 4.")
      .def(
          "base_cage",
          [](py::object self, int frame) {
            const PyRig& r = self.cast<const PyRig&>();
            r.checkFrame(frame);
            const cage::Points3d& base = r.rig.baseCage(frame);
            return viewRows3(base.data(), base.rows(), self);  // a Rig's base cages never change
          },
          py::arg("frame"), "Object-local base cage, (V, 3) read-only view (no copy).")
      .def(
          "instance_cage_delta",
          [](const PyRig& r, int layer, int i) {
            r.checkInstance(layer, i);
            return readOnlyCopy(
                r.rig.instanceCageDelta(layer, deformer::EnabledInstanceIndex(i)));  // recompile_layer replaces it
          },
          py::arg("layer"), py::arg("instance"), "Object-local delta on the cage, (V, 3) read-only copy.")
      .def("evaluate_cage", &evaluateCage, py::arg("frame"), py::arg("out") = py::none(),
           "World-space deformed cage (V, 3) float64, written into `out` when given (no allocation).")
      .def("evaluate", &evaluate, py::arg("frame"), py::arg("positions") = py::none(), py::arg("normals") = py::none(),
           "Refined or limit positions and normals, each (output_vertex_count, 3) float32, "
           "written into the given arrays when given.")
      .def_property_readonly("has_refiner", [](const PyRig& r) { return r.rig.hasRefiner(); })
      .def_property_readonly("output_vertex_count", [](const PyRig& r) { return r.refiner().outputVertexCount(); })
      .def_property_readonly("output_vertices_per_face",
                             [](const PyRig& r) { return r.refiner().outputVerticesPerFace(); })
      .def_property_readonly(
          "output_face_indices",
          [](const PyRig& r) {
            const std::vector<int>& f = r.refiner().outputFaceIndices();
            const py::ssize_t k = r.refiner().outputVerticesPerFace();
            py::array_t<int> a({static_cast<py::ssize_t>(f.size()) / k, k});
            std::copy(f.begin(), f.end(), a.mutable_data());
            return a;
          },
          "(faces, vertices per face) int32, a copy");
}

}  // namespace squashpose::python
