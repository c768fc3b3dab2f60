// findSceneProblems / validateScene: the animation and output sections and the
// words the JSON reader shares (the layers are scene_validation_layers.cpp).
#include "scene/scene_validation.h"

#include <cmath>
#include <unordered_map>

#include "base/error.h"
#include "base/number_text.h"
#include "cage/cage_io.h"
#include "scene/json_reader.h"
#include "scene/names.h"
#include "scene/scene_problems.h"

namespace squashpose::scene {

const char* const kTransformBezierRefusal =
    "\"bezier\" needs per-key slopes, which transform keys do not have; use \"monotone\" (what "
    "Blender's auto-clamped handles do), \"catmull-rom\", \"linear\" or \"step\"";
const char* const kZeroQuaternionMessage = "must not be zero ([w, x, y, z])";
const char* const kZeroScaleMessage = "a zero scale flattens the object; use a small non-zero value";
const char* const kEmptyChannelNameMessage = "a channel needs a non-empty name";
const char* const kNoChannelKeysMessage = "a channel needs at least one key";
const char* const kEmptyNameMessage = "must not be empty";

std::optional<std::string> frameRangeProblem(long long first, long long last) {
  // Appended, not `"[" + text + ...`: gcc 12 warns falsely (-Wrestrict) on that form.
  const std::string range =
      std::string(1, '[').append(std::to_string(first)).append(", ").append(std::to_string(last)) + "]";
  if (first > last) return "reversed range " + range + " (the first frame must not be after the last)";
  if (last - first + 1 > kMaxShotFrames)
    return range + " spans " + std::to_string(last - first + 1) + " frames, over the limit of " +
           std::to_string(kMaxShotFrames) + " frames per shot";
  return std::nullopt;
}

std::string keyOrderMessage(const std::string& frameText) {
  return frameText + " is not after the previous key's frame (keys go in increasing frame order)";
}

std::string duplicateNameMessage(const std::string& name, const std::string& list, std::size_t index) {
  std::string message = "\"";  // appended, as above
  message += name;
  message += "\" is already the name of ";
  return message + indexPath(list, index);
}

std::string vectorText(const Eigen::Vector3d& v) {
  return std::string(1, '[')
             .append(numberText(v.x()))
             .append(", ")
             .append(numberText(v.y()))
             .append(", ")
             .append(numberText(v.z())) +
         "]";
}

namespace {

const char* const kNotFinite = "expected finite numbers, got ";

void findTransformProblems(const TransformTrack& t, SceneProblems& out) {
  const std::string path = "animation.transform";
  if (t.interpolation == Interpolation::Bezier) out.add(childPath(path, "interpolation"), kTransformBezierRefusal);
  for (std::size_t i = 0; i < t.keys.size() && !out.full(); ++i) {
    const TransformKey& k = t.keys[i];
    const std::string kp = indexPath(childPath(path, "keys"), i);
    if (!std::isfinite(k.frame))
      out.add(childPath(kp, "frame"), "expected a finite number, got " + numberText(k.frame));
    else if (i > 0 && !(k.frame > t.keys[i - 1].frame))
      out.add(childPath(kp, "frame"), keyOrderMessage(numberText(k.frame)));
    if (!k.translation.allFinite()) out.add(childPath(kp, "translate"), kNotFinite + vectorText(k.translation));
    if (k.rotation.eulerXyzDegrees && k.rotation.quaternion) out.add(kp, "give \"rotate\" or \"quaternion\", not both");
    if (k.rotation.eulerXyzDegrees && !k.rotation.eulerXyzDegrees->allFinite())
      out.add(childPath(kp, "rotate"), kNotFinite + vectorText(*k.rotation.eulerXyzDegrees));
    if (const auto& q = k.rotation.quaternion) {
      if (!q->coeffs().allFinite())
        out.add(childPath(kp, "quaternion"), std::string(kNotFinite) + "[" + numberText(q->w()) + ", " +
                                                 numberText(q->x()) + ", " + numberText(q->y()) + ", " +
                                                 numberText(q->z()) + "]");
      else if (q->norm() < 1e-12)
        out.add(childPath(kp, "quaternion"), kZeroQuaternionMessage);
    }
    if (!k.scale.allFinite())
      out.add(childPath(kp, "scale"), kNotFinite + vectorText(k.scale));
    else if ((k.scale.array() == 0).any())
      out.add(childPath(kp, "scale"), kZeroScaleMessage);
  }
}

void findCurveProblems(const ScalarCurve& c, const std::string& path, SceneProblems& out) {
  if (c.keys.empty()) out.add(childPath(path, "keys"), kNoChannelKeysMessage);
  for (std::size_t i = 0; i < c.keys.size() && !out.full(); ++i) {
    const ScalarKey& k = c.keys[i];
    const std::string kp = indexPath(childPath(path, "keys"), i);
    if (!std::isfinite(k.frame) || !std::isfinite(k.value) || (k.inSlope && !std::isfinite(*k.inSlope)) ||
        (k.outSlope && !std::isfinite(*k.outSlope))) {
      out.add(kp, "expected finite numbers, got frame " + numberText(k.frame) + ", value " + numberText(k.value) +
                      (k.inSlope ? ", in " + numberText(*k.inSlope) : "") +
                      (k.outSlope ? ", out " + numberText(*k.outSlope) : ""));
      continue;
    }
    if (i > 0 && !(k.frame > c.keys[i - 1].frame)) out.add(kp, keyOrderMessage("frame " + Json(k.frame).dump()));
  }
}

void findPerVertexProblems(const Scene& scene, SceneProblems& out) {
  const PerVertexAnimation& pv = scene.animation.perVertex;
  if (pv.empty()) return;
  const std::string path = "animation.vertices";
  const FrameRange range = scene.animation.range;
  if (pv.firstFrame > range.first) {
    out.add(childPath(path, "first"), std::to_string(pv.firstFrame) + " is after the shot's first frame " +
                                          std::to_string(range.first) + " (the sequence must cover every frame)");
    return;
  }
  const long long last = static_cast<long long>(pv.firstFrame) + static_cast<long long>(pv.positions.size()) - 1;
  if (last < range.last)
    out.add(path, "frames " + std::to_string(pv.firstFrame) + ".." + std::to_string(last) +
                      " do not cover the shot's frames " + std::to_string(range.first) + ".." +
                      std::to_string(range.last));
  for (std::size_t i = 0; i < pv.positions.size() && !out.full(); ++i) {
    const Points3d& p = pv.positions[i];
    const std::string where = "frame " + std::to_string(pv.firstFrame + static_cast<long long>(i)) + ": ";
    if (p.rows() != scene.cage.vertexCount())
      out.add(path,
              where + std::to_string(p.rows()) + " vertices, the cage has " + std::to_string(scene.cage.vertexCount()));
    else if (!p.allFinite())
      out.add(path, where + "positions contain NaN or infinity");
  }
}

void findAnimationProblems(const Scene& scene, SceneProblems& out) {
  const Animation& a = scene.animation;
  if (!(a.fps > 0) || !std::isfinite(a.fps)) out.add("animation.fps", "must be > 0, got " + numberText(a.fps));
  if (const auto problem = frameRangeProblem(a.range.first, a.range.last)) out.add("animation.frames", *problem);
  findTransformProblems(a.transform, out);
  for (const auto& [name, curve] : a.channels) {
    if (out.full()) return;
    if (name.empty())
      out.add("animation.channels", kEmptyChannelNameMessage);
    else
      findCurveProblems(curve, childPath("animation.channels", name), out);
  }
  findPerVertexProblems(scene, out);
  findGltfSourceProblems(scene, out);
}

void findOutputProblems(const OutputSettings& o, SceneProblems& out) {
  if (o.level < 0 || o.level > 6) out.add("output.level", "expected 0..6, got " + std::to_string(o.level));
  if (o.viewportLevel && (*o.viewportLevel < 0 || *o.viewportLevel > 6))
    out.add("output.viewportLevel", "expected 0..6, got " + std::to_string(*o.viewportLevel));
  for (std::size_t i = 0; i < o.formats.size() && !out.full(); ++i) {
    const std::string fp = indexPath("output.formats", i);
    if (!isOutputFormat(o.formats[i]))
      out.add(fp, "expected " + quotedList(outputFormatNames()) + ", got " + describeJson(Json(o.formats[i])));
    for (std::size_t j = 0; j < i; ++j)
      if (o.formats[j] == o.formats[i]) {
        out.add(fp, std::string(1, '"').append(o.formats[i]).append("\" is listed twice"));
        break;
      }
  }
  if (!o.name.empty() &&
      (o.name.find_first_of(std::string("/\\\0", 3)) != std::string::npos || o.name == "." || o.name == ".."))
    out.add("output.name", "a file name without folders or NUL characters, got " + describeJson(Json(o.name)));
}

}  // namespace

std::vector<SceneProblem> findSceneProblems(const Scene& scene, const ValidationScope& scope, std::size_t limit) {
  SceneProblems out(limit);
  if (scope.cage) {
    try {
      cage::validateCage(scene.cage, "cage");
    } catch (const InputError& e) {
      out.add("", e.what());
    }
  }
  if (scope.animation) findAnimationProblems(scene, out);
  if (scope.layer) {
    if (*scope.layer < scene.layers.size()) findLayerProblems(scene, *scope.layer, out);
  } else {
    std::unordered_map<std::string, std::size_t> firstWithName;
    for (std::size_t l = 0; l < scene.layers.size() && !out.full(); ++l)
      findLayerProblems(scene, l, out, &firstWithName);
  }
  if (scope.output) findOutputProblems(scene.output, out);
  return out.take();
}

std::string problemsText(const std::vector<std::string>& lines, const std::string& name, bool more) {
  constexpr std::size_t kShown = 20;  // enough to fix in one pass, few enough to read
  std::string all;
  for (std::size_t i = 0; i < lines.size() && i < kShown; ++i) all += (i ? "\n" : "") + lines[i];
  if (lines.size() > kShown)
    all += "\n" + name + ": ... and " + (more ? "at least " : "") + std::to_string(lines.size() - kShown) +
           " more problems";
  return all;
}

void validateScene(const Scene& scene, const ValidationScope& scope, const std::string& given) {
  constexpr std::size_t kLimit = 1000;  // a huge broken scene stops early
  const std::vector<SceneProblem> problems = findSceneProblems(scene, scope, kLimit);
  if (problems.empty()) return;
  const std::string name = !given.empty() ? given : scene.path.empty() ? "scene" : scene.path;
  std::vector<std::string> lines;
  for (const SceneProblem& p : problems)
    lines.push_back(name + ": " + (p.path.empty() ? "" : p.path + ": ") + p.message);
  throw InputError(problemsText(lines, name, problems.size() >= kLimit));
}

}  // namespace squashpose::scene
