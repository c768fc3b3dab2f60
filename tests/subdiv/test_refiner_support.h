#pragma once
// Shared by the test_refiner_* suites: the cages they run on, and a reference
// built directly on OpenSubdiv (TopologyRefiner from the cage written here
// again, Bfr for limit points, PrimvarRefiner for refined points), so the
// library's own tables are checked against an independent code path.
#include <gtest/gtest.h>

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "cage/cage.h"
#include "cage/cage_io.h"
#include "support/regression_shapes.h"

namespace squashpose::test {

namespace Osd = OpenSubdiv::OPENSUBDIV_VERSION;

/// A cage by name and file; loaded when a test runs, not when tests are
/// registered (ctest starts one process per test).
struct NamedCage {
  std::string name;
  std::string path;
  cage::Scheme scheme = cage::Scheme::CatmullClark;
  cage::Cage load() const { return cage::loadCage(path, scheme); }
};

/// For GoogleTest's names of parameterised tests (ctest lists them by this).
inline void PrintTo(const NamedCage& cage, std::ostream* out) { *out << cage.name; }

/// The bundled asset cages (tri_cage as Loop and as Catmull-Clark).
inline std::vector<NamedCage> assetCages() {
  std::vector<NamedCage> out;
  const std::string dir = std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/cages/";
  struct E {
    const char* file;
    cage::Scheme scheme;
    const char* name;
  };
  const E entries[] = {{"ball.obj", cage::Scheme::CatmullClark, "ball"},
                       {"creased_box.obj", cage::Scheme::CatmullClark, "creased_box"},
                       {"open_cage.obj", cage::Scheme::CatmullClark, "open_cage"},
                       {"tri_cage.obj", cage::Scheme::Loop, "tri_cage"},
                       {"tri_cage.obj", cage::Scheme::CatmullClark, "tri_cage_catmark"}};
  for (const E& e : entries) {
    if (!std::filesystem::exists(dir + e.file)) continue;
    out.push_back({e.name, dir + e.file, e.scheme});
  }
  return out;
}

/// Every regression shape the loader accepts.
inline std::vector<NamedCage> regressionCages() {
  std::vector<NamedCage> out;
  for (const RegressionShape& s : regressionShapes()) {
    if (!s.loadable) continue;
    out.push_back({s.name, s.path, s.scheme});
  }
  return out;
}

inline std::vector<NamedCage> allCages() {
  auto a = assetCages();
  auto r = regressionCages();
  a.insert(a.end(), r.begin(), r.end());
  return a;
}

inline double bboxSize(const cage::Points3d& p) { return (p.colwise().maxCoeff() - p.colwise().minCoeff()).norm(); }

/// An independent conversion of the cage to OpenSubdiv (not the library's).
inline std::unique_ptr<Osd::Far::TopologyRefiner> referenceRefiner(const cage::Cage& c) {
  using namespace Osd;
  Sdc::Options so;
  const auto b = c.boundaryOrDefault();
  so.SetVtxBoundaryInterpolation(b == cage::BoundaryInterpolation::None ? Sdc::Options::VTX_BOUNDARY_NONE
                                 : b == cage::BoundaryInterpolation::EdgeOnly
                                     ? Sdc::Options::VTX_BOUNDARY_EDGE_ONLY
                                     : Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  if (c.creaseMethod && *c.creaseMethod == cage::CreaseMethod::Chaikin)
    so.SetCreasingMethod(Sdc::Options::CREASE_CHAIKIN);
  if (c.triangleSubdivision && *c.triangleSubdivision == cage::TriangleSubdivision::Smooth)
    so.SetTriangleSubdivision(Sdc::Options::TRI_SUB_SMOOTH);
  const Sdc::SchemeType scheme = c.scheme == cage::Scheme::Loop       ? Sdc::SCHEME_LOOP
                                 : c.scheme == cage::Scheme::Bilinear ? Sdc::SCHEME_BILINEAR
                                                                      : Sdc::SCHEME_CATMARK;
  std::vector<int> pairs;
  std::vector<float> cw;
  for (const auto& e : c.creases) pairs.push_back(e.v0), pairs.push_back(e.v1), cw.push_back(e.sharpness);
  std::vector<int> corners;
  std::vector<float> kw;
  for (const auto& k : c.corners) corners.push_back(k.vertex), kw.push_back(k.sharpness);
  Far::TopologyDescriptor d;
  d.numVertices = c.vertexCount();
  d.numFaces = c.faceCount();
  d.numVertsPerFace = c.faceVertexCounts.data();
  d.vertIndicesPerFace = c.faceVertexIndices.data();
  d.numCreases = static_cast<int>(cw.size());
  d.creaseVertexIndexPairs = pairs.data();
  d.creaseWeights = cw.data();
  d.numCorners = static_cast<int>(kw.size());
  d.cornerVertexIndices = corners.data();
  d.cornerWeights = kw.data();
  d.numHoles = static_cast<int>(c.holes.size());
  d.holeIndices = c.holes.data();
  return std::unique_ptr<Far::TopologyRefiner>(Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create(
      d, Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Options(scheme, so)));
}

/// Level-L refined positions by OpenSubdiv's PrimvarRefiner, in double.
inline cage::Points3d referenceRefined(const cage::Cage& c, const cage::Points3d& pos, int level) {
  using namespace Osd;
  auto r = referenceRefiner(c);
  r->RefineUniform(Far::TopologyRefiner::UniformOptions(level));
  struct V {
    double p[3];
    void Clear() { p[0] = p[1] = p[2] = 0; }
    void AddWithWeight(const V& s, double w) {
      for (int k = 0; k < 3; ++k) p[k] += w * s.p[k];
    }
  };
  std::vector<V> cur(pos.rows());
  for (Eigen::Index i = 0; i < pos.rows(); ++i) cur[i] = {{pos(i, 0), pos(i, 1), pos(i, 2)}};
  Far::PrimvarRefinerReal<double> pr(*r);
  for (int l = 1; l <= level; ++l) {
    std::vector<V> next(r->GetLevel(l).GetNumVertices());
    V* src = cur.data();
    V* dst = next.data();
    pr.Interpolate(l, src, dst);
    cur.swap(next);
  }
  cage::Points3d out(static_cast<Eigen::Index>(cur.size()), 3);
  for (std::size_t i = 0; i < cur.size(); ++i)
    for (int k = 0; k < 3; ++k) out(static_cast<Eigen::Index>(i), k) = cur[i].p[k];
  return out;
}

/// Limit evaluation by Bfr at the given approximation level.
class BfrReference {
 public:
  /// The limit surface of `c`'s topology with the vertices at `pos`.
  BfrReference(const cage::Cage& c, int approxLevel, cage::Points3d pos)
      : refiner_(referenceRefiner(c)), positions_(std::move(pos)) {
    Osd::Bfr::RefinerSurfaceFactory<>::Options o;
    o.SetApproxLevelSmooth(approxLevel);
    o.SetApproxLevelSharp(approxLevel);
    // OpenSubdiv 3.5 shares cached irregular patches between faces around
    // valence-2 interior vertices wrongly (fixed upstream in PR #1353: memory
    // overwrites or a wrong limit surface); every face builds its own here.
    o.EnableCaching(false);
    factory_ = std::make_unique<Osd::Bfr::RefinerSurfaceFactory<>>(*refiner_, o);
  }
  /// False if the face has no limit surface. regular: Bfr's surface is one
  /// regular patch (exact), otherwise an approximation. A face's surface and
  /// patch points are built on its first evaluation and kept: the checks
  /// evaluate each face many times, and a face around a valence-360 pole
  /// takes long to build.
  bool evaluate(int face, double u, double v, double p[3], double n[3], bool* regular) const {
    const FaceSurface* f = faceSurface(face);
    if (!f) return false;
    const double uv[2] = {u, v};
    double du[3], dv[3];
    f->surface.Evaluate(uv, f->patch.data(), Osd::Bfr::Surface<double>::PointDescriptor(3), p, du, dv);
    n[0] = du[1] * dv[2] - du[2] * dv[1];
    n[1] = du[2] * dv[0] - du[0] * dv[2];
    n[2] = du[0] * dv[1] - du[1] * dv[0];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k) n[k] = len > 0 ? n[k] / len : 0.0;
    *regular = f->surface.IsRegular();
    return true;
  }
  /// A face's parametrisation, for drawing random samples.
  Osd::Bfr::Parameterization parameterization(int face) const {
    return Osd::Bfr::Parameterization(refiner_->GetSchemeType(), refiner_->GetLevel(0).GetFaceVertices(face).size());
  }

 private:
  struct FaceSurface {
    Osd::Bfr::Surface<double> surface;
    std::vector<double> patch;
  };
  /// The face's surface, or null where it has none.
  const FaceSurface* faceSurface(int face) const {
    auto [it, inserted] = faces_.try_emplace(face);
    if (inserted) {
      auto built = std::make_unique<FaceSurface>();
      if (factory_->InitVertexSurface<double>(face, &built->surface)) {
        built->patch.resize(static_cast<std::size_t>(built->surface.GetNumPatchPoints()) * 3);
        built->surface.PreparePatchPoints(positions_.data(), Osd::Bfr::Surface<double>::PointDescriptor(3),
                                          built->patch.data(), Osd::Bfr::Surface<double>::PointDescriptor(3));
        it->second = std::move(built);
      }
    }
    return it->second.get();
  }

  std::unique_ptr<Osd::Far::TopologyRefiner> refiner_;
  std::unique_ptr<Osd::Bfr::RefinerSurfaceFactory<>> factory_;
  cage::Points3d positions_;
  mutable std::map<int, std::unique_ptr<FaceSurface>> faces_;
};

inline double angleBetween(const double a[3], const double b[3]) {
  const double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2], cz = a[0] * b[1] - a[1] * b[0];
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), d);
}

}  // namespace squashpose::test
