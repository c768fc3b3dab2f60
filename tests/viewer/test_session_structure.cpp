// The Layers and Channels panels' edits through the Session: each one is one
// undo step, re-compiles the rig, is refused as a whole with a message, and is
// saved as docs/scene-format.md documents it (read back here with
// nlohmann-json, apart from the scene reader).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "session_fixtures.h"
#include "viewer/core/session.h"

using namespace squashpose;
using namespace squashpose::viewer;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> layerNames(const Session& s) {
  std::vector<std::string> out;
  for (const scene::Layer& l : s.document().scene().layers) out.push_back(l.name);
  return out;
}

std::vector<std::string> rigLayerNames(const Session& s) {
  std::vector<std::string> out;
  for (int l = 0; l < s.document().rig().layerCount(); ++l) out.push_back(s.document().rig().layerName(l));
  return out;
}

nlohmann::json savedJson(Session& s, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("squashpose-structure-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(fixtures::sourceDir() + "/assets/cages/ball.obj", dir / "ball.obj");
  const fs::path path = dir / "shot.json";
  EXPECT_TRUE(s.document().saveAs(path.string())) << s.error();
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(ViewerSessionLayers, ANewLayerChoosesItsCarrierAndIsOneUndoStep) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  Document::NewLayer spec;
  spec.carrier = scene::CarrierKind::Lattice;
  spec.lattice.points = {3, 4, 5};
  spec.lattice.padding = 0.25;
  spec.lattice.basis = scene::LatticeBasis::BSpline;
  EXPECT_FALSE(s.document().addLayer(spec));  // a B-spline lattice needs 4 points per axis
  EXPECT_NE(s.error().find("refused"), std::string::npos) << s.error();
  EXPECT_EQ(s.document().scene().layers.size(), 1u);
  EXPECT_FALSE(s.document().canUndo());

  spec.lattice.points = {4, 4, 5};
  ASSERT_TRUE(s.document().addLayer(spec)) << s.error();
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"squash", "layer"}));
  EXPECT_EQ(rigLayerNames(s), layerNames(s));
  EXPECT_EQ(s.sculpt().activeLayer(), 1);
  ASSERT_TRUE(s.sculpt().activeIsLattice());
  EXPECT_EQ(s.view().carrierPointCount(), 4 * 4 * 5);
  EXPECT_TRUE(s.document().modified());

  // A second one, on the cage, goes after the active layer and takes a free name.
  s.sculpt().setActiveLayer(0);
  ASSERT_TRUE(s.document().addLayer({}));
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"squash", "layer-2", "layer"}));
  EXPECT_EQ(s.sculpt().activeLayer(), 1);
  EXPECT_FALSE(s.sculpt().activeIsLattice());
  EXPECT_EQ(s.view().carrierPointCount(), s.document().scene().cage.vertexCount());

  const nlohmann::json doc = savedJson(s, "carrier");
  ASSERT_EQ(doc["layers"].size(), 3u);
  EXPECT_EQ(doc["layers"][1]["name"], "layer-2");
  EXPECT_EQ(doc["layers"][1].value("carrier", nlohmann::json("cage")), "cage");
  const nlohmann::json& lattice = doc["layers"][2]["carrier"]["lattice"];
  EXPECT_EQ(lattice["points"], nlohmann::json({4, 4, 5}));
  EXPECT_DOUBLE_EQ(lattice["padding"].get<double>(), 0.25);
  EXPECT_EQ(lattice["basis"], "bspline");
  // A new layer's pose space: vertical velocity, speed and acceleration of
  // the origin, central differences, over the instances' spread.
  const nlohmann::json& pose = doc["layers"][2]["pose"];
  const nlohmann::json& features = pose["features"];
  ASSERT_EQ(features.size(), 3u);
  EXPECT_EQ(features[0]["type"], "velocity");
  EXPECT_EQ(features[1]["type"], "speed");
  EXPECT_EQ(features[1]["mask"], "y");
  EXPECT_EQ(features[2]["type"], "acceleration");
  EXPECT_EQ(pose["difference"], "central");
  EXPECT_EQ(pose["normalise"], "instances");
  EXPECT_EQ(doc["layers"][2]["weights"], "normalised");

  ASSERT_TRUE(s.document().undo());  // the cage layer
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"squash", "layer"}));
  EXPECT_EQ(rigLayerNames(s), layerNames(s));
  EXPECT_EQ(s.sculpt().activeLayer(), 0);
  ASSERT_TRUE(s.document().undo());  // the lattice layer (the active-layer change is a view change, not a step)
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"squash"}));
  EXPECT_EQ(s.document().rig().layerCount(), 1);
  EXPECT_FALSE(s.document().canUndo());
  ASSERT_TRUE(s.document().redo());
  EXPECT_EQ(rigLayerNames(s), (std::vector<std::string>{"squash", "layer"}));
  EXPECT_EQ(s.view().carrierPointCount(),
            s.document().scene().cage.vertexCount());  // redo returns to the active layer it left
}

TEST(ViewerSessionLayers, RenameMoveRemoveKeepTheActiveLayerAndUndo) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  ASSERT_TRUE(s.document().addLayer({"arms", scene::CarrierKind::Cage, {}}));
  ASSERT_TRUE(s.document().addLayer({"legs", scene::CarrierKind::Cage, {}}));
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"squash", "arms", "legs"}));
  ASSERT_EQ(s.sculpt().activeLayer(), 2);

  EXPECT_FALSE(s.document().renameLayer(2, "arms"));  // taken
  EXPECT_NE(s.error().find("arms"), std::string::npos) << s.error();
  EXPECT_FALSE(s.document().renameLayer(2, ""));
  ASSERT_TRUE(s.document().renameLayer(2, "feet")) << s.error();
  EXPECT_EQ(rigLayerNames(s), (std::vector<std::string>{"squash", "arms", "feet"}));

  ASSERT_TRUE(s.document().moveLayer(2, 0));  // up to the top, still active
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"feet", "squash", "arms"}));
  EXPECT_EQ(rigLayerNames(s), layerNames(s));
  EXPECT_EQ(s.sculpt().activeLayer(), 0);
  ASSERT_TRUE(s.document().moveLayer(1, 2));  // squash down, past arms; feet stays active
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"feet", "arms", "squash"}));
  EXPECT_EQ(s.sculpt().activeLayer(), 0);
  EXPECT_FALSE(s.document().moveLayer(0, 3));  // no such place

  ASSERT_TRUE(s.document().removeLayer(1));
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"feet", "squash"}));
  EXPECT_EQ(s.sculpt().activeLayer(), 0);
  ASSERT_TRUE(s.document().removeLayer(0));  // the active one: the next one becomes active
  EXPECT_EQ(layerNames(s), (std::vector<std::string>{"squash"}));
  EXPECT_EQ(s.sculpt().activeLayer(), 0);
  EXPECT_FALSE(s.document().removeLayer(0));
  EXPECT_NE(s.error().find("only layer"), std::string::npos) << s.error();

  // Every step back, in order.
  const std::vector<std::vector<std::string>> history = {{"feet", "squash"},
                                                         {"feet", "arms", "squash"},
                                                         {"feet", "squash", "arms"},
                                                         {"squash", "arms", "feet"},
                                                         {"squash", "arms", "legs"},
                                                         {"squash", "arms"},
                                                         {"squash"}};
  for (const auto& names : history) {
    ASSERT_TRUE(s.document().undo());
    EXPECT_EQ(layerNames(s), names);
    EXPECT_EQ(rigLayerNames(s), names);
  }
  EXPECT_FALSE(s.document().canUndo());
}

TEST(ViewerSessionLayers, ASculptInProgressStaysWithItsLayer) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.sculpt().setFrame(9);
  s.sculpt().changeSelection([](Selection& sel) { sel.selectOnly(0); });
  const Eigen::Vector3d p = s.view().carrierWorld().row(0);
  ASSERT_TRUE(s.sculpt().setSelectionMedian(p + Eigen::Vector3d(0, 0.2, 0)));
  ASSERT_TRUE(s.sculpt().editPending());
  ASSERT_TRUE(s.document().renameLayer(0, "body"));  // the same layer: still sculpting it
  EXPECT_TRUE(s.sculpt().editPending());
  EXPECT_NEAR(s.view().carrierWorld()(0, 1), p.y() + 0.2, 1e-12);
  ASSERT_TRUE(s.document().addLayer({}));  // another layer is active: the sculpt is left, undoably
  EXPECT_FALSE(s.sculpt().editPending());
  ASSERT_TRUE(s.document().undo());
  EXPECT_EQ(s.sculpt().activeLayer(), 0);
  EXPECT_TRUE(s.sculpt().editPending());
  EXPECT_NEAR(s.view().carrierWorld()(0, 1), p.y() + 0.2, 1e-12);
}

TEST(ViewerSessionChannels, CreateKeyInterpolateAndRemove) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  ASSERT_TRUE(s.document().addChannel("exhale", s.view().frame(), 0.0, scene::Interpolation::Linear)) << s.error();
  EXPECT_FALSE(s.document().addChannel("exhale", s.view().frame(), 1.0, scene::Interpolation::Linear));  // taken
  EXPECT_FALSE(s.document().addChannel("", s.view().frame(), 1.0, scene::Interpolation::Linear));
  s.sculpt().setFrame(17);
  ASSERT_TRUE(s.document().keyChannel("exhale", s.view().frame(), 2.0)) << s.error();
  // Linear from (1, 0) to (17, 2): frame f is (f - 1) / 8.
  std::vector<double> curve = s.view().channelCurve("exhale");
  ASSERT_EQ(curve.size(), 17u);
  for (int f = 1; f <= 17; ++f) EXPECT_NEAR(curve[f - 1], (f - 1) / 8.0, 1e-12) << f;
  ASSERT_TRUE(s.document().setChannelInterpolation("exhale", scene::Interpolation::Step));
  curve = s.view().channelCurve("exhale");
  EXPECT_EQ(curve[8], 0.0);  // held from the first key
  EXPECT_EQ(curve[16], 2.0);
  s.sculpt().setFrame(5);
  EXPECT_FALSE(s.document().removeChannelKey("exhale", s.view().frame()));  // no key at frame 5
  s.sculpt().setFrame(17);
  ASSERT_TRUE(s.document().removeChannelKey("exhale", s.view().frame()));
  s.sculpt().setFrame(1);
  EXPECT_FALSE(s.document().removeChannelKey("exhale", s.view().frame()));  // the last key: remove the channel instead
  EXPECT_NE(s.error().find("remove the channel"), std::string::npos) << s.error();
  EXPECT_EQ(s.view().channelCurve("exhale"), std::vector<double>(17, 0.0));
  ASSERT_TRUE(s.document().renameChannel("exhale", "breath"));
  EXPECT_TRUE(s.view().channelCurve("exhale").empty());
  ASSERT_TRUE(s.document().removeChannel("breath"));
  EXPECT_TRUE(s.document().scene().animation.channels.empty());

  // Back through every step: the curve as it was after each.
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(s.document().undo());  // the removal, the rename
  EXPECT_EQ(s.view().channelCurve("exhale"), std::vector<double>(17, 0.0));
  ASSERT_TRUE(s.document().undo());  // the key removal
  EXPECT_EQ(s.view().channelCurve("exhale")[16], 2.0);
  ASSERT_TRUE(s.document().undo());  // step
  EXPECT_NEAR(s.view().channelCurve("exhale")[8], 1.0, 1e-12);
  ASSERT_TRUE(s.document().undo());  // the key at 17
  EXPECT_EQ(s.view().channelCurve("exhale"), std::vector<double>(17, 0.0));
  ASSERT_TRUE(s.document().undo());  // the channel
  EXPECT_TRUE(s.document().scene().animation.channels.empty());
  EXPECT_FALSE(s.document().canUndo());
}

TEST(ViewerSessionChannels, AChannelFeatureReadsAnExistingChannelOrANewOne) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.sculpt().setFrame(4);
  // No channel yet: one is made for the feature, never `channel "" not found`.
  ASSERT_TRUE(s.document().readChannel(0, 1, "", s.view().frame())) << s.error();
  ASSERT_EQ(s.document().scene().animation.channels.count("channel"), 1u);
  EXPECT_EQ(s.document().scene().animation.channels.at("channel").keys.at(0).frame, 4.0);
  const scene::Feature& f = s.document().scene().layers[0].poseSpace.features[1];
  EXPECT_EQ(f.kind, scene::FeatureKind::Channel);
  EXPECT_EQ(f.channel, "channel");
  EXPECT_EQ(s.document().rig().poseSpace(0).dimensionNames.back(), "channel");

  // The channel drives the pose: its raw dimension is the keyed curve. Two
  // monotone keys are a straight line (both slopes are the secant), held
  // beyond the keys.
  s.sculpt().setFrame(12);
  ASSERT_TRUE(s.document().keyChannel("channel", s.view().frame(), 3.0));
  for (int frame : {1, 4, 6, 8, 12, 17}) {
    const double expected = frame <= 4 ? 0.0 : frame >= 12 ? 3.0 : 3.0 * (frame - 4) / 8.0;
    EXPECT_NEAR(s.document().rig().rawPose(0, frame)(1), expected, 1e-12) << frame;
    EXPECT_NEAR(s.view().channelCurve("channel")[frame - 1], expected, 1e-12) << frame;
  }

  // Renaming follows into the feature; removing is refused while it is read.
  ASSERT_TRUE(s.document().renameChannel("channel", "breath"));
  EXPECT_EQ(s.document().scene().layers[0].poseSpace.features[1].channel, "breath");
  EXPECT_FALSE(s.document().removeChannel("breath"));
  EXPECT_NE(s.error().find("layers[0]"), std::string::npos) << s.error();

  const nlohmann::json doc = savedJson(s, "channels");
  const nlohmann::json& curve = doc["animation"]["channels"]["breath"];
  EXPECT_EQ(curve["keys"], nlohmann::json::parse("[[4, 0], [12, 3]]"));
  EXPECT_EQ(curve["interpolation"], "monotone");
  EXPECT_EQ(doc["layers"][0]["pose"]["features"][1], nlohmann::json::parse(R"({"type": "channel", "name": "breath"})"));

  for (int i = 0; i < 3; ++i) ASSERT_TRUE(s.document().undo());  // rename, key, the new channel
  EXPECT_TRUE(s.document().scene().animation.channels.empty());
  EXPECT_EQ(s.document().scene().layers[0].poseSpace.features[1].kind, scene::FeatureKind::Velocity);
  EXPECT_EQ(s.document().rig().poseSpace(0).dimensionNames.back(), "velocity.y");
}
