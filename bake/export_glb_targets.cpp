// The GLB's morph targets: which instances and frames become targets, and
// their refinement into deltas when the file is written.
#include <cmath>
#include <cstdio>
#include <set>

#include "bake/export_glb_parts.h"

namespace squashpose::bake::detail {

namespace {

// A target's POSITION bounds (the glTF validator requires them).
struct Bounds {
  std::vector<double> lo, hi;
};

Bounds boundsOf(const cage::Points3f& rows) {
  Bounds b{std::vector<double>(3, 0.0), std::vector<double>(3, 0.0)};
  if (rows.rows() > 0)
    for (int c = 0; c < 3; ++c) {
      b.lo[c] = static_cast<double>(rows.col(c).minCoeff());
      b.hi[c] = static_cast<double>(rows.col(c).maxCoeff());
    }
  return b;
}

std::string_view bytesOf(const cage::Points3f& rows) {
  return {reinterpret_cast<const char*>(rows.data()), static_cast<std::size_t>(rows.size()) * sizeof(float)};
}

}  // namespace

std::vector<MorphInstance> morphInstances(const deformer::Rig& rig) {
  std::vector<MorphInstance> out;
  for (int l = 0; l < rig.layerCount(); ++l)
    for (const deformer::EnabledInstanceIndex i : rig.enabledInstances(l))
      if (!rig.instanceCageDelta(l, i).isZero(0.0)) out.push_back({l, i});
  return out;
}

std::vector<TargetJob> targetJobs(const deformer::Rig& rig, const deformer::ShotSamples& samples,
                                  const GlbOptions& options) {
  std::vector<TargetJob> jobs;
  std::set<std::string> used;
  auto uniqueName = [&](std::string name) {
    std::string candidate = name;
    for (int k = 2; used.count(candidate); ++k) candidate = name + "." + std::to_string(k);
    used.insert(candidate);
    return candidate;
  };
  if (options.character)
    for (std::size_t k = 0; k < options.character->morphTargets.size(); ++k) {
      TargetJob job{uniqueName("source/" + std::to_string(k)), -1, deformer::EnabledInstanceIndex(), 0};
      job.sourceTarget = static_cast<int>(k);
      jobs.push_back(std::move(job));
    }
  for (const MorphInstance& m : morphInstances(rig))
    jobs.push_back({uniqueName(samples.layers[m.layer].name + "/" + rig.instanceName(m.layer, m.instance)), m.layer,
                    m.instance, 0});
  if (options.perVertexFrames)
    for (int f = samples.frames.first; f <= samples.frames.last; ++f) {
      char label[32];
      std::snprintf(label, sizeof label, "frame %04d", f);
      jobs.push_back({uniqueName(label), -1, deformer::EnabledInstanceIndex(), f});
    }
  return jobs;
}

void normaliseRows(cage::Points3f& normals) {
  for (Eigen::Index v = 0; v < normals.rows(); ++v) {
    const float length = normals.row(v).norm();
    if (length > 1e-20f && std::isfinite(length))
      normals.row(v) /= length;
    else
      normals.row(v) << 0.0f, 1.0f, 0.0f;
  }
}

MorphTargets::MorphTargets(const deformer::Rig& rig, std::vector<TargetJob> jobs, const cage::Points3d& rest,
                           const cage::Points3f& basePositions, const cage::Points3f& baseNormals,
                           std::function<void(int, int)> progress, const cage::GltfCharacter* character)
    : rig_(rig),
      jobs_(std::move(jobs)),
      rest_(rest),
      basePositions_(basePositions),
      baseNormals_(baseNormals),
      progress_(std::move(progress)),
      character_(character),
      cage_(rest.rows(), 3),
      positions_(rig.refiner().outputVertexCount(), 3),
      normals_(rig.refiner().outputVertexCount(), 3) {}

void MorphTargets::produce(std::size_t j, GlbBinary& bin, int positionAccessor, const ByteSink& out) {
  const TargetJob& job = jobs_[j];
  if (job.sourceTarget >= 0)
    cage_ = rest_ + character_->morphTargets[static_cast<std::size_t>(job.sourceTarget)];
  else if (job.layer >= 0)
    cage_ = rest_ + rig_.instanceCageDelta(job.layer, job.instance);
  else
    cage_ = rig_.baseCage(job.frame);
  rig_.refiner().evaluate(cage_, positions_, normals_);
  normaliseRows(normals_);
  positions_ -= basePositions_;
  normals_ -= baseNormals_;
  Bounds bounds = boundsOf(positions_);
  bin.setBounds(positionAccessor, std::move(bounds.lo), std::move(bounds.hi));
  out(bytesOf(positions_));
  out(bytesOf(normals_));
  if (progress_) progress_(++produced_, count());
}

}  // namespace squashpose::bake::detail
