// Sample sets: the names --samples takes, and the sets made from a cage —
// checked against OpenSubdiv's Bfr parametrisation (every sample inside its
// face), the refiner's own float output (vertices:L), closed forms (grid
// points on quads and triangles) and counts per face.
#include <gtest/gtest.h>
#include <opensubdiv/bfr/parameterization.h>

#include <cmath>
#include <map>
#include <set>

#include "base/error.h"
#include "base/number_text.h"
#include "cage/cage_io.h"
#include "subdiv/refiner.h"
#include "regression/sample_file.h"
#include "regression/sample_sets.h"
#include "support/regression_shapes.h"

namespace squashpose::regression {
namespace {

namespace Bfr = OpenSubdiv::Bfr;
namespace Sdc = OpenSubdiv::Sdc;
using Kind = SampleSetSpec::Kind;

const std::string kCages = std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/cages/";
const std::string kShapes = std::string(SQUASHPOSE_SOURCE_DIR) + "/tests/data/opensubdiv-shapes/";

Sdc::SchemeType sdc(cage::Scheme s) {
  return s == cage::Scheme::Loop       ? Sdc::SCHEME_LOOP
         : s == cage::Scheme::Bilinear ? Sdc::SCHEME_BILINEAR
                                       : Sdc::SCHEME_CATMARK;
}

// Inside the face's domain as Bfr defines it: a sub-face's normalised
// coordinates in [0,1]², a triangle's u, v >= 0 and u + v <= 1, a quad's [0,1]².
bool insideFace(const cage::Cage& c, const SurfaceSample& s) {
  if (s.face < 0 || s.face >= c.faceCount()) return false;
  const Bfr::Parameterization p(sdc(c.scheme), c.faceVertexCounts[static_cast<std::size_t>(s.face)]);
  const double uv[2] = {s.u, s.v};
  double st[2] = {s.u, s.v};
  if (p.HasSubFaces()) {
    const int sub = p.ConvertCoordToNormalizedSubFace(uv, st);
    if (sub < 0 || sub >= p.GetFaceSize()) return false;
  } else if (p.GetType() == Bfr::Parameterization::TRI && s.u + s.v > 1.0) {
    return false;
  }
  return st[0] >= 0 && st[0] <= 1 && st[1] >= 0 && st[1] <= 1;
}

std::map<int, int> countPerFace(const std::vector<SurfaceSample>& samples) {
  std::map<int, int> counts;
  for (const SurfaceSample& s : samples) ++counts[s.face];
  return counts;
}

bool sameSamples(const std::vector<SurfaceSample>& a, const std::vector<SurfaceSample>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].face != b[i].face || a[i].u != b[i].u || a[i].v != b[i].v) return false;
  return true;
}

// Cages of every kind the sets must handle: quads, n-gons, triangles under
// Loop, holes, boundaries without limit surface, creases.
std::vector<std::pair<std::string, cage::Scheme>> variedCages() {
  using S = cage::Scheme;
  return {{kCages + "ball.obj", S::CatmullClark},
          {kCages + "creased_box.obj", S::CatmullClark},
          {kCages + "open_cage.obj", S::CatmullClark},
          {kCages + "tri_cage.obj", S::Loop},
          {kShapes + "catmark_nonquads.obj", S::CatmullClark},
          {kShapes + "catmark_hole_test1.obj", S::CatmullClark},
          {kShapes + "catmark_hole_test4.obj", S::CatmullClark},
          {kShapes + "catmark_edgenone.obj", S::CatmullClark},
          {kShapes + "loop_triangle_edgenone.obj", S::Loop},
          {kShapes + "bilinear_nonquads0.obj", S::Bilinear},
          {kShapes + "catmark_fan.obj", S::CatmullClark}};
}

TEST(SampleSetSpec, NamesGeneratedSetsAndFiles) {
  EXPECT_EQ(parseSampleSetSpec("vertices:3").kind, Kind::Vertices);
  EXPECT_EQ(parseSampleSetSpec("vertices:0").level, 0);
  EXPECT_EQ(parseSampleSetSpec("vertices:6").level, 6);
  EXPECT_EQ(parseSampleSetSpec("grid:1").grid, 1);
  const SampleSetSpec r = parseSampleSetSpec("random:1000:18446744073709551615");
  EXPECT_EQ(r.kind, Kind::Random);
  EXPECT_EQ(r.count, 1000);
  EXPECT_EQ(r.seed, 18446744073709551615ull);
  const SampleSetSpec f = parseSampleSetSpec("dir/s.csv");
  EXPECT_EQ(f.kind, Kind::File);
  EXPECT_EQ(f.path, "dir/s.csv");
  for (const char* text : {"vertices:2", "grid:7", "random:5:0", "s.csv"})
    EXPECT_EQ(specText(parseSampleSetSpec(text)), text);
}

TEST(SampleSetSpec, MalformedSetsAreInputErrorsSayingWhatIsExpected) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"vertices:7", "level L of 0..6"},
      {"vertices:-1", "level L of 0..6"},
      {"vertices", "vertices:L"},
      {"vertices:1:2", "vertices:L"},
      {"grid:0", "grid:N"},
      {"grid:1025", "1..1024"},
      {"grid:two", "grid:N"},
      {"grid:", "grid:N"},
      {"random:10", "random:K:SEED"},
      {"random:0:1", "random:K:SEED"},
      {"random:5:-1", "SEED >= 0"},
      {"random:50000001:1", "1..50000000"},
      {"random:5:1.5", "random:K:SEED"},
  };
  for (const auto& [text, expected] : bad) {
    SCOPED_TRACE(text);
    try {
      parseSampleSetSpec(text);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("samples '" + text + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

TEST(VertexSamples, AreWhereRefineLimitPutsTheVerticesAtEveryLevel) {
  for (const auto& [path, scheme] : variedCages()) {
    const cage::Cage c = cage::loadCage(path, scheme);
    for (int level = 0; level <= 3; ++level) {
      SCOPED_TRACE(path + " level " + std::to_string(level));
      const subdiv::Refiner refiner(c, {.level = level, .limit = true});
      cage::Points3f p(refiner.outputVertexCount(), 3), n(refiner.outputVertexCount(), 3);
      refiner.evaluate(c.restPositions, p, n);
      // The vertices refine writes that lie on an output face, in order.
      std::set<int> onFaces(refiner.outputFaceIndices().begin(), refiner.outputFaceIndices().end());
      const std::vector<SurfaceSample> samples = vertexSamples(c, level);
      ASSERT_EQ(samples.size(), onFaces.size());
      cage::Points3d lp(static_cast<Eigen::Index>(samples.size()), 3), ln(lp.rows(), 3);
      refiner.evaluateLimitAt(c.restPositions, samples, lp, ln);
      const double size = (c.restPositions.colwise().maxCoeff() - c.restPositions.colwise().minCoeff()).norm();
      Eigen::Index row = 0;
      double worst = 0;
      for (int v : onFaces) {
        worst = std::max(worst, (lp.row(row) - p.row(v).cast<double>()).norm());
        ++row;
      }
      EXPECT_LT(worst, 1e-5 * size);  // float output against double evaluation
      for (const SurfaceSample& s : samples) EXPECT_TRUE(insideFace(c, s));
    }
  }
}

TEST(VertexSamples, LevelSixOnASmallCageAndOutOfRangeLevels) {
  const cage::Cage c = cage::loadCage(kShapes + "catmark_cube.obj");
  EXPECT_EQ(vertexSamples(c, 6).size(), static_cast<std::size_t>(6 * 4096 + 2));  // a quad cube: F·4^L + 2 vertices
  EXPECT_THROW(vertexSamples(c, 7), InputError);
  EXPECT_THROW(vertexSamples(c, -1), InputError);
}

TEST(GridSamples, QuadCellCentresInRowOrder) {
  const cage::Cage c = cage::loadCage(kCages + "ball.obj");
  const std::vector<SurfaceSample> g = gridSamples(c, 3);
  ASSERT_EQ(g.size(), static_cast<std::size_t>(c.faceCount() * 9));
  const double centres[3] = {1.0 / 6.0, 0.5, 5.0 / 6.0};
  for (int f = 0; f < c.faceCount(); ++f)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const SurfaceSample& s = g[static_cast<std::size_t>(f * 9 + j * 3 + i)];
        EXPECT_EQ(s.face, f);
        EXPECT_DOUBLE_EQ(s.u, centres[i]);
        EXPECT_DOUBLE_EQ(s.v, centres[j]);
      }
  const std::vector<SurfaceSample> one = gridSamples(c, 1);
  ASSERT_EQ(one.size(), static_cast<std::size_t>(c.faceCount()));
  EXPECT_EQ(one[7].u, 0.5);
  EXPECT_EQ(one[7].v, 0.5);
}

TEST(GridSamples, TriangleSubTriangleCentroids) {
  const cage::Cage c = cage::loadCage(kCages + "tri_cage.obj", cage::Scheme::Loop);
  for (int n : {1, 2, 5}) {
    const std::vector<SurfaceSample> g = gridSamples(c, n);
    ASSERT_EQ(g.size(), static_cast<std::size_t>(c.faceCount() * n * n));
    // The centroids of the N² sub-triangles average to the triangle's centroid,
    // and no two coincide.
    double su = 0, sv = 0;
    std::set<std::pair<double, double>> distinct;
    for (int k = 0; k < n * n; ++k) {
      su += g[static_cast<std::size_t>(k)].u;
      sv += g[static_cast<std::size_t>(k)].v;
      distinct.insert({g[static_cast<std::size_t>(k)].u, g[static_cast<std::size_t>(k)].v});
    }
    EXPECT_NEAR(su / (n * n), 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(sv / (n * n), 1.0 / 3.0, 1e-15);
    EXPECT_EQ(distinct.size(), static_cast<std::size_t>(n * n));
    if (n == 1) {
      EXPECT_DOUBLE_EQ(g[0].u, 1.0 / 3.0);
      EXPECT_DOUBLE_EQ(g[0].v, 1.0 / 3.0);
    }
  }
}

TEST(GridSamples, NGonsGetAGridPerSubFaceAndHolesNone) {
  for (const auto& [path, scheme] : variedCages()) {
    SCOPED_TRACE(path);
    const cage::Cage c = cage::loadCage(path, scheme);
    const std::vector<int> faces = facesWithLimitSurface(c);
    const std::vector<SurfaceSample> g = gridSamples(c, 2);
    std::map<int, int> expected;
    const int regular = scheme == cage::Scheme::Loop ? 3 : 4;
    for (int f : faces) {
      const int size = c.faceVertexCounts[static_cast<std::size_t>(f)];
      expected[f] = 4 * (size == regular ? 1 : size);
    }
    EXPECT_EQ(countPerFace(g), expected);
    for (const SurfaceSample& s : g) EXPECT_TRUE(insideFace(c, s)) << s.face << " " << s.u << " " << s.v;
    for (int h : c.holes) EXPECT_EQ(expected.count(h), 0u);
    // Every sample has a limit surface: the refiner evaluates them all.
    const subdiv::Refiner refiner(c, {.level = 0, .limit = true});
    cage::Points3d p(static_cast<Eigen::Index>(g.size()), 3), n(p.rows(), 3);
    EXPECT_NO_THROW(refiner.evaluateLimitAt(c.restPositions, g, p, n));
    EXPECT_TRUE(sameSamples(g, gridSamples(c, 2)));
  }
}

TEST(FacesWithLimitSurface, AreTheFacesTheRefinerEvaluates) {
  for (const auto& [path, scheme] : variedCages()) {
    SCOPED_TRACE(path);
    const cage::Cage c = cage::loadCage(path, scheme);
    const subdiv::Refiner refiner(c, {.level = 0, .limit = true});
    std::vector<int> evaluated;
    for (int f = 0; f < c.faceCount(); ++f) {
      // The face's first corner region, asked of the refiner alone.
      const Bfr::Parameterization param(sdc(c.scheme), c.faceVertexCounts[static_cast<std::size_t>(f)]);
      double uv[2] = {0.25, 0.25};
      if (param.HasSubFaces()) {
        const double st[2] = {0.5, 0.5};
        param.ConvertNormalizedSubFaceToCoord(0, st, uv);
      }
      const SurfaceSample s{f, uv[0], uv[1]};
      cage::Points3d p(1, 3), n(1, 3);
      try {
        refiner.evaluateLimitAt(c.restPositions, {&s, 1}, p, n);
        evaluated.push_back(f);
      } catch (const InputError&) {
      }
    }
    EXPECT_EQ(facesWithLimitSurface(c), evaluated);
  }
  // The shapes with holes or limitless boundaries do leave faces out.
  EXPECT_LT(facesWithLimitSurface(cage::loadCage(kShapes + "catmark_hole_test1.obj")).size(), 6u);
  EXPECT_LT(facesWithLimitSurface(cage::loadCage(kShapes + "catmark_edgenone.obj")).size(), 36u);
}

TEST(RandomSamples, DeterministicFromTheSeedAndInsideTheFaces) {
  for (const auto& [path, scheme] : variedCages()) {
    SCOPED_TRACE(path);
    const cage::Cage c = cage::loadCage(path, scheme);
    const std::vector<SurfaceSample> a = randomSamples(c, 500, 7);
    ASSERT_EQ(a.size(), 500u);
    EXPECT_TRUE(sameSamples(a, randomSamples(c, 500, 7)));
    EXPECT_FALSE(sameSamples(a, randomSamples(c, 500, 8)));
    const std::vector<int> faces = facesWithLimitSurface(c);
    const std::set<int> allowed(faces.begin(), faces.end());
    for (const SurfaceSample& s : a) {
      EXPECT_TRUE(insideFace(c, s)) << s.face << " " << s.u << " " << s.v;
      EXPECT_EQ(allowed.count(s.face), 1u) << s.face;
    }
    // A prefix of a longer set is the shorter set: each sample draws the same way.
    const std::vector<SurfaceSample> longer = randomSamples(c, 600, 7);
    EXPECT_TRUE(sameSamples(a, {longer.begin(), longer.begin() + 500}));
  }
}

TEST(RandomSamples, UniformOverFacesAndOverTheQuad) {
  const cage::Cage c = cage::loadCage(kCages + "ball.obj");
  const std::size_t perFace = 200;
  const std::vector<SurfaceSample> s = randomSamples(c, perFace * static_cast<std::size_t>(c.faceCount()), 1);
  const std::map<int, int> counts = countPerFace(s);
  EXPECT_EQ(counts.size(), static_cast<std::size_t>(c.faceCount()));
  // Binomial(76800, 1/384): sd about 14; 7 sd either side.
  for (const auto& [face, count] : counts) {
    EXPECT_GT(count, 100) << face;
    EXPECT_LT(count, 300) << face;
  }
  double mu = 0, mv = 0, muv = 0;
  int lowerLeft = 0;
  for (const SurfaceSample& x : s) {
    mu += x.u;
    mv += x.v;
    muv += x.u * x.v;
    lowerLeft += x.u < 0.5 && x.v < 0.5;
  }
  const double k = static_cast<double>(s.size());
  EXPECT_NEAR(mu / k, 0.5, 0.005);  // sd of the mean 0.001
  EXPECT_NEAR(mv / k, 0.5, 0.005);
  EXPECT_NEAR(muv / k, 0.25, 0.005);  // u and v independent
  EXPECT_NEAR(lowerLeft / k, 0.25, 0.01);
}

TEST(RandomSamples, UniformOverTheTriangle) {
  const cage::Cage c = cage::loadCage(kCages + "tri_cage.obj", cage::Scheme::Loop);
  const std::vector<SurfaceSample> s = randomSamples(c, 40000, 3);
  double mu = 0, mv = 0;
  int nearCorner = 0;
  for (const SurfaceSample& x : s) {
    mu += x.u;
    mv += x.v;
    nearCorner += x.u + x.v < 0.5;  // a quarter of the triangle's area
  }
  EXPECT_NEAR(mu / 40000, 1.0 / 3.0, 0.005);
  EXPECT_NEAR(mv / 40000, 1.0 / 3.0, 0.005);
  EXPECT_NEAR(nearCorner / 40000.0, 0.25, 0.01);
}

TEST(MakeSampleSet, HugeSetsAreRefusedBeforeAnythingIsMade) {
  const cage::Cage c = cage::loadCage(kCages + "ball.obj");
  SampleSetSpec grid;
  grid.kind = Kind::Grid;
  grid.grid = 1024;  // 384 faces · 1024² > 50 million
  try {
    makeSampleSet(c, grid);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grid:1024: 402653184 samples, more than the 50000000"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(makeSampleSet(c, parseSampleSetSpec("grid:2")).name, "grid:2");
  EXPECT_EQ(makeSampleSet(c, parseSampleSetSpec("random:1:0")).size(), 1u);
}

TEST(MakeSampleSet, FilesAreReadAndTheirFacesCheckedByLine) {
  const cage::Cage c = cage::loadCage(kCages + "ball.obj");
  try {
    makeSampleSet(c, parseSampleSetSpec(kCages + "ball.obj"));  // not a sample file
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ball.obj:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeSampleSet(c, parseSampleSetSpec("/nonexistent/s.csv")), InputError);
}

}  // namespace
}  // namespace squashpose::regression

// Every reader of numbers takes the one grammar of base/number_text.h: a token
// one file format accepts as a coordinate, every other accepts too, and they
// refuse the same tokens. (nan and inf are values of the grammar; a cage and a
// sample file refuse them as not finite, a golden row keeps them.)
namespace squashpose::regression::readers_agree {

bool objTakes(const std::string& token) {
  try {
    cage::parseObj("v " + token + " 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj", cage::Scheme::Loop);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

bool offTakes(const std::string& token) {
  try {
    cage::parseOff("OFF\n3 1 0\n" + token + " 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off", cage::Scheme::Loop);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

bool plyTakes(const std::string& token) {
  try {
    cage::parsePly(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
        "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
            token + " 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
        "t.ply", cage::Scheme::Loop);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

bool samplesTake(const std::string& token) {
  try {
    parseSampleFile("0," + token + ",0.5\n", "s.csv");
    return true;
  } catch (const InputError&) {
    return false;
  }
}

TEST(ReadersAgree, OnEveryTokenOfTheGrammarAndOffIt) {
  const char* tokens[] = {"0",     "+1",     "-0",     "1.",  ".5",     "-.5e-1", "1E2",   "007",    "4.9e-324",
                          "1e",    "1e+",    "+",      "-",   ".",      "0x1",    "0x1p3", "+-1",    "--1",
                          "1e400", "-1e400", "1e-400", "1,5", "nan(1)", "1d",     "١",     "infinit"};
  for (const std::string token : tokens) {
    const auto value = parseDouble(token);
    const bool finite = value && std::isfinite(*value);
    EXPECT_EQ(objTakes(token), finite) << token;
    EXPECT_EQ(offTakes(token), finite) << token;
    EXPECT_EQ(plyTakes(token), finite) << token;
    EXPECT_EQ(samplesTake(token), finite) << token;
  }
  // Non-finite values are in the grammar: every cage reader refuses them as coordinates.
  for (const std::string token : {"nan", "inf", "-Infinity"}) {
    EXPECT_FALSE(objTakes(token) || offTakes(token) || plyTakes(token) || samplesTake(token)) << token;
    EXPECT_TRUE(parseDouble(token)) << token;
  }
}

TEST(ReadersAgree, OneWordingForABadNumber) {
  auto message = [](auto&& read) {
    try {
      read();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([] { cage::parseObj("v 1x 0 0\n", "t.obj"); }).find("expected a number, got '1x'"),
            std::string::npos);
  EXPECT_NE(message([] {
              cage::parseOff("OFF\n3 1 0\n1x 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off");
            }).find("expected a coordinate, got '1x'"),
            std::string::npos);
  EXPECT_NE(message([] { parseSampleFile("0,1x,0\n", "s.csv"); }).find("expected a finite number, got '1x'"),
            std::string::npos);
  EXPECT_NE(message([] { cage::parseObj("v 1e400 0 0\n", "t.obj"); }).find("got '1e400' (out of range)"),
            std::string::npos);
}

}  // namespace squashpose::regression::readers_agree
