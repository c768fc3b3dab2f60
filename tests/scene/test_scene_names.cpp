// The name tables (scene/names.h, cage/scheme_names.h): each name once, every
// value named, the documentation lists exactly them, and the reader and writer
// follow the mask rule of the feature table.
#include <gtest/gtest.h>

#include <set>

#include "base/error.h"
#include "base/file_io.h"
#include "cage/scheme_names.h"
#include "scene/names.h"
#include "scene/scene_io.h"

namespace squashpose::scene {
namespace {

const std::string kSource = SQUASHPOSE_SOURCE_DIR;
const std::string kDoc = readWholeFile(kSource + "/docs/scene-format.md");

template <typename Row, std::size_t N>
void expectOneNamePerValue(const std::array<Row, N>& table, int valueCount) {
  std::set<std::string_view> names;
  std::set<int> values;
  for (const Row& row : table) {
    EXPECT_TRUE(names.insert(row.name).second) << row.name << " is listed twice";
    EXPECT_TRUE(values.insert(static_cast<int>(row.value)).second) << row.name;
    EXPECT_EQ(valueNamed(table, row.name), row.value) << row.name;
    EXPECT_EQ(nameOf(table, row.value), row.name);
  }
  EXPECT_EQ(static_cast<int>(values.size()), valueCount);
  EXPECT_FALSE(valueNamed(table, "no such name"));
}

/// `"a"` \| `"b"` \| `"c"`: how the format page lists a table's alternatives.
template <typename Row, std::size_t N>
std::string documentedChoices(const std::array<Row, N>& table) {
  std::string out;
  for (const Row& row : table) out += (out.empty() ? "`\"" : " \\| `\"") + std::string(row.name) + "\"`";
  return out;
}

TEST(SceneNames, EveryValueHasExactlyOneName) {
  expectOneNamePerValue(cage::kSchemeNames, 3);
  expectOneNamePerValue(kInterpolationNames, 5);
  expectOneNamePerValue(kTrackerNames, 4);
  expectOneNamePerValue(kNormalisationNames, 3);  // Explicit is written as an array
  expectOneNamePerValue(kDifferenceNames, 3);
  expectOneNamePerValue(kCarrierNames, 2);
  expectOneNamePerValue(kLatticeBasisNames, 2);
  expectOneNamePerValue(kInstanceShapeNames, 3);
  expectOneNamePerValue(kFeatureKindNames, 6);
  expectOneNamePerValue(kWeightModeNames, 3);
}

TEST(SceneNames, TheFormatPageListsEachTable) {
  for (const std::string& choices : {documentedChoices(cage::kSchemeNames), documentedChoices(kInterpolationNames),
                                     documentedChoices(kFeatureKindNames), documentedChoices(kLatticeBasisNames),
                                     documentedChoices(kWeightModeNames), documentedChoices(kDifferenceNames),
                                     documentedChoices(kNormalisationNames) + " \\| `[s1, s2, ...]`"})
    EXPECT_NE(kDoc.find("| " + choices + " |"), std::string::npos) << choices;
  std::string formats;
  for (std::string_view f : kOutputFormatNames) formats += (formats.empty() ? "`\"" : ", `\"") + std::string(f) + "\"`";
  EXPECT_NE(kDoc.find("array of distinct " + formats + " |"), std::string::npos) << formats;
  EXPECT_NE(
      kDoc.find("| `\"origin\"` \\| `{\"vertex\": N}` \\| `{\"centroid\": [N, ...]}` \\| `{\"joint\": \"NAME\"}` |"),
      std::string::npos);
  for (const auto& row : kInstanceShapeNames)
    EXPECT_NE(kDoc.find("| `" + std::string(row.name) + "` |"), std::string::npos) << row.name;
}

TEST(SceneNames, MaskedSpeedIsOneDimensionAndChannelTakesNoMask) {
  EXPECT_EQ(maskedFeatureList(), "position, velocity, acceleration, speed and direction");
  Feature speed{FeatureKind::Speed, {true, false, true}, ""};
  EXPECT_EQ(featureDimensions(speed), 1);
  Feature direction{FeatureKind::Direction, {true, false, true}, ""};
  EXPECT_EQ(featureDimensions(direction), 2);
  EXPECT_EQ(featureDimensions(Feature{FeatureKind::Channel, {true, true, true}, "c"}), 1);
}

std::string sceneWithFeatures(const std::string& features, const std::string& normalise) {
  return R"({"squashpose": 1, "cage": ")" + kSource + R"(/assets/cages/ball.obj",
    "animation": {"frames": [1, 4], "channels": {"c": {"keys": [[1, 0], [4, 1]]}}},
    "layers": [{"name": "L", "pose": {"features": [)" +
         features + R"(], "normalise": )" + normalise + "}}]}";
}

TEST(SceneNames, ReaderAndWriterFollowTheMaskRule) {
  // Speed with a mask reads, counts as one dimension (two scales for speed + channel),
  // and is written back with its mask.
  const Scene s =
      parseScene(sceneWithFeatures(R"({"type": "speed", "mask": "zx"}, {"type": "channel", "name": "c"})", "[2, 3]"),
                 kSource + "/scene.json");
  ASSERT_EQ(s.layers[0].poseSpace.features.size(), 2u);
  EXPECT_EQ(s.layers[0].poseSpace.features[0].mask, (std::array<bool, 3>{true, false, true}));
  const std::string text = sceneToJson(s);
  EXPECT_NE(text.find(R"({"type": "speed", "mask": "xz"})"), std::string::npos) << text;
  EXPECT_NE(text.find(R"({"type": "channel", "name": "c"})"), std::string::npos) << text;

  try {
    parseScene(sceneWithFeatures(R"({"type": "speed", "mask": "y"}, {"type": "channel", "name": "c"})", "[1]"),
               "s.json");
    FAIL() << "one scale for two dimensions was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1 scales for a pose space of 2 dimensions"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace squashpose::scene
