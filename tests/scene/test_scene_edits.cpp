// Layer and channel edits keep a scene valid: each result is written out and
// read back by the loader (which checks names, keys and channel features on
// its own), and a refused edit leaves the scene as it was.
#include <gtest/gtest.h>

#include <filesystem>

#include "base/error.h"
#include "scene/scene_edits.h"
#include "scene/scene_io.h"
#include "scene/starter_scene.h"

namespace squashpose::scene {
namespace {

const std::string kSource = SQUASHPOSE_SOURCE_DIR;
const std::string kCage = kSource + "/assets/cages/ball.obj";

Scene starter() { return makeStarterScene(kCage, kSource + "/assets/cages/new.json"); }

/// Through the writer and the loader: what a save and a reopen give.
Scene reloaded(const Scene& scene) { return parseScene(sceneToJson(scene), scene.path); }

std::string errorOf(const std::function<void()>& edit) {
  try {
    edit();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> layerNames(const Scene& s) {
  std::vector<std::string> names;
  for (const Layer& l : s.layers) names.push_back(l.name);
  return names;
}

Feature channelFeature(const std::string& name) {
  Feature f;
  f.kind = FeatureKind::Channel;
  f.channel = name;
  return f;
}

TEST(SceneEdits, NewLayerNamesAreTheFirstFree) {
  Scene s = starter();
  EXPECT_EQ(unusedLayerName(s, "squash-stretch"), "squash-stretch-2");
  EXPECT_EQ(unusedLayerName(s, "wobble"), "wobble");
  insertLayer(s, 1, makeStarterLayer("squash-stretch-2"));
  EXPECT_EQ(unusedLayerName(s, "squash-stretch"), "squash-stretch-3");
  EXPECT_EQ(unusedChannelName(s, "exhale"), "exhale");
}

TEST(SceneEdits, LayersInsertRenameMoveRemoveAndTheLoaderAgrees) {
  Scene s = starter();
  insertLayer(s, 0, makeStarterLayer("a"));
  insertLayer(s, 99, makeStarterLayer("b"));  // clamped: appended
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"a", "squash-stretch", "b"}));
  renameLayer(s, 1, "body");
  moveLayer(s, 2, 0);
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"b", "a", "body"}));
  moveLayer(s, 0, 2);
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"a", "body", "b"}));
  removeLayer(s, 1);
  EXPECT_EQ(layerNames(reloaded(s)), (std::vector<std::string>{"a", "b"}));
  renameLayer(s, 0, "a");  // its own name is fine
  removeLayer(s, 0);
  removeLayer(s, 0);
  EXPECT_TRUE(reloaded(s).layers.empty());
}

TEST(SceneEdits, RefusedLayerEditsChangeNothing) {
  Scene s = starter();
  insertLayer(s, 1, makeStarterLayer("b"));
  const std::string before = sceneToJson(s);
  EXPECT_EQ(errorOf([&] { renameLayer(s, 1, "squash-stretch"); }),
            "\"squash-stretch\" is already the name of layers[0] \"squash-stretch\"");
  EXPECT_EQ(errorOf([&] { renameLayer(s, 0, ""); }), "a layer needs a non-empty name");
  EXPECT_NE(errorOf([&] { insertLayer(s, 0, makeStarterLayer("b")); }), "");
  EXPECT_EQ(errorOf([&] { removeLayer(s, 2); }), "no layer 2");
  EXPECT_EQ(errorOf([&] { moveLayer(s, 0, -1); }), "no layer -1");
  EXPECT_EQ(sceneToJson(s), before);
}

TEST(SceneEdits, ChannelsAddKeyRenameAndAFeatureFollowsTheRename) {
  Scene s = starter();
  addChannel(s, "exhale", 12, 0.5, Interpolation::Linear);
  s.layers[0].poseSpace.features.push_back(channelFeature("exhale"));
  keyChannel(s.animation.channels["exhale"], 30, 1.0);
  keyChannel(s.animation.channels["exhale"], 1, 0.0);
  keyChannel(s.animation.channels["exhale"], 12, 0.25);  // replaces
  const ScalarCurve& c = s.animation.channels["exhale"];
  ASSERT_EQ(c.keys.size(), 3u);
  EXPECT_EQ(c.keys[0].frame, 1);
  EXPECT_EQ(c.keys[1].value, 0.25);
  EXPECT_EQ(c.keys[2].frame, 30);
  renameChannel(s, "exhale", "breath");
  EXPECT_EQ(s.layers[0].poseSpace.features.back().channel, "breath");
  const Scene again = reloaded(s);  // the loader refuses a feature naming a missing channel
  ASSERT_EQ(again.animation.channels.count("breath"), 1u);
  EXPECT_EQ(again.animation.channels.at("breath").keys.size(), 3u);
  EXPECT_EQ(again.animation.channels.at("breath").interpolation, Interpolation::Linear);
  EXPECT_EQ(again.layers[0].poseSpace.features.back().channel, "breath");
}

TEST(SceneEdits, ARemovedChannelIsNotStillRead) {
  Scene s = starter();
  addChannel(s, "exhale", 1, 0);
  s.layers[0].poseSpace.features.push_back(channelFeature("exhale"));
  EXPECT_EQ(channelReaders(s, "exhale"), (std::vector<std::string>{"layers[0] \"squash-stretch\" features[3]"}));
  EXPECT_EQ(errorOf([&] { removeChannel(s, "exhale"); }),
            "channel \"exhale\" is read by layers[0] \"squash-stretch\" features[3]: change those features first");
  EXPECT_EQ(s.animation.channels.count("exhale"), 1u);
  s.layers[0].poseSpace.features.pop_back();
  removeChannel(s, "exhale");
  EXPECT_TRUE(reloaded(s).animation.channels.empty());
  EXPECT_EQ(errorOf([&] { removeChannel(s, "exhale"); }), "no channel \"exhale\"");
  EXPECT_EQ(errorOf([&] { renameChannel(s, "exhale", "x"); }), "no channel \"exhale\"");
}

TEST(SceneEdits, ChannelNamesAndKeysStayValid) {
  Scene s = starter();
  addChannel(s, "a", 1, 0);
  addChannel(s, "b", 1, 0);
  EXPECT_EQ(errorOf([&] { addChannel(s, "a", 1, 0); }), "there is already a channel \"a\"");
  EXPECT_EQ(errorOf([&] { addChannel(s, "", 1, 0); }), "a channel needs a non-empty name");
  EXPECT_EQ(errorOf([&] { renameChannel(s, "a", "b"); }), "there is already a channel \"b\"");
  renameChannel(s, "a", "a");
  ScalarCurve& a = s.animation.channels["a"];
  EXPECT_EQ(errorOf([&] { removeChannelKey(a, 1); }), "a channel needs at least one key: remove the channel instead");
  keyChannel(a, 5, 2);
  a.keys[1].outSlope = 0.5;
  keyChannel(a, 5, 3);  // a new value keeps the slopes
  EXPECT_EQ(a.keys[1].outSlope, 0.5);
  EXPECT_NE(errorOf([&] { removeChannelKey(a, 4); }), "");
  removeChannelKey(a, 1);
  ASSERT_EQ(a.keys.size(), 1u);
  EXPECT_EQ(a.keys[0].value, 3);
  EXPECT_EQ(reloaded(s).animation.channels.at("a").keys.size(), 1u);
}

TEST(SceneEdits, RelocatingKeepsNamingTheSameFiles) {
  Scene s = loadScene(kSource + "/assets/ball/ball.json");
  Scene moved = s;
  relocateScene(moved, kSource + "/tests/scene/out/shot.json");
  EXPECT_EQ(moved.cagePath, "../../../assets/ball/ball.obj");
  for (std::size_t l = 0; l < s.layers.size(); ++l)
    for (std::size_t i = 0; i < s.layers[l].instances.size(); ++i) {
      const std::string& before = s.layers[l].instances[i].sculptFile;
      const std::string& after = moved.layers[l].instances[i].sculptFile;
      if (before.empty()) {
        EXPECT_TRUE(after.empty());
        continue;
      }
      EXPECT_EQ(std::filesystem::weakly_canonical(kSource + "/tests/scene/out/" + after),
                std::filesystem::weakly_canonical(kSource + "/assets/ball/" + before));
    }
  EXPECT_EQ(moved.path, kSource + "/tests/scene/out/shot.json");
  // Within the same folder nothing changes; absolute paths never do.
  Scene same = s;
  relocateScene(same, kSource + "/assets/ball/other.json");
  EXPECT_EQ(same.cagePath, s.cagePath);
  same.cagePath = "/abs/ball.obj";
  relocateScene(same, "/elsewhere/x.json");
  EXPECT_EQ(same.cagePath, "/abs/ball.obj");
}

}  // namespace
}  // namespace squashpose::scene
