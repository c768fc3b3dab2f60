// squashpose inspect SCENE: what each layer's pose space is and how well its
// instances sit in it — the numbers behind "why does this instance bleed into
// that frame", printed before anything is baked.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "base/number_text.h"
#include "base/problem_list.h"
#include "cli/args.h"
#include "cli/cage_options.h"
#include "cli/command.h"
#include "bake/bake.h"
#include "base/memory_limit.h"
#include "deformer/diagnostics.h"
#include "deformer/rig.h"
#include "cage/scheme_names.h"
#include "scene/names.h"
#include "scene/scene_io.h"

namespace squashpose::cli {
namespace {

using deformer::Rig;
using scene::Layer;
using scene::Scene;

ArgParser inspectParser() {
  ArgParser p("inspect", "SCENE",
              "Prints each layer's pose space (dimensions, masks, scales), every instance's raw\n"
              "and normalised pose, the distances between instance poses, the condition\n"
              "estimate of the RBF system, the suggested sigma against the one used, and\n"
              "each layer's weight mode and the range of its weights over the shot, and\n"
              "warnings (instances too close, sigma far from the suggestion, exact weights\n"
              "below 0 or above 1, instance frames outside the animation). Nothing is written.");
  p.positional("SCENE", "the scene file (JSON)");
  addMemoryOption(p);
  return p;
}

std::string vectorText(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + readableNumber(v[i]);
  return out + "]";
}

/// "[3]": built by appending, since GCC 12 misreports `"[" + std::to_string(i)` (-Wrestrict).
std::string bracketed(int i) {
  std::string out = "[";
  out += std::to_string(i);
  out += ']';
  return out;
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string featureText(const scene::Feature& f) {
  std::string out(scene::featureKindName(f.kind));
  if (f.kind == scene::FeatureKind::Channel) return out + " \"" + f.channel + "\"";
  if (!scene::featureTakesMask(f.kind)) return out;
  out += " (mask ";
  for (int k = 0; k < 3; ++k)
    if (f.mask[k]) out += "xyz"[k];
  return out + ")";
}

std::string trackerText(const scene::Tracker& t) {
  if (t.kind == scene::TrackerKind::Origin) return "the object's origin";
  if (t.kind == scene::TrackerKind::Joint) return "joint " + t.joint;
  std::string list;
  for (int v : t.vertices) list += (list.empty() ? "" : ", ") + std::to_string(v);
  return t.kind == scene::TrackerKind::Vertex ? "cage vertex " + list : "centroid of vertices " + list;
}

std::string normalisationText(const scene::PoseSpaceSpec& p) {
  switch (p.normalisation) {
    case scene::Normalisation::StdDev:
      return "standard deviation over the shot";
    case scene::Normalisation::Instances:
      return "standard deviation over the instance poses";
    case scene::Normalisation::None:
      return "none (raw units)";
    case scene::Normalisation::Explicit:
      return "explicit scales";
  }
  return "";
}

/// "weights: clamped, over the shot 0 .. 1 (solved -0.5 .. 1.1)", and the
/// warning an exact layer whose weights leave [0, 1] deserves.
void reportWeights(std::ostream& out, const Rig& rig, int l, std::vector<std::string>& warnings) {
  const deformer::LayerDiagnostics& d = rig.diagnostics(l);
  const scene::WeightMode mode = rig.weightMode(l);
  out << "  weights: " << scene::weightModeName(mode);
  if (rig.instanceCount(l) == 0) {
    out << " (no enabled instances)\n";
    return;
  }
  out << ", over the shot " << readableNumber(d.weightMin) << " .. " << readableNumber(d.weightMax);
  if (mode != scene::WeightMode::Exact)
    out << " (solved " << readableNumber(d.exactWeightMin) << " .. " << readableNumber(d.exactWeightMax) << ")";
  out << "\n";
  if (mode == scene::WeightMode::Exact)
    if (const std::string w = deformer::overshootWarning(d, mode); !w.empty()) warnings.push_back(w);
  const std::vector<std::string> returns = deformer::recurrenceLines(d);
  out << "  comes back (weight >= " << readableNumber(deformer::kActsStrongly)
      << " away from its own frame):" << (returns.empty() ? " nowhere\n" : "\n");
  for (const std::string& line : returns) out << "    " << line << "\n";
}

void printLayer(std::ostream& out, const Scene& scene, const Rig& rig, int l, std::vector<std::string> warnings) {
  const Layer& layer = scene.layers[static_cast<std::size_t>(l)];
  const deformer::PoseSpaceInfo& space = rig.poseSpace(l);
  const deformer::LayerDiagnostics& d = rig.diagnostics(l);
  const int n = rig.instanceCount(l);

  out << "\nlayer " << l << " \"" << layer.name << "\"" << (layer.enabled ? "" : " (disabled)") << ": "
      << (layer.carrier == scene::CarrierKind::Cage
              ? std::string("cage carrier")
              : "lattice carrier " + std::to_string(layer.lattice.points[0]) + "x" +
                    std::to_string(layer.lattice.points[1]) + "x" + std::to_string(layer.lattice.points[2]) + " " +
                    std::string(nameOf(scene::kLatticeBasisNames, layer.lattice.basis)))
      << ", " << n << " of " << layer.instances.size() << " instances enabled\n";
  out << "  tracker: " << trackerText(layer.poseSpace.tracker) << "\n  features:";
  for (const scene::Feature& f : layer.poseSpace.features) out << " " << featureText(f) << ";";
  out << "\n  velocity: " << nameOf(scene::kDifferenceNames, layer.poseSpace.difference) << " difference";
  out << "\n  pose space: " << space.dimensionNames.size()
      << (space.dimensionNames.size() == 1 ? " dimension" : " dimensions") << ", normalised by "
      << normalisationText(layer.poseSpace) << "\n";
  for (std::size_t k = 0; k < space.dimensionNames.size(); ++k)
    out << "    " << pad(space.dimensionNames[k], 22) << "scale "
        << readableNumber(space.scales[static_cast<Eigen::Index>(k)]) << "\n";

  out << "  instances (pose at the instance's frame, raw and normalised):\n";
  std::size_t nameWidth = 8;
  for (const deformer::EnabledInstanceIndex i : rig.enabledInstances(l))
    nameWidth = std::max(nameWidth, rig.instanceName(l, i).size() + 2);
  for (const deformer::EnabledInstanceIndex i : rig.enabledInstances(l)) {
    const int frame = rig.instanceFrame(l, i);
    const auto& inst = layer.instances[static_cast<std::size_t>(rig.instanceSceneIndex(l, i).value())];
    const std::string kind(nameOf(scene::kInstanceShapeNames, inst.kind));
    out << "    " << pad(rig.instanceName(l, i), nameWidth) << pad(kind, 7) << " frame "
        << pad(std::to_string(frame), 5) << "raw " << vectorText(rig.rawPose(l, frame)) << "  normalised "
        << vectorText(rig.normalisedPose(l, frame)) << "\n";
  }
  for (const auto& inst : layer.instances)
    if (!inst.enabled) out << "    " << pad(inst.name, nameWidth) << "(disabled)\n";

  if (n >= 2 && d.poseDistances.rows() == n) {
    // The table is N x N: past the cap on listed problems only its corner is shown.
    const int shown = std::min(n, static_cast<int>(kMaxListedProblems));
    out << "  distances between instance poses (normalised units"
        << (shown < n ? ", the first " + std::to_string(shown) + " of " + std::to_string(n) + " instances" : "")
        << "):\n    " << pad("", nameWidth + 5);
    for (int j = 0; j < shown; ++j) out << pad(bracketed(j), 9);
    out << "\n";
    for (int i = 0; i < shown; ++i) {
      out << "    " << pad(bracketed(i) + " " + rig.instanceName(l, deformer::EnabledInstanceIndex(i)), nameWidth + 5);
      for (int j = 0; j < shown; ++j) out << pad(i == j ? "-" : readableNumber(d.poseDistances(i, j)), 9);
      out << "\n";
    }
  }
  out << "  condition estimate of (Phi + lambda I): " << readableNumber(d.conditionEstimate)
      << (layer.lambda > 0 ? "  (lambda " + readableNumber(layer.lambda) + ")" : "") << "\n";
  out << "  sigma: " << readableNumber(d.sigma) << (layer.sigma ? " (given)" : " (suggested, none given)")
      << ", suggested " << readableNumber(d.suggestedSigma);
  if (layer.sigma && d.suggestedSigma > 0)
    out << " (used/suggested = " << readableNumber(d.sigma / d.suggestedSigma) << ")";
  out << "\n";
  for (const std::string& w : d.tooClose) warnings.push_back(w);
  reportWeights(out, rig, l, warnings);
  for (const std::string& w : d.warnings) warnings.push_back(w);
  if (warnings.empty()) {
    out << "  warnings: none\n";
  } else {
    out << "  warnings:\n";
    for (const std::string& w : warnings) out << "    - " << w << "\n";
  }
}

int runInspect(Args args) {
  const ArgParser parser = inspectParser();
  const ParsedArgs parsed = parser.parse(args);
  if (parsed.helpRequested) {
    std::cout << parser.help();
    return 0;
  }
  applyMemoryOption(parser, parsed);
  Scene scene = scene::loadScene(parsed.positional[0]);
  // Instances outside the shot have no pose: reported, then left out so the
  // rest can be inspected.
  const std::vector<std::vector<std::string>> outOfShot = deformer::outOfShotWarnings(scene);
  deformer::disableOutOfShotInstances(scene);
  deformer::RigOptions options;
  options.buildRefiner = false;
  const Rig rig = Rig::compile(scene, options);

  std::ostringstream out;
  const auto& a = scene.animation;
  out << "scene " << scene.path << "\n";
  out << "cage " << scene.cagePath << ": " << scene.cage.vertexCount() << " vertices, " << scene.cage.faceCount()
      << " faces, " << cage::schemeName(scene.cage.scheme) << "\n";
  out << "animation: frames " << a.range.first << ".." << a.range.last << " at " << readableNumber(a.fps) << " fps; "
      << a.transform.keys.size() << " transform keys"
      << (a.perVertex.empty() ? std::string("") : "; per-vertex frames " + a.perVertex.pattern) << "; "
      << a.channels.size() << " channels\n";
  out << "memory: a bake at level " << scene.output.level << (scene.output.limit ? " (limit)" : "")
      << " needs an estimated " << byteSizeText(bake::estimateBakeMemory(scene, bake::BakeOptions{})) << " (limit "
      << byteSizeText(memoryLimit()) << ")\n";
  for (int l = 0; l < rig.layerCount(); ++l) printLayer(out, scene, rig, l, outOfShot[static_cast<std::size_t>(l)]);
  std::cout << out.str();
  return 0;
}

}  // namespace

SQUASHPOSE_COMMAND("inspect", "print a scene's pose spaces, instance poses and warnings", runInspect);

}  // namespace squashpose::cli
