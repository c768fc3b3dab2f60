// A layer's "instances[]": name, frame, enabled and one shape (null, sculpt
// file or inline deltas), checked against the carrier's point count.
#include <algorithm>
#include <cstdint>

#include "base/error.h"
#include "base/file_io.h"
#include "cage/cage_io.h"
#include "scene/point_file.h"
#include "scene/scene_keys.h"
#include "scene/scene_reader.h"
#include "scene/scene_validation.h"

namespace squashpose::scene {

namespace {

// The most a sculpt of `dofs` points can plausibly take: a `v` line per point
// (three shortest doubles fit in 80 bytes; 512 leaves room for comments,
// normals and texture coordinates) and the cage's faces with v/vt/vn indices.
// Anything bigger is not a sculpt of this carrier, and is refused from its
// size before it is read.
std::uint64_t plausibleSculptBytes(std::optional<int> dofs, const cage::Cage& cage) {
  if (!dofs) return kMaxInputFileBytes;
  const std::uint64_t bytes = (std::uint64_t{1} << 20) + std::uint64_t(*dofs) * 512 +
                              cage.faceVertexIndices.size() * 64 + cage.faceVertexCounts.size() * 16;
  return std::min(bytes, kMaxInputFileBytes);
}

}  // namespace

void SceneReader::readInstance(const Json& v, const std::string& path, Layer& layer, std::optional<int> dofs) {
  if (!r_.object(v, path, sceneKeys("layers[].instances[]"), {"name", "frame"})) return;
  PoseInstance inst;
  if (v.contains("name"))
    if (auto name = r_.string(v["name"], childPath(path, "name"))) {
      inst.name = *name;
      if (name->empty())
        r_.problem(childPath(path, "name"), kEmptyNameMessage);
      else if (const auto [it, added] = instanceNames_.emplace(*name, layer.instances.size()); !added)
        r_.problem(childPath(path, "name"), duplicateNameMessage(*name, "instances", it->second));
    }
  if (v.contains("frame"))
    if (auto f = r_.integer(v["frame"], childPath(path, "frame"))) inst.frame = *f;
  if (v.contains("enabled"))
    if (auto e = r_.boolean(v["enabled"], childPath(path, "enabled"))) inst.enabled = *e;
  const int shapes = static_cast<int>(v.contains("null") + v.contains("sculpt") + v.contains("deltas"));
  if (shapes != 1) {
    r_.problem(path, std::string(shapes == 0 ? "give one of" : "give only one of") +
                         " \"null\": true, \"sculpt\": FILE or \"deltas\": [[dx, dy, dz], ...]");
  } else if (v.contains("null")) {
    if (auto n = r_.boolean(v["null"], childPath(path, "null")); n && !*n)
      r_.problem(childPath(path, "null"), "must be true (for a shape, give \"sculpt\" or \"deltas\" instead)");
    inst.kind = InstanceShape::Null;
  } else if (v.contains("sculpt")) {
    inst.kind = InstanceShape::Sculpt;
    readSculpt(v["sculpt"], childPath(path, "sculpt"), layer, dofs, inst);
  } else {
    inst.kind = InstanceShape::Delta;
    readDeltas(v["deltas"], childPath(path, "deltas"), dofs, inst);
  }
  layer.instances.push_back(std::move(inst));
}

void SceneReader::readSculpt(const Json& v, const std::string& path, const Layer& layer, std::optional<int> dofs,
                             PoseInstance& inst) {
  const auto written = r_.string(v, path);
  if (!written) return;
  inst.sculptFile = *written;
  const std::string file = existingFile(*written, path);
  if (file.empty()) return;
  try {
    const std::string text = readWholeFile(file, plausibleSculptBytes(dofs, scene_.cage));
    PointFile points = parsePointFile(text, file);
    if (dofs && points.points.rows() != *dofs) {
      r_.problem(path, file + " has " + std::to_string(points.points.rows()) + " points, the carrier has " +
                           carrierDofsText(layer, *dofs));
      return;
    }
    if (layer.carrier == CarrierKind::Cage && points.hasFaces && cageLoaded_) {
      const cage::Cage sculpt = cage::parseObj(text, file);
      if (sculpt.faceVertexCounts != scene_.cage.faceVertexCounts ||
          sculpt.faceVertexIndices != scene_.cage.faceVertexIndices) {
        r_.problem(path, file +
                             ": faces differ from the cage's (a sculpt must keep the cage's "
                             "vertex order and faces)");
        return;
      }
    }
    inst.shape = std::move(points.points);
  } catch (const InputError& e) {
    r_.problem(path, e.what());
  }
}

void SceneReader::readDeltas(const Json& v, const std::string& path, std::optional<int> dofs, PoseInstance& inst) {
  if (!r_.array(v, path)) return;
  Points3d deltas(static_cast<Eigen::Index>(v.size()), 3);
  bool good = true;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto d = r_.vector3(v[i], indexPath(path, i));
    if (!d) {
      good = false;
      if (r_.problemCount() > 40) break;  // a huge broken array: the first problems suffice
      continue;
    }
    deltas.row(static_cast<Eigen::Index>(i)) = d->transpose();
  }
  if (dofs && static_cast<int>(v.size()) != *dofs) {
    r_.problem(path, deltaCountMessage(v.size(), *dofs));
    return;
  }
  if (good) inst.shape = std::move(deltas);
}

}  // namespace squashpose::scene
