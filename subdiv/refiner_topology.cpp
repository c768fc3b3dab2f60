#include "subdiv/refiner_topology.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <cmath>
#include <cstdarg>
#include <mutex>

#include "base/error.h"

namespace squashpose::subdiv::detail {

namespace {

using Osd::Far::TopologyDescriptor;
using Osd::Far::TopologyRefiner;
using Osd::Far::TopologyRefinerFactory;

// OpenSubdiv reports refusals through a process-wide callback and returns null;
// the message is captured per thread so the exception can say what was wrong.
thread_local std::string t_osdMessage;

void captureError(Osd::Far::ErrorType, const char* message) {
  if (t_osdMessage.empty()) t_osdMessage = message ? message : "unknown error";
}

void installCallbacksOnce() {
  static std::once_flag once;
  std::call_once(once, [] { Osd::Far::SetErrorCallback(&captureError); });
}

[[noreturn]] void fail(const std::string& what) { throw InputError("refiner: " + what); }

}  // namespace

Osd::Sdc::SchemeType sdcScheme(cage::Scheme scheme) {
  switch (scheme) {
    case cage::Scheme::Loop:
      return Osd::Sdc::SCHEME_LOOP;
    case cage::Scheme::Bilinear:
      return Osd::Sdc::SCHEME_BILINEAR;
    case cage::Scheme::CatmullClark:
      break;
  }
  return Osd::Sdc::SCHEME_CATMARK;
}

Osd::Sdc::Options sdcOptions(const cage::Cage& cage) {
  Osd::Sdc::Options o;
  switch (cage.boundaryOrDefault()) {
    case cage::BoundaryInterpolation::None:
      o.SetVtxBoundaryInterpolation(Osd::Sdc::Options::VTX_BOUNDARY_NONE);
      break;
    case cage::BoundaryInterpolation::EdgeOnly:
      o.SetVtxBoundaryInterpolation(Osd::Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
      break;
    case cage::BoundaryInterpolation::EdgeAndCorner:
      o.SetVtxBoundaryInterpolation(Osd::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
      break;
  }
  o.SetCreasingMethod(cage.creaseMethod.value_or(cage::CreaseMethod::Uniform) == cage::CreaseMethod::Chaikin
                          ? Osd::Sdc::Options::CREASE_CHAIKIN
                          : Osd::Sdc::Options::CREASE_UNIFORM);
  o.SetTriangleSubdivision(cage.triangleSubdivision.value_or(cage::TriangleSubdivision::CatmullClark) ==
                                   cage::TriangleSubdivision::Smooth
                               ? Osd::Sdc::Options::TRI_SUB_SMOOTH
                               : Osd::Sdc::Options::TRI_SUB_CATMARK);
  // Face-varying data is not refined here; the setting only has to be valid.
  o.SetFVarLinearInterpolation(Osd::Sdc::Options::FVAR_LINEAR_ALL);
  return o;
}

std::unique_ptr<TopologyRefiner> makeTopologyRefiner(const cage::Cage& cage) {
  // OpenSubdiv indexes without checking, so everything it will read is checked
  // here first: a bad index must be an InputError, never a crash.
  const int nv = cage.vertexCount();
  const int nf = cage.faceCount();
  if (nv == 0 || nf == 0) fail("the cage has no faces");
  std::size_t total = 0;
  for (int f = 0; f < nf; ++f) {
    const int n = cage.faceVertexCounts[f];
    if (n < 3) fail("face " + std::to_string(f) + " has " + std::to_string(n) + " vertices (need 3 or more)");
    if (cage.scheme == cage::Scheme::Loop && n != 3)
      fail("Loop subdivision needs triangles; face " + std::to_string(f) + " has " + std::to_string(n) + " vertices");
    total += static_cast<std::size_t>(n);
  }
  if (total != cage.faceVertexIndices.size())
    fail("face vertex counts sum to " + std::to_string(total) + " but " +
         std::to_string(cage.faceVertexIndices.size()) + " indices are given");
  for (int idx : cage.faceVertexIndices)
    if (idx < 0 || idx >= nv)
      fail("face vertex index " + std::to_string(idx) + " out of range (0.." + std::to_string(nv - 1) + ")");

  std::vector<int> creasePairs;
  std::vector<float> creaseWeights;
  for (const cage::EdgeCrease& c : cage.creases) {
    if (c.v0 < 0 || c.v0 >= nv || c.v1 < 0 || c.v1 >= nv)
      fail("crease vertex out of range: " + std::to_string(c.v0) + " " + std::to_string(c.v1));
    if (!std::isfinite(c.sharpness) || c.sharpness < 0.0f)
      fail("crease " + std::to_string(c.v0) + " " + std::to_string(c.v1) + " has invalid sharpness");
    creasePairs.push_back(c.v0);
    creasePairs.push_back(c.v1);
    creaseWeights.push_back(c.sharpness);
  }
  std::vector<int> cornerVerts;
  std::vector<float> cornerWeights;
  for (const cage::VertexCorner& c : cage.corners) {
    if (c.vertex < 0 || c.vertex >= nv) fail("corner vertex " + std::to_string(c.vertex) + " out of range");
    if (!std::isfinite(c.sharpness) || c.sharpness < 0.0f)
      fail("corner " + std::to_string(c.vertex) + " has invalid sharpness");
    cornerVerts.push_back(c.vertex);
    cornerWeights.push_back(c.sharpness);
  }
  for (int h : cage.holes)
    if (h < 0 || h >= nf) fail("hole face " + std::to_string(h) + " out of range (0.." + std::to_string(nf - 1) + ")");

  TopologyDescriptor desc;
  desc.numVertices = nv;
  desc.numFaces = nf;
  desc.numVertsPerFace = cage.faceVertexCounts.data();
  desc.vertIndicesPerFace = cage.faceVertexIndices.data();
  desc.numCreases = static_cast<int>(creaseWeights.size());
  desc.creaseVertexIndexPairs = creasePairs.data();
  desc.creaseWeights = creaseWeights.data();
  desc.numCorners = static_cast<int>(cornerWeights.size());
  desc.cornerVertexIndices = cornerVerts.data();
  desc.cornerWeights = cornerWeights.data();
  desc.numHoles = static_cast<int>(cage.holes.size());
  desc.holeIndices = cage.holes.data();

  installCallbacksOnce();
  t_osdMessage.clear();
  TopologyRefinerFactory<TopologyDescriptor>::Options options(sdcScheme(cage.scheme), sdcOptions(cage));
  std::unique_ptr<TopologyRefiner> refiner(TopologyRefinerFactory<TopologyDescriptor>::Create(desc, options));
  if (!refiner)
    fail("OpenSubdiv refused the cage: " + (t_osdMessage.empty() ? std::string("no reason given") : t_osdMessage));
  t_osdMessage.clear();

  // OpenSubdiv only warns about a crease on a vertex pair that is not an edge
  // and then ignores it; a tag that silently does nothing is a wrong answer.
  const auto& base = refiner->GetLevel(0);
  for (const cage::EdgeCrease& c : cage.creases)
    if (base.FindEdge(c.v0, c.v1) == Osd::Far::INDEX_INVALID)
      fail("crease " + std::to_string(c.v0) + " " + std::to_string(c.v1) + " is not an edge of the cage");
  return refiner;
}

}  // namespace squashpose::subdiv::detail
