#include "deformer/diagnostics.h"

#include "base/number_text.h"
#include "base/problem_list.h"
#include "scene/names.h"
#include "deformer/rig.h"

namespace squashpose::deformer {

std::vector<std::string> tooCloseWarnings(const std::vector<std::string>& names, const std::vector<int>& frames,
                                          const Eigen::MatrixXd& distances, double sigma) {
  std::vector<std::string> out;
  const Eigen::Index n = static_cast<Eigen::Index>(names.size());
  if (n < 2 || distances.rows() != n || distances.cols() != n) return out;
  std::size_t total = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) {
      if (!(distances(i, j) < kTooCloseInSigma * sigma)) continue;
      if (total++ >= kMaxListedProblems) continue;
      out.push_back("instances \"" + names[i] + "\" (frame " + std::to_string(frames[i]) + ") and \"" + names[j] +
                    "\" (frame " + std::to_string(frames[j]) + ") are " + readableNumber(distances(i, j)) +
                    " apart, under " + readableNumber(kTooCloseInSigma) +
                    " sigma: nearly the same pose (remove one, add a pose dimension, or set "
                    "lambda)");
    }
  if (total > kMaxListedProblems) out.push_back(moreProblemsText(total, "pairs of instances that close"));
  return out;
}

std::string describeSpans(const std::vector<FrameSpan>& spans, std::size_t limit) {
  std::string out;
  for (std::size_t i = 0; i < spans.size() && i < limit; ++i) {
    const FrameSpan& s = spans[i];
    if (i) out += ", ";
    out += std::to_string(s.first);
    if (s.last != s.first) out += ".." + std::to_string(s.last);
    out += " (" + readableNumber(s.peakWeight);
    if (!s.instance.empty()) out += " \"" + s.instance + "\"";
    if (s.last != s.first) out += " at " + std::to_string(s.peakFrame);
    out += ")";
  }
  if (spans.size() > limit) out += " and " + std::to_string(spans.size() - limit) + " more";
  return out;
}

std::string overshootWarning(const LayerDiagnostics& d, scene::WeightMode mode) {
  if (d.overshoots.empty()) return "";
  const bool below = d.exactWeightMin<-kWeightSlack, above = d.exactWeightMax> 1 + kWeightSlack;
  std::string what = below && above ? "below 0 a sculpt is applied inverted, above 1 exaggerated"
                     : below        ? "below 0 a sculpt is applied inverted"
                                    : "above 1 a sculpt is exaggerated";
  std::string out = d.label + ": exact weights reach " + readableNumber(d.exactWeightMin) + " .. " +
                    readableNumber(d.exactWeightMax) + " at frames " + describeSpans(d.overshoots) + " (" + what + ")";
  if (mode == scene::WeightMode::Exact)
    return out + "; set \"weights\": \"normalised\" (or \"clamped\") to stay within what was sculpted";
  return out + "; the layer's \"" + scene::weightModeName(mode) + "\" weights keep them within [0, 1]";
}

std::vector<std::string> recurrenceLines(const LayerDiagnostics& d) {
  std::vector<std::string> out;
  std::size_t total = 0;
  for (const Recurrence& r : d.recurrences)
    listProblem(out, total,
                "\"" + r.name + "\" (frame " + std::to_string(r.frame) + ") comes back at " + describeSpans(r.spans));
  if (total > kMaxListedProblems) out.push_back(moreProblemsText(total, "instances that come back"));
  return out;
}

std::vector<std::vector<std::string>> outOfShotWarnings(const scene::Scene& scene) {
  std::vector<std::vector<std::string>> warnings(scene.layers.size());
  const scene::FrameRange r = scene.animation.range;
  for (std::size_t l = 0; l < scene.layers.size(); ++l) {
    std::size_t total = 0;
    for (const scene::PoseInstance& i : scene.layers[l].instances)
      if (i.frame < r.first || i.frame > r.last) {
        const bool refused = i.enabled && scene.layers[l].enabled;
        if (total++ >= kMaxListedProblems) continue;
        warnings[l].push_back("instance \"" + i.name + "\" is at frame " + std::to_string(i.frame) +
                              ", outside the animation (" + std::to_string(r.first) + ".." + std::to_string(r.last) +
                              ")" + (refused ? ": left out here; compile and bake refuse it" : ""));
      }
    if (total > kMaxListedProblems) warnings[l].push_back(moreProblemsText(total, "instances outside the animation"));
  }
  return warnings;
}

void disableOutOfShotInstances(scene::Scene& scene) {
  const scene::FrameRange r = scene.animation.range;
  for (scene::Layer& layer : scene.layers)
    for (scene::PoseInstance& i : layer.instances)
      if (i.frame < r.first || i.frame > r.last) i.enabled = false;
}

std::vector<std::string> shotWarnings(const scene::Scene& scene, const Rig& rig) {
  const std::vector<std::vector<std::string>> outOfShot = outOfShotWarnings(scene);
  std::vector<std::string> out;
  for (int l = 0; l < rig.layerCount(); ++l) {
    const LayerDiagnostics& d = rig.diagnostics(l);
    if (static_cast<std::size_t>(l) < outOfShot.size())
      for (const std::string& w : outOfShot[static_cast<std::size_t>(l)]) out.push_back(d.label + ": " + w);
    for (const std::string& w : d.tooClose) out.push_back(d.label + ": " + w);
    for (const std::string& w : d.warnings) out.push_back(w);
    if (const std::string w = overshootWarning(d, rig.weightMode(l));
        !w.empty() && rig.weightMode(l) == scene::WeightMode::Exact)
      out.push_back(w);
  }
  return out;
}

}  // namespace squashpose::deformer
