// Refiner: all OpenSubdiv work happens in the constructor (Impl::build in
// refiner_build.cpp), which turns the cage's topology into the flat tables of
// refiner_tables.h; evaluate() only runs the kernels on them (see
// refiner_tables.h for the per-frame steps).
#include "subdiv/refiner.h"

#include <opensubdiv/bfr/parameterization.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "base/error.h"
#include "base/memory_limit.h"
#include "subdiv/refiner_impl.h"
#include "subdiv/refiner_topology.h"

namespace squashpose::subdiv {

namespace {

namespace Osd = OpenSubdiv::OPENSUBDIV_VERSION;
namespace Far = Osd::Far;
using detail::Loc;
using detail::Range;
using detail::Tables;

[[noreturn]] void fail(const std::string& what) { throw InputError("refiner: " + what); }

}  // namespace

Refiner::Refiner(const cage::Cage& cage, const RefinerOptions& options) : impl_(std::make_unique<Impl>()) {
  if (options.level >= 0 && options.level <= 6)  // out of range: build() says so
    checkMemoryEstimate(
        "refining " + std::to_string(cage.faceCount()) + " faces to level " + std::to_string(options.level),
        estimateRefinerBytes(cage, options));
  impl_->options = options;
  impl_->build(cage);
}

Refiner::~Refiner() = default;
Refiner::Refiner(Refiner&&) noexcept = default;
Refiner& Refiner::operator=(Refiner&&) noexcept = default;

const RefinerOptions& Refiner::options() const { return impl_->options; }
int Refiner::cageVertexCount() const { return impl_->cageVertices; }
int Refiner::outputVertexCount() const { return impl_->outputVertices; }
int Refiner::outputVerticesPerFace() const { return impl_->verticesPerFace; }
const std::vector<int>& Refiner::outputFaceIndices() const { return impl_->faces; }

std::size_t Refiner::tableBytes() const {
  const Impl& m = *impl_;
  std::size_t b = m.tables.bytes() + m.faces.size() * sizeof(int) + m.vertexLoc.size() * sizeof(Loc) +
                  m.points.size() * sizeof(double);
  for (const auto& s : m.gridScratch) b += s.size() * sizeof(float);
  // The patch table kept for evaluateLimitAt(): its indices and parameters.
  for (int a = 0; a < m.patches->GetNumPatchArrays(); ++a)
    b += m.patches->GetPatchArrayVertices(a).size() * sizeof(int) +
         static_cast<std::size_t>(m.patches->GetNumPatches(a)) * sizeof(Far::PatchParam);
  return b;
}

std::size_t Refiner::frameBytes() const {
  return impl_->tables.frameBytes(detail::gridKernel()) + impl_->points.size() * sizeof(double);
}

void Refiner::evaluate(const Eigen::Ref<const cage::Points3d>& cagePositions, Eigen::Ref<cage::Points3f> positions,
                       Eigen::Ref<cage::Points3f> normals) const {
  const Impl& m = *impl_;
  // Contract violations are programming errors (the sizes are known up front).
  if (cagePositions.rows() != m.cageVertices || positions.rows() != m.outputVertices ||
      normals.rows() != m.outputVertices)
    throw std::invalid_argument("Refiner::evaluate: array sizes do not match the refiner");
  std::lock_guard<std::mutex> lock(m.mutex);
  const Tables& t = m.tables;
  double* pts = m.points.data();
  const detail::OutView out{positions.data(), positions.outerStride(), normals.data(), normals.outerStride()};
  const double* cage = cagePositions.data();
  const std::ptrdiff_t cageStride = cagePositions.outerStride();

  // Control points are few (only around irregular features) and each row may
  // read the rows before it, so the caller computes them alone.
  detail::copyCage(t, cage, cageStride, Range{0, t.cageVertices}, pts);
  detail::runControlStencils(t, pts);
  auto mainPhase = [&](int th) {
    if (th == 0) detail::runRows(t, pts, out);
    detail::runGrids(t, t.gridSplit[th], pts, out, m.gridScratch[th].data());
    detail::runGeneric(t, t.genSplit[th], pts, out);
  };
  m.pool->run(mainPhase);
  if (!t.nrmOut.empty() || !t.zeroNormal.empty()) {
    auto normalPhase = [&](int th) {
      if (th == 0) detail::runZeroNormals(t, out);
      detail::runFaceNormals(t, t.nrmSplit[th], out);
    };
    m.pool->run(normalPhase);
  }
}

std::vector<SurfaceSample> Refiner::outputVertexSamples() const {
  const Impl& m = *impl_;
  const Osd::Sdc::SchemeType sdc = detail::sdcScheme(m.scheme);
  std::vector<SurfaceSample> samples(m.outputVertices);
  const double s = static_cast<double>(1 << m.level);
  for (int v = 0; v < m.outputVertices; ++v) {
    const Loc& l = m.vertexLoc[v];
    if (l.ptex < 0) {
      samples[v].face = -1;
      continue;
    }
    const int f = m.ptexFace[l.ptex];
    const double st[2] = {l.a / s, l.b / s};
    Osd::Bfr::Parameterization param(sdc, m.faceSize[f]);
    double uv[2] = {st[0], st[1]};
    if (param.HasSubFaces()) param.ConvertNormalizedSubFaceToCoord(m.ptexSub[l.ptex], st, uv);
    samples[v] = {f, uv[0], uv[1]};
  }
  return samples;
}

void Refiner::evaluateLimitAt(const Eigen::Ref<const cage::Points3d>& cagePositions,
                              std::span<const SurfaceSample> samples, Eigen::Ref<cage::Points3d> positions,
                              Eigen::Ref<cage::Points3d> normals) const {
  const Impl& m = *impl_;
  if (cagePositions.rows() != m.cageVertices)
    throw std::invalid_argument("Refiner::evaluateLimitAt: cage positions do not match the refiner");
  if (positions.rows() != static_cast<Eigen::Index>(samples.size()) ||
      normals.rows() != static_cast<Eigen::Index>(samples.size()))
    throw std::invalid_argument("Refiner::evaluateLimitAt: outputs must have one row per sample");
  const Osd::Sdc::SchemeType sdc = detail::sdcScheme(m.scheme);
  const int nf = static_cast<int>(m.ptexBase.size());
  const double eps = 1e-9;

  // Control points in double, from the same stencils evaluate() uses.
  const Tables& t = m.tables;
  std::vector<double> cp(static_cast<std::size_t>(t.controlPoints) * 3);
  for (int v = 0; v < m.cageVertices; ++v)
    for (int c = 0; c < 3; ++c) cp[3 * v + c] = cagePositions(v, c);
  for (std::size_t r = 0; r < t.cpDst.size(); ++r) {
    double acc[3] = {0, 0, 0};
    for (int e = t.cpOffsets[r]; e < t.cpOffsets[r + 1]; ++e)
      for (int c = 0; c < 3; ++c) acc[c] += t.cpWeights[e] * cp[3 * t.cpIndices[e] + c];
    for (int c = 0; c < 3; ++c) cp[3 * t.cpDst[r] + c] = acc[c];
  }

  for (std::size_t i = 0; i < samples.size(); ++i) {
    const SurfaceSample& smp = samples[i];
    if (smp.face < 0 || smp.face >= nf)
      fail("sample " + std::to_string(i) + ": face " + std::to_string(smp.face) + " out of range (0.." +
           std::to_string(nf - 1) + ")");
    if (!std::isfinite(smp.u) || !std::isfinite(smp.v)) fail("sample " + std::to_string(i) + ": (u,v) is not finite");
    Osd::Bfr::Parameterization param(sdc, m.faceSize[smp.face]);
    const double uv[2] = {smp.u, smp.v};
    double st[2] = {smp.u, smp.v};
    int ptex = m.ptexBase[smp.face];
    bool inside = true;
    if (param.HasSubFaces()) {
      const int sub = param.ConvertCoordToNormalizedSubFace(uv, st);
      inside = sub >= 0 && sub < m.faceSize[smp.face] && smp.u >= -eps && smp.v >= -eps;
      ptex += sub;
    } else if (param.GetType() == Osd::Bfr::Parameterization::TRI) {
      inside = smp.u >= -eps && smp.v >= -eps && smp.u + smp.v <= 1.0 + eps;
    }
    inside = inside && st[0] >= -eps && st[0] <= 1.0 + eps && st[1] >= -eps && st[1] <= 1.0 + eps;
    if (!inside)
      fail("sample " + std::to_string(i) + ": (u,v) = (" + std::to_string(smp.u) + ", " + std::to_string(smp.v) +
           ") is outside face " + std::to_string(smp.face));
    st[0] = std::clamp(st[0], 0.0, 1.0);
    st[1] = std::clamp(st[1], 0.0, 1.0);
    const auto* h = m.patchMap->FindPatch(ptex, st[0], st[1]);
    if (!h) fail("sample " + std::to_string(i) + ": face " + std::to_string(smp.face) + " has no limit surface (hole)");
    double wp[20], wu[20], wv[20];
    m.patches->EvaluateBasis<double>(*h, st[0], st[1], wp, wu, wv);
    auto cvs = m.patches->GetPatchVertices(*h);
    double p[3] = {0, 0, 0}, du[3] = {0, 0, 0}, dv[3] = {0, 0, 0};
    for (int q = 0; q < cvs.size(); ++q)
      for (int c = 0; c < 3; ++c) {
        const double x = cp[3 * cvs[q] + c];
        p[c] += wp[q] * x;
        du[c] += wu[q] * x;
        dv[c] += wv[q] * x;
      }
    const double nx = du[1] * dv[2] - du[2] * dv[1], ny = du[2] * dv[0] - du[0] * dv[2],
                 nz = du[0] * dv[1] - du[1] * dv[0];
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    for (int c = 0; c < 3; ++c) positions(static_cast<Eigen::Index>(i), c) = p[c];
    if (len > 0.0) {
      normals(static_cast<Eigen::Index>(i), 0) = nx / len;
      normals(static_cast<Eigen::Index>(i), 1) = ny / len;
      normals(static_cast<Eigen::Index>(i), 2) = nz / len;
    } else {
      normals.row(static_cast<Eigen::Index>(i)).setZero();
    }
  }
}

}  // namespace squashpose::subdiv
