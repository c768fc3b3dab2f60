// The comparison of limit tables, its summary and JSON report, and the text
// form of the tables, on values whose differences are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "base/error.h"
#include "regression/compare.h"
#include "regression/comparison_json.h"
#include "regression/comparison_summary.h"
#include "regression/limit_table.h"

namespace squashpose::regression {
namespace {

// Samples on the corners of the unit cube (bounding-box diagonal √3), with
// normals pointing along +z.
SampleSet cubeSamples() {
  SampleSet set;
  set.name = "corners";
  for (int i = 0; i < 8; ++i) set.samples.push_back({i, 0.25 * (i % 4), 0.5});
  return set;
}

LimitFrame cubeFrame(std::optional<int> frame) {
  LimitFrame f;
  f.frame = frame;
  f.positions.resize(8, 3);
  f.normals.resize(8, 3);
  for (int i = 0; i < 8; ++i) {
    f.positions.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
    f.normals.row(i) << 0, 0, 1;
  }
  return f;
}

LimitTable shot(int first, int count) {
  LimitTable t;
  for (int f = first; f < first + count; ++f) t.push_back(cubeFrame(f));
  return t;
}

TEST(Compare, IdenticalTablesHaveZeroError) {
  const LimitTable t = shot(10, 3);
  const Comparison c = compareLimitTables(t, t, cubeSamples(), {}, "golden.csv");
  EXPECT_TRUE(c.passed());
  EXPECT_EQ(c.differences.size(), 24u);
  for (const SampleDifference& d : c.differences) {
    EXPECT_EQ(d.positionError, 0.0);
    EXPECT_EQ(d.normalErrorDegrees, 0.0);
  }
  ASSERT_EQ(c.frames.size(), 3u);
  EXPECT_DOUBLE_EQ(c.frames[1].position, 1e-6 * std::sqrt(3.0));  // of the bounding box diagonal
  EXPECT_EQ(*c.frames[1].frame, 11);
}

TEST(Compare, APositionMovedBeyondTheToleranceFailsAndJustInsidePasses) {
  const LimitTable want = shot(1, 2);
  LimitTable got = want;
  got[1].positions.row(5) += Eigen::RowVector3d(3e-3, 4e-3, 0);  // moved by exactly 5e-3
  Tolerance t;
  t.relativeTo = ToleranceScale::Absolute;
  t.position = 4.99e-3;
  Comparison c = compareLimitTables(want, got, cubeSamples(), t, "g");
  EXPECT_FALSE(c.passed());
  EXPECT_EQ(c.failures, 1u);
  const SampleDifference& worst = c.differences[c.worstPosition];
  EXPECT_EQ(*worst.frame, 2);
  EXPECT_EQ(worst.index, 5u);
  EXPECT_EQ(worst.sample.face, 5);
  EXPECT_NEAR(worst.positionError, 5e-3, 1e-15);
  t.position = 5.01e-3;
  EXPECT_TRUE(compareLimitTables(want, got, cubeSamples(), t, "g").passed());
  // Relative to the bounding box: 5e-3 / √3 of the diagonal.
  t.relativeTo = ToleranceScale::BoundingBox;
  t.position = 5e-3 / std::sqrt(3.0) * 1.001;
  EXPECT_TRUE(compareLimitTables(want, got, cubeSamples(), t, "g").passed());
  t.position = 5e-3 / std::sqrt(3.0) * 0.999;
  EXPECT_FALSE(compareLimitTables(want, got, cubeSamples(), t, "g").passed());
}

TEST(Compare, NormalsAreComparedByAngle) {
  const LimitTable want = shot(1, 1);
  LimitTable got = want;
  const double a = 2.0 * std::numbers::pi / 180.0;  // 2 degrees about x
  got[0].normals.row(3) << 0, -std::sin(a), std::cos(a);
  got[0].normals.row(4) << 0, -std::sin(1e-9), std::cos(1e-9);  // tiny: acos would round it to 0
  Tolerance t;
  t.normalDegrees = 1.999;
  Comparison c = compareLimitTables(want, got, cubeSamples(), t, "g");
  EXPECT_EQ(c.failures, 1u);
  EXPECT_NEAR(c.differences[3].normalErrorDegrees, 2.0, 1e-12);
  EXPECT_NEAR(c.differences[4].normalErrorDegrees, 1e-9 * 180.0 / std::numbers::pi, 1e-20);
  EXPECT_EQ(c.worstNormal, 3u);
  t.normalDegrees = 2.001;
  EXPECT_TRUE(compareLimitTables(want, got, cubeSamples(), t, "g").passed());
}

TEST(Compare, ZeroNormalsAndNotANumber) {
  EXPECT_EQ(angleDegrees(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), 0.0);
  EXPECT_EQ(angleDegrees(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), 180.0);
  EXPECT_NEAR(angleDegrees(Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX()), 180.0, 1e-12);
  const LimitTable want = shot(1, 1);
  LimitTable got = want;
  got[0].positions(2, 1) = std::nan("");
  Tolerance t;
  t.position = 1e9;
  t.normalDegrees = 180;
  EXPECT_EQ(compareLimitTables(want, got, cubeSamples(), t, "g").failures, 1u);
}

TEST(Compare, AGoldenOfOtherFramesOrSamplesIsBadInput) {
  const SampleSet samples = cubeSamples();
  auto message = [&](const LimitTable& want, const LimitTable& got) {
    try {
      compareLimitTables(want, got, samples, {}, "golden.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(shot(1, 3), shot(1, 2)),
            "golden.csv: 3 frame block(s), but 2 frame(s) are compared (the golden holds frames 1:3)");
  EXPECT_EQ(message(shot(1, 2), shot(2, 2)), "golden.csv: holds frame 1 where frame 2 is compared");
  LimitTable shortGolden = shot(1, 1);
  shortGolden[0].positions.conservativeResize(7, 3);
  shortGolden[0].normals.conservativeResize(7, 3);
  EXPECT_NE(message(shortGolden, shot(1, 1))
                .find("golden.csv: the golden has 7 rows at frame 1, but the samples corners are 8"),
            std::string::npos);
  EXPECT_EQ(message({cubeFrame(std::nullopt)}, shot(1, 1)),
            "golden.csv: holds a cage's values where a scene's frames are compared");
  EXPECT_EQ(message(shot(1, 1), {cubeFrame(std::nullopt)}),
            "golden.csv: holds a scene's frames where a cage is compared");
  Tolerance negative;
  negative.position = -1;
  EXPECT_THROW(compareLimitTables(shot(1, 1), shot(1, 1), samples, negative, "g"), InputError);
  negative = {};
  negative.normalDegrees = std::nan("");
  EXPECT_THROW(compareLimitTables(shot(1, 1), shot(1, 1), samples, negative, "g"), InputError);
}

TEST(Summary, NamesTheWorstSamplesAndCountsTheHistogram) {
  const LimitTable want = shot(1, 3);
  LimitTable got = want;
  // Frame 2: sample i moved by i·1.2e-7 (tolerance 1e-6 absolute): ratios 0, 0.12 .. 0.84.
  for (int i = 0; i < 8; ++i) got[1].positions(i, 0) += i * 1.2e-7;
  got[2].positions(6, 2) += 0.25;  // frame 3, sample 6: far beyond
  Tolerance t;
  t.relativeTo = ToleranceScale::Absolute;
  const Comparison c = compareLimitTables(want, got, cubeSamples(), t, "g");
  const std::string s = comparisonSummary(c);
  EXPECT_EQ(s.substr(0, s.find('\n')),
            "24 samples (corners) over 3 frames: 1 beyond tolerance (position 1e-06 scene units, normal 0.001 deg)");
  EXPECT_NE(s.find("worst position error 0.25 (2.5e+05 x tolerance) at frame 3 sample 6 (face 6 u 0.5 v 0.5)\n"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("beyond: frame 3 sample 6 (face 6 u 0.5 v 0.5): position 0.25, normal 0 deg\n"), std::string::npos)
      << s;
  // Exactly 0: frames 1 and 3 but one sample, and frame 2's sample 0; (0.1, 1]: frame 2's others.
  EXPECT_EQ(positionHistogramLine(c),
            "position error / tolerance: 0: 16  <=0.001: 0  <=0.01: 0  <=0.1: 0  <=1: 7  >1: 1\n");
}

TEST(Summary, ListsTenFailuresThenHowManyMore) {
  const LimitTable want = shot(1, 2);
  LimitTable got = want;
  got[0].positions.array() += 1.0;
  got[1].positions.array() += 1.0;
  const Comparison c = compareLimitTables(want, got, cubeSamples(), {}, "g");
  const std::string s = comparisonSummary(c);
  std::size_t listed = 0;
  for (std::size_t at = s.find("\nbeyond: "); at != std::string::npos; at = s.find("\nbeyond: ", at + 1)) ++listed;
  EXPECT_EQ(listed, kListedFailures);
  EXPECT_NE(s.find("... and 6 more beyond tolerance\n"), std::string::npos) << s;
}

TEST(Summary, ListsTheWorstFirst) {
  const LimitTable want = shot(1, 2);
  LimitTable got = want;
  for (int i = 0; i < 8; ++i) got[0].positions(i, 1) += 0.01 * (i + 1);  // frame 1: 0.01 .. 0.08
  got[1].normals.row(2) << 1, 0, 0;  // frame 2, sample 2: 90 degrees, the worst excess
  got[1].positions(4, 1) += 0.05;
  Tolerance t;
  t.relativeTo = ToleranceScale::Absolute;
  t.position = 0.001;
  t.normalDegrees = 1;
  const Comparison c = compareLimitTables(want, got, cubeSamples(), t, "g");
  EXPECT_EQ(c.failures, 10u);
  const std::vector<std::size_t> worst = worstFailures(c, 4);
  // Excess: frame 2 sample 2 at 90x; then frame 1 sample 7 (80x); then frame 1 sample 6 (70x)
  // and frame 1 sample 5 (60x); frame 2 sample 4 is 50x.
  EXPECT_EQ(worst, (std::vector<std::size_t>{10, 7, 6, 5}));
  const std::string s = comparisonSummary(c);
  EXPECT_NE(s.find("\nbeyond: frame 2 sample 2 (face 2 u 0.5 v 0.5): position 0, normal 90 deg\n"
                   "beyond: frame 1 sample 7 "),
            std::string::npos)
      << s;
  EXPECT_EQ(worstFailures(c, 100).size(), 10u);
}

TEST(Report, JsonHoldsEverySampleAndTheSettings) {
  const LimitTable want = shot(4, 2);
  LimitTable got = want;
  got[1].positions(3, 0) += 0.5;
  const Comparison c = compareLimitTables(want, got, cubeSamples(), {}, "g");
  const nlohmann::json j = nlohmann::json::parse(comparisonJson(c));
  EXPECT_EQ(j["squashpose_limit_comparison"], 1);
  EXPECT_EQ(j["passed"], false);
  EXPECT_EQ(j["samples"], "corners");
  EXPECT_EQ(j["count"], 16);
  EXPECT_EQ(j["failures"], 1);
  EXPECT_EQ(j["tolerance"]["relative_to"], "bbox");
  EXPECT_EQ(j["tolerance"]["position"].get<double>(), 1e-6);
  ASSERT_EQ(j["frames"].size(), 2u);
  EXPECT_EQ(j["frames"][0]["frame"], 4);
  EXPECT_EQ(j["frames"][0]["position_tolerance"].get<double>(), 1e-6 * std::sqrt(3.0));
  ASSERT_EQ(j["differences"].size(), 16u);
  const auto& d = j["differences"][11];
  EXPECT_EQ(d["frame"], 5);
  EXPECT_EQ(d["sample"], 3);
  EXPECT_EQ(d["face"], 3);
  EXPECT_EQ(d["u"].get<double>(), 0.75);
  EXPECT_EQ(d["position_error"].get<double>(), 0.5);
  EXPECT_EQ(d["within_tolerance"], false);
  EXPECT_EQ(d["expected"][0].get<double>(), 1.0);
  EXPECT_EQ(d["actual"][0].get<double>(), 1.5);
  EXPECT_EQ(j["worst_position"], d);
  const Comparison cage =
      compareLimitTables({cubeFrame(std::nullopt)}, {cubeFrame(std::nullopt)}, cubeSamples(), {}, "g");
  EXPECT_TRUE(nlohmann::json::parse(comparisonJson(cage))["differences"][0]["frame"].is_null());
}

TEST(LimitText, ReadsBackExactly) {
  LimitTable t = shot(3, 2);
  t[1].positions(2, 1) = 0.1 + 1e-17 * 3;  // needs all 17 digits
  t[1].normals(0, 0) = -1.0 / 3.0;
  const std::string text = limitTableText(t);
  EXPECT_EQ(text.rfind("# frame 3\nx,y,z,nx,ny,nz\n", 0), 0u);
  const LimitTable back = parseLimitTable(text, "t.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(*back[1].frame, 4);
  EXPECT_EQ(back[1].positions, t[1].positions);
  EXPECT_EQ(back[1].normals, t[1].normals);
  const LimitTable cage = parseLimitTable(limitTableText({cubeFrame(std::nullopt)}), "c.csv");
  ASSERT_EQ(cage.size(), 1u);
  EXPECT_FALSE(cage[0].frame);
  EXPECT_EQ(limitBlockText(cage[0]).rfind("x,y,z,nx,ny,nz\n0,0,0,0,0,1\n", 0), 0u);
  // CRLF and blank lines are fine.
  EXPECT_EQ(parseLimitTable("x,y,z,nx,ny,nz\r\n\r\n1,2,3,0,0,1\r\n", "w.csv")[0].positions(0, 2), 3.0);
}

TEST(LimitText, BadGoldensNameTheLine) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "g.csv: no values"},
      {"1,2,3,0,0,1\n", "g.csv:1: expected the header x,y,z,nx,ny,nz"},
      {"x,y,z,nx,ny,nz\n1,2,3,0,0\n", "g.csv:2: expected 6 numbers x,y,z,nx,ny,nz, got 5"},
      {"x,y,z,nx,ny,nz\n1,2,3,0,0,1,7\n", "g.csv:2: expected 6 numbers x,y,z,nx,ny,nz, got 7"},
      {"x,y,z,nx,ny,nz\n1,2,x,0,0,1\n", "g.csv:2: expected a number, got 'x'"},
      {"# frame 2\nx,y,z,nx,ny,nz\n# frame 2\nx,y,z,nx,ny,nz\n",
       "g.csv:3: frame 2 after frame 2: frames must increase"},
      {"# frame two\n", "g.csv:1: expected '# frame F'"},
      {"# frame 1\nx,y,z,nx,ny,nz\nx,y,z,nx,ny,nz\n", "g.csv:3: a second header in one block"},
  };
  for (const auto& [text, expected] : bad) {
    SCOPED_TRACE(expected);
    try {
      parseLimitTable(text, "g.csv");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(expected, 0), 0u) << e.what();
    }
  }
}

TEST(LimitText, FramePatterns) {
  EXPECT_TRUE(isFramePattern("g_%04d.csv"));
  EXPECT_TRUE(isFramePattern("g_%d.csv"));
  EXPECT_FALSE(isFramePattern("g_100%%.csv"));
  EXPECT_FALSE(isFramePattern("g.csv"));
  EXPECT_EQ(framePath("out/g_%04d.csv", 12), "out/g_0012.csv");
  EXPECT_THROW(framePath("g_%s.csv", 1), InputError);
  EXPECT_THROW(framePath("g_%d_%d.csv", 1), InputError);
}

}  // namespace
}  // namespace squashpose::regression
