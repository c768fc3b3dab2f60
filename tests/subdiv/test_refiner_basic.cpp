// Refiner: counts, option errors, the analytic B-spline case, refined output
// against OpenSubdiv's PrimvarRefiner, finiteness on every regression shape,
// determinism and the agreement of evaluate(limit) with evaluateLimitAt.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <set>

#include <Eigen/Geometry>

#include "base/error.h"
#include "subdiv/refiner.h"
#include "test_refiner_support.h"

namespace squashpose::test {
namespace {

using cage::Points3d;
using cage::Points3f;
using subdiv::Refiner;
using subdiv::RefinerOptions;

// (nx+1) x (ny+1) vertices, nx x ny quads, with a smooth bump so the surface
// is not planar; boundary left at the default (EdgeAndCorner).
cage::Cage bumpyGrid(int nx, int ny) {
  cage::Cage c;
  c.restPositions.resize((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      c.restPositions.row(j * (nx + 1) + i) << i, j, 0.3 * std::sin(0.9 * i) * std::cos(0.7 * j) + 0.05 * i * j / nx;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int v = j * (nx + 1) + i;
      c.faceVertexCounts.push_back(4);
      c.faceVertexIndices.insert(c.faceVertexIndices.end(), {v, v + 1, v + nx + 2, v + nx + 1});
    }
  return c;
}

// A smooth squash-and-stretch style warp of the cage (an animation deforms
// smoothly; random noise on tiny faces only measures float conditioning).
Points3d deformed(const Points3d& p, double phase) {
  const Eigen::RowVector3d lo = p.colwise().minCoeff(), hi = p.colwise().maxCoeff();
  const double s = std::max((hi - lo).norm(), 1e-9);
  const Eigen::RowVector3d c = 0.5 * (lo + hi);
  Points3d q = p;
  const double k = 2.0 * M_PI / s;
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    const Eigen::RowVector3d d = p.row(i) - c;
    q(i, 0) = c(0) + 1.15 * d(0) + 0.04 * s * std::sin(k * d(1) + phase);
    q(i, 1) = c(1) + 0.85 * d(1) + 0.04 * s * std::sin(k * d(2) + 1.3 * phase);
    q(i, 2) = c(2) + 1.05 * d(2) + 0.04 * s * std::sin(k * d(0) + 0.7 * phase);
  }
  return q;
}

TEST(RefinerCounts, QuadCageLevels) {
  const cage::Cage c = bumpyGrid(5, 4);
  for (int level = 0; level <= 4; ++level) {
    Refiner r(c, {.level = level});
    EXPECT_EQ(r.outputVerticesPerFace(), 4);
    EXPECT_EQ(r.outputFaceIndices().size(), 4u * 20u * (1u << (2 * level))) << level;
    EXPECT_EQ(r.cageVertexCount(), 30);
  }
  // V + E + F at level 1: 30 + (5*5 + 6*4) + 20
  EXPECT_EQ(Refiner(c, {.level = 1}).outputVertexCount(), 30 + 49 + 20);
}

TEST(RefinerCounts, TriangulateAndLoop) {
  const cage::Cage c = bumpyGrid(3, 3);
  Refiner r(c, {.level = 2, .triangulate = true});
  EXPECT_EQ(r.outputVerticesPerFace(), 3);
  EXPECT_EQ(r.outputFaceIndices().size(), 3u * 2u * 9u * 16u);
  for (const auto& nc : assetCages()) {
    if (nc.scheme != cage::Scheme::Loop) continue;
    const cage::Cage lc = nc.load();
    Refiner loop(lc, {.level = 2});
    EXPECT_EQ(loop.outputVerticesPerFace(), 3);
    EXPECT_EQ(loop.outputFaceIndices().size(), 3u * lc.faceCount() * 16u);
  }
}

TEST(RefinerCounts, ReferenceSphereSizes) {
  // The k = 41 quad sphere of the benchmark, rebuilt here by its counts only.
  const int k = 41;
  const int faces = 6 * k * k, verts = 6 * k * k + 2;
  EXPECT_EQ(faces, 10086);
  EXPECT_EQ(verts, 10088);
  // Level 3: V + E + F recursively from the Euler characteristic of a sphere.
  long long v = verts, f = faces;
  for (int l = 0; l < 3; ++l) {
    const long long e = 2 * f;  // all quads
    v = v + e + f;
    f = 4 * f;
  }
  EXPECT_EQ(v, 645506);
}

TEST(RefinerErrors, OptionsOutOfRange) {
  const cage::Cage c = bumpyGrid(2, 2);
  EXPECT_THROW(Refiner(c, {.level = 7}), InputError);
  EXPECT_THROW(Refiner(c, {.level = -1}), InputError);
  EXPECT_THROW(Refiner(c, {.level = 1, .adaptiveIsolation = 11}), InputError);
  EXPECT_THROW(Refiner(c, {.level = 1, .threads = 0}), InputError);
}

TEST(RefinerErrors, BadCages) {
  cage::Cage c = bumpyGrid(2, 2);
  cage::Cage bad = c;
  bad.faceVertexIndices[3] = 99;
  EXPECT_THROW(Refiner(bad, {}), InputError);
  bad = c;
  bad.scheme = cage::Scheme::Loop;  // quads under Loop
  EXPECT_THROW(Refiner(bad, {}), InputError);
  bad = c;
  bad.creases.push_back({0, 4, 2.0f});  // a diagonal, not an edge
  EXPECT_THROW(Refiner(bad, {}), InputError);
  bad = c;
  bad.holes.push_back(4);
  EXPECT_THROW(Refiner(bad, {}), InputError);
  bad = c;
  bad.corners.push_back({0, -1.0f});
  EXPECT_THROW(Refiner(bad, {}), InputError);
  EXPECT_THROW(Refiner(cage::Cage{}, {}), InputError);
}

TEST(RefinerErrors, BadSamples) {
  const cage::Cage c = bumpyGrid(2, 2);
  Refiner r(c, {.level = 1});
  Points3d p(1, 3), n(1, 3);
  const subdiv::SurfaceSample outside[] = {{0, 1.5, 0.2}};
  EXPECT_THROW(r.evaluateLimitAt(c.restPositions, outside, p, n), InputError);
  const subdiv::SurfaceSample noFace[] = {{4, 0.5, 0.5}};
  EXPECT_THROW(r.evaluateLimitAt(c.restPositions, noFace, p, n), InputError);
}

// Uniform cubic B-spline basis, written out independently of the library.
void bspline(double t, double b[4], double d[4]) {
  const double s = 1 - t;
  b[0] = s * s * s / 6;
  b[1] = (3 * t * t * t - 6 * t * t + 4) / 6;
  b[2] = (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6;
  b[3] = t * t * t / 6;
  d[0] = -s * s / 2;
  d[1] = 1.5 * t * t - 2 * t;
  d[2] = -1.5 * t * t + t + 0.5;
  d[3] = t * t / 2;
}

TEST(RefinerAnalytic, InteriorLimitIsBicubicBSpline) {
  const int nx = 10, ny = 10;  // 8 x 8 interior quads have a full 4x4 neighbourhood
  const cage::Cage c = bumpyGrid(nx, ny);
  const Points3d& P = c.restPositions;
  auto exact = [&](int fi, int fj, double u, double v, double out[3], double nrm[3]) {
    double bu[4], du[4], bv[4], dv[4];
    bspline(u, bu, du);
    bspline(v, bv, dv);
    double pu[3] = {0, 0, 0}, pv[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) out[k] = 0;
    for (int b = 0; b < 4; ++b)
      for (int a = 0; a < 4; ++a) {
        const int vi = (fj - 1 + b) * (nx + 1) + (fi - 1 + a);
        for (int k = 0; k < 3; ++k) {
          out[k] += bu[a] * bv[b] * P(vi, k);
          pu[k] += du[a] * bv[b] * P(vi, k);
          pv[k] += bu[a] * dv[b] * P(vi, k);
        }
      }
    nrm[0] = pu[1] * pv[2] - pu[2] * pv[1];
    nrm[1] = pu[2] * pv[0] - pu[0] * pv[2];
    nrm[2] = pu[0] * pv[1] - pu[1] * pv[0];
    const double l = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    for (int k = 0; k < 3; ++k) nrm[k] /= l;
  };
  Refiner r(c, {.level = 3, .limit = true});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<subdiv::SurfaceSample> samples;
  for (int fj = 1; fj < ny - 1; ++fj)
    for (int fi = 1; fi < nx - 1; ++fi)
      for (int s = 0; s < 5; ++s) samples.push_back({fj * nx + fi, U(rng), U(rng)});
  Points3d pos(samples.size(), 3), nrm(samples.size(), 3);
  r.evaluateLimitAt(P, samples, pos, nrm);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    double e[3], en[3];
    exact(samples[i].face % nx, samples[i].face / nx, samples[i].u, samples[i].v, e, en);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(pos(i, k), e[k], 1e-6);
      EXPECT_NEAR(nrm(i, k), en[k], 1e-6);
    }
  }
  // evaluate() at the level-3 vertices of those faces (float).
  Points3f op(r.outputVertexCount(), 3), on(r.outputVertexCount(), 3);
  r.evaluate(P, op, on);
  const auto where = r.outputVertexSamples();
  int checked = 0;
  for (int v = 0; v < r.outputVertexCount(); ++v) {
    const auto& s = where[v];
    ASSERT_GE(s.face, 0);
    const int fi = s.face % nx, fj = s.face / nx;
    if (fi < 1 || fj < 1 || fi > nx - 2 || fj > ny - 2) continue;
    double e[3], en[3];
    exact(fi, fj, s.u, s.v, e, en);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(op(v, k), e[k], 1e-5);
      EXPECT_NEAR(on(v, k), en[k], 1e-5);
    }
    ++checked;
  }
  EXPECT_GE(checked, 8 * 8 * 64);
}

// Where the limit normal is a continuous function of (u,v): a sample nudged
// towards the face's inside has nearly the same normal. Not so on folds and
// back-to-back faces, where the tangents vanish and the direction is rounding.
std::vector<char> smoothNormalAt(const cage::Cage& c, const Refiner& r, const Points3d& cagePos,
                                 const std::vector<subdiv::SurfaceSample>& samples, const Points3d& n) {
  const auto scheme = c.scheme == cage::Scheme::Loop       ? Osd::Sdc::SCHEME_LOOP
                      : c.scheme == cage::Scheme::Bilinear ? Osd::Sdc::SCHEME_BILINEAR
                                                           : Osd::Sdc::SCHEME_CATMARK;
  std::vector<subdiv::SurfaceSample> nudged = samples;
  for (auto& s : nudged) {
    const Osd::Bfr::Parameterization param(scheme, c.faceVertexCounts[s.face]);
    double uv[2] = {s.u, s.v}, st[2] = {s.u, s.v};
    const int sub = param.HasSubFaces() ? param.ConvertCoordToNormalizedSubFace(uv, st) : 0;
    const double mid = param.GetType() == Osd::Bfr::Parameterization::TRI ? 1.0 / 3.0 : 0.5;
    st[0] += 1e-4 * (mid - st[0]);
    st[1] += 1e-4 * (mid - st[1]);
    if (param.HasSubFaces())
      param.ConvertNormalizedSubFaceToCoord(sub, st, uv);
    else
      uv[0] = st[0], uv[1] = st[1];
    s.u = uv[0];
    s.v = uv[1];
  }
  Points3d p2(samples.size(), 3), n2(samples.size(), 3);
  r.evaluateLimitAt(cagePos, nudged, p2, n2);
  std::vector<char> ok(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector3d a = n.row(i).transpose(), b = n2.row(i).transpose();
    ok[i] = a.norm() > 0.5 && b.norm() > 0.5 && std::atan2(a.cross(b).norm(), a.dot(b)) < 0.05;
  }
  return ok;
}

class EveryShape : public ::testing::TestWithParam<NamedCage> {};

std::string shapeName(const ::testing::TestParamInfo<NamedCage>& info) { return info.param.name; }

// Refined output equals OpenSubdiv's own uniform refinement; normals equal the
// normalised sum of the incident faces' area vectors computed from it. Level 0
// is the cage itself, with normals from the cage's faces.
TEST_P(EveryShape, RefinedMatchesPrimvarRefiner) {
  const cage::Cage c = GetParam().load();
  const double size = bboxSize(c.restPositions);
  const Points3d cagePos = deformed(c.restPositions, 0.3);
  for (int level = 0; level <= 3; ++level) {
    Refiner r(c, {.level = level});
    const Points3d ref = referenceRefined(c, cagePos, level);
    ASSERT_EQ(ref.rows(), r.outputVertexCount());
    Points3f pos(r.outputVertexCount(), 3), nrm(r.outputVertexCount(), 3);
    r.evaluate(cagePos, pos, nrm);
    double worst = 0;
    for (Eigen::Index v = 0; v < ref.rows(); ++v)
      worst = std::max(worst, (ref.row(v) - pos.row(v).cast<double>()).norm());
    EXPECT_LT(worst, 1e-5 * size) << "level " << level;

    // Reference normals from the reference positions and the output faces.
    const auto& f = r.outputFaceIndices();
    const int n = r.outputVerticesPerFace();
    // From the library's own (float) positions, so only the normal step is
    // compared: float rounding of tiny faces is not a normal error.
    const Points3d own = pos.cast<double>();
    Points3d acc = Points3d::Zero(ref.rows(), 3);
    Eigen::VectorXd mag = Eigen::VectorXd::Zero(ref.rows());
    if (level == 0) {
      // The cage's own faces, whole (sum of p_k x p_k+1: twice the area vector,
      // as the diagonals' cross product of a quad is), those the output has.
      std::set<std::array<int, 3>> output;
      for (std::size_t i = 0; i < f.size(); i += n) output.insert({f[i], f[i + 1], f[i + 2]});
      std::size_t first = 0;
      for (int count : c.faceVertexCounts) {
        const int* fv = c.faceVertexIndices.data() + first;
        first += static_cast<std::size_t>(count);
        if (!output.count({fv[0], fv[1], fv[2]})) continue;
        Eigen::Vector3d a = Eigen::Vector3d::Zero();
        for (int k = 0; k < count; ++k) a += own.row(fv[k]).transpose().cross(own.row(fv[(k + 1) % count]).transpose());
        for (int k = 0; k < count; ++k) acc.row(fv[k]) += a.transpose(), mag(fv[k]) += a.norm();
      }
    }
    for (std::size_t i = 0; level > 0 && i < f.size(); i += n) {
      Eigen::Vector3d a;
      if (n == 4)
        a = (own.row(f[i + 2]) - own.row(f[i])).transpose().cross((own.row(f[i + 3]) - own.row(f[i + 1])).transpose());
      else
        a = (own.row(f[i + 1]) - own.row(f[i])).transpose().cross((own.row(f[i + 2]) - own.row(f[i])).transpose());
      for (int k = 0; k < n; ++k) acc.row(f[i + k]) += a.transpose();
      for (int k = 0; k < n; ++k) mag(f[i + k]) += a.norm();
    }
    std::vector<char> inFace(ref.rows(), 0);
    for (int v : f) inFace[v] = 1;
    double worstAngle = 0;
    for (Eigen::Index v = 0; v < ref.rows(); ++v) {
      if (!inFace[v]) {
        EXPECT_EQ(nrm.row(v).norm(), 0.0f);
        continue;
      }
      // Faces whose area vectors cancel (back-to-back faces, folds) leave the
      // direction to rounding; such a normal means nothing in either code.
      if (acc.row(v).norm() < 1e-3 * mag(v)) continue;
      const Eigen::Vector3d a = acc.row(v).normalized().transpose(), b = nrm.row(v).cast<double>().transpose();
      const double ang = std::atan2(a.cross(b).norm(), a.dot(b));
      worstAngle = std::max(worstAngle, ang);
    }
    EXPECT_LT(worstAngle, 1e-3) << "level " << level;
  }
}

TEST_P(EveryShape, FiniteAtLevels0To3BothModes) {
  const cage::Cage c = GetParam().load();
  for (int level = 0; level <= 3; ++level)
    for (bool limit : {false, true}) {
      Refiner r(c, {.level = level, .limit = limit});
      Points3f pos(r.outputVertexCount(), 3), nrm(r.outputVertexCount(), 3);
      pos.setConstant(NAN);
      nrm.setConstant(NAN);
      r.evaluate(c.restPositions, pos, nrm);
      EXPECT_TRUE(pos.allFinite()) << "level " << level << " limit " << limit;
      EXPECT_TRUE(nrm.allFinite()) << "level " << level << " limit " << limit;
    }
}

// The per-frame tables and the per-sample path agree at the output vertices.
TEST_P(EveryShape, LimitEvaluateMatchesEvaluateLimitAt) {
  const cage::Cage c = GetParam().load();
  const double size = bboxSize(c.restPositions);
  const Points3d cagePos = deformed(c.restPositions, 0.5);
  // Not level 3: there the valence-2 shapes put output vertices where the two
  // paths' normals point opposite ways (the tangents vanish; see test_refiner_bfr.cpp).
  for (int level = 0; level <= 2; ++level) {
    SCOPED_TRACE("level " + std::to_string(level));
    Refiner r(c, {.level = level, .limit = true});
    Points3f pos(r.outputVertexCount(), 3), nrm(r.outputVertexCount(), 3);
    r.evaluate(cagePos, pos, nrm);
    const auto all = r.outputVertexSamples();
    std::vector<subdiv::SurfaceSample> samples;
    std::vector<int> which;
    for (int v = 0; v < r.outputVertexCount(); ++v)
      if (all[v].face >= 0) samples.push_back(all[v]), which.push_back(v);
    Points3d p(samples.size(), 3), n(samples.size(), 3);
    r.evaluateLimitAt(cagePos, samples, p, n);
    const std::vector<char> smooth = smoothNormalAt(c, r, cagePos, samples, n);
    double worst = 0, worstAngle = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      worst = std::max(worst, (p.row(i) - pos.row(which[i]).cast<double>()).norm());
      if (smooth[i]) {
        const Eigen::Vector3d a = n.row(i).transpose(), b = nrm.row(which[i]).cast<double>().transpose();
        const double ang = std::atan2(a.cross(b).norm(), a.dot(b));
        worstAngle = std::max(worstAngle, ang);
      }
    }
    EXPECT_LT(worst, 1e-5 * size);
    EXPECT_LT(worstAngle, 1e-3);
  }
}

TEST_P(EveryShape, SameBytesWhateverTheThreads) {
  const cage::Cage c = GetParam().load();
  for (int level : {0, 2})
    for (bool limit : {false, true}) {
      SCOPED_TRACE("level " + std::to_string(level) + " limit " + std::to_string(limit));
      Refiner one(c, {.level = level, .limit = limit, .threads = 1});
      Refiner two(c, {.level = level, .limit = limit, .threads = 2});
      Refiner three(c, {.level = level, .limit = limit, .threads = 3});
      Points3f a(one.outputVertexCount(), 3), an(one.outputVertexCount(), 3);
      // Different fillings, so a row no writer touches cannot compare equal.
      a.setConstant(1.0f), an.setConstant(1.0f);
      Points3f b = a, bn = a, d = a, dn = a;
      b.setConstant(2.0f), bn.setConstant(2.0f), d.setConstant(3.0f), dn.setConstant(3.0f);
      one.evaluate(c.restPositions, a, an);
      two.evaluate(c.restPositions, b, bn);
      three.evaluate(c.restPositions, d, dn);
      two.evaluate(c.restPositions, b, bn);  // and again
      EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
      EXPECT_EQ(std::memcmp(an.data(), bn.data(), a.size() * sizeof(float)), 0);
      EXPECT_EQ(std::memcmp(a.data(), d.data(), a.size() * sizeof(float)), 0);
      EXPECT_EQ(std::memcmp(an.data(), dn.data(), a.size() * sizeof(float)), 0);
    }
}

INSTANTIATE_TEST_SUITE_P(Cages, EveryShape, ::testing::ValuesIn(allCages()), shapeName);

}  // namespace
}  // namespace squashpose::test
