#include "deformer/diagnostics.h"

#include "base/number_text.h"
#include "base/problem_list.h"
#include "deformer/rig.h"

namespace squashpose::deformer {

std::vector<std::string> tooCloseWarnings(const std::vector<std::string>& names,
                                          const std::vector<int>& frames,
                                          const Eigen::MatrixXd& distances, double sigma) {
  std::vector<std::string> out;
  const Eigen::Index n = static_cast<Eigen::Index>(names.size());
  if (n < 2 || distances.rows() != n || distances.cols() != n) return out;
  std::size_t total = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) {
      if (!(distances(i, j) < kTooCloseInSigma * sigma)) continue;
      if (total++ >= kMaxListedProblems) continue;
      out.push_back("instances \"" + names[i] + "\" (frame " + std::to_string(frames[i]) +
                      ") and \"" + names[j] + "\" (frame " + std::to_string(frames[j]) + ") are " +
                      readableNumber(distances(i, j)) + " apart, under " +
                      readableNumber(kTooCloseInSigma) +
                      " sigma: nearly the same pose (remove one, add a pose dimension, or set "
                      "lambda)");
    }
  if (total > kMaxListedProblems) out.push_back(moreProblemsText(total, "pairs of instances that close"));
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
                              ", outside the animation (" + std::to_string(r.first) + ".." +
                              std::to_string(r.last) + ")" +
                              (refused ? ": left out here; compile and bake refuse it" : ""));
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
  }
  return out;
}

}  // namespace squashpose::deformer
