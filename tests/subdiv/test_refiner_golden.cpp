// Golden limit positions and normals of every asset cage, so a change in the
// limit surface (a new OpenSubdiv, a change in the tables) shows up as a diff.
//
// Files: tests/golden/refiner_limit_<asset>.csv, one row per sample:
//   face,u,v,px,py,pz,nx,ny,nz   (rest positions, isolation 6, %.17g)
// Regenerate (after checking that the change is intended):
//   scripts/regenerate-golden-refiner [build-dir]
// which runs this test with GOLDEN_REGENERATE=1.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>

#include "subdiv/refiner.h"
#include "test_refiner_support.h"

namespace squashpose::test {
namespace {

using cage::Points3d;

std::string goldenPath(const std::string& name) {
  return std::string(SQUASHPOSE_SOURCE_DIR) + "/tests/golden/refiner_limit_" + name + ".csv";
}

// Fixed samples inside every face: corners carry the irregular vertices, the
// interior points the smooth surface.
std::vector<subdiv::SurfaceSample> goldenSamples(const cage::Cage& c) {
  std::vector<subdiv::SurfaceSample> s;
  for (int f = 0; f < c.faceCount(); ++f) {
    const int n = c.faceVertexCounts[f];
    if (n == 3 && c.scheme == cage::Scheme::Loop) {
      for (auto uv : {std::pair{0.0, 0.0}, {0.2, 0.3}, {0.5, 0.25}}) s.push_back({f, uv.first, uv.second});
    } else if (n == 4) {
      for (auto uv : {std::pair{0.0, 0.0}, {0.25, 0.25}, {0.5, 0.5}, {0.8, 0.1}}) s.push_back({f, uv.first, uv.second});
    } else {
      // An n-gon is tiled into quad sub-faces; place points through Bfr's map.
      const Osd::Bfr::Parameterization param(
          c.scheme == cage::Scheme::Bilinear ? Osd::Sdc::SCHEME_BILINEAR : Osd::Sdc::SCHEME_CATMARK, n);
      for (auto [sub, a, b] : {std::tuple{0, 0.0, 0.0}, {0, 0.3, 0.6}, {n - 1, 0.5, 0.5}}) {
        const double st[2] = {a, b};
        double uv[2];
        param.ConvertNormalizedSubFaceToCoord(sub, st, uv);
        s.push_back({f, uv[0], uv[1]});
      }
    }
  }
  return s;
}

class Golden : public ::testing::TestWithParam<NamedCage> {};

std::string shapeName(const ::testing::TestParamInfo<NamedCage>& info) { return info.param.name; }

TEST_P(Golden, LimitPositionsAndNormals) {
  const cage::Cage c = GetParam().load();
  subdiv::Refiner r(c, {.level = 1, .limit = true, .adaptiveIsolation = 6});
  const auto samples = goldenSamples(c);
  Points3d p(samples.size(), 3), n(samples.size(), 3);
  r.evaluateLimitAt(c.restPositions, samples, p, n);
  const std::string path = goldenPath(GetParam().name);
  if (const char* regen = std::getenv("GOLDEN_REGENERATE"); regen && std::string(regen) == "1") {
    std::ofstream out(path + ".tmp");
    out << "face,u,v,px,py,pz,nx,ny,nz\n";
    char line[512];
    for (std::size_t i = 0; i < samples.size(); ++i) {
      std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", samples[i].face,
                    samples[i].u, samples[i].v, p(i, 0), p(i, 1), p(i, 2), n(i, 0), n(i, 1), n(i, 2));
      out << line;
    }
    out.close();
    ASSERT_TRUE(out) << "cannot write " << path;
    std::rename((path + ".tmp").c_str(), path.c_str());
    GTEST_SKIP() << "regenerated " << path;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in) << path << " is missing; see the header of this file to regenerate it";
  std::string line;
  std::getline(in, line);
  std::size_t i = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(i, samples.size()) << path << " has more rows than the cage has samples";
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 9u) << path << ":" << i + 2;
    ASSERT_EQ(static_cast<int>(v[0]), samples[i].face) << path << ":" << i + 2;
    ASSERT_DOUBLE_EQ(v[1], samples[i].u);
    ASSERT_DOUBLE_EQ(v[2], samples[i].v);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(p(i, k), v[3 + k], 1e-6) << path << ":" << i + 2;
      EXPECT_NEAR(n(i, k), v[6 + k], 1e-6) << path << ":" << i + 2;
    }
    ++i;
  }
  EXPECT_EQ(i, samples.size()) << path << " has fewer rows than the cage has samples";
}

INSTANTIATE_TEST_SUITE_P(Assets, Golden, ::testing::ValuesIn(assetCages()), shapeName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Golden);

}  // namespace
}  // namespace squashpose::test
