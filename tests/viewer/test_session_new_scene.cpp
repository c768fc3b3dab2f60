// A session started from a bare cage: the starter scene of `squashpose init`,
// untitled until saved as; the saved scene reloads (the loader checks every
// path and key on its own) and is the starter scene `init` writes.
#include <gtest/gtest.h>

#include <filesystem>

#include "scene/scene_io.h"
#include "scene/starter_scene.h"
#include "session_fixtures.h"
#include "viewer/core/session.h"

using namespace squashpose;
using namespace squashpose::viewer;
namespace fs = std::filesystem;

TEST(ViewerNewScene, ABareCageOpensAsAnUntitledStarterScene) {
  const fs::path dir = fixtures::copyAsset("cages", "new-scene");
  Session s;
  ASSERT_TRUE(s.open((dir / "ball.obj").string())) << s.error();
  EXPECT_TRUE(s.document().untitled());
  EXPECT_TRUE(s.document().modified());  // nothing of it is on disk yet
  EXPECT_EQ(s.document().scene().path, (dir / "ball.json").string());
  ASSERT_EQ(s.document().scene().layers.size(), 1u);
  EXPECT_EQ(s.document().scene().layers[0].name, "squash-stretch");
  EXPECT_EQ(s.document().rig().frames().first, 1);
  EXPECT_EQ(s.document().rig().frames().last, 48);
  EXPECT_EQ(s.view().carrierPointCount(), s.document().scene().cage.vertexCount());

  // Save refuses: the artist says where first.
  EXPECT_FALSE(s.document().save());
  EXPECT_NE(s.error().find("save as"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "ball.json"));

  const fs::path saved = dir / "shots" / "jump.json";
  ASSERT_TRUE(s.document().saveAs(saved.string())) << s.error();
  EXPECT_FALSE(s.document().untitled());
  EXPECT_FALSE(s.document().modified());
  EXPECT_TRUE(s.document().save()) << s.error();

  const scene::Scene reloaded = scene::loadScene(saved.string());
  EXPECT_EQ(reloaded.cagePath, "../ball.obj");
  EXPECT_EQ(reloaded.cage.vertexCount(), s.document().scene().cage.vertexCount());
  // The same document `squashpose init ball.obj -o shots/jump.json` writes.
  const scene::Scene init = scene::makeStarterScene((dir / "ball.obj").string(), saved.string());
  EXPECT_EQ(scene::sceneToJson(reloaded), scene::sceneToJson(init));
}

TEST(ViewerNewScene, ACageThatDoesNotLoadKeepsWhatWasOpen) {
  const fs::path dir = fixtures::copyAsset("cages", "new-scene-bad");
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  EXPECT_FALSE(s.open((dir / "missing.obj").string()));
  EXPECT_NE(s.error().find("missing.obj"), std::string::npos) << s.error();
  EXPECT_EQ(s.document().scene().layers[0].name, "squash");
  EXPECT_FALSE(s.document().untitled());
  // Upper-case extensions are cages too.
  fs::copy_file(dir / "tri_cage.obj", dir / "TRI.OBJ");
  ASSERT_TRUE(s.open((dir / "TRI.OBJ").string())) << s.error();
  EXPECT_TRUE(s.document().untitled());
  // Opening a saved scene afterwards is titled again.
  ASSERT_TRUE(s.setScene(fixtures::bounceScene()));
  EXPECT_FALSE(s.document().untitled());
}

// A glTF character opens as `squashpose init` makes its scene; the Clip menu
// shows the same instances on another clip as `bake --clip` does; the
// tracker's joint is one of the skin's, by name.
TEST(ViewerNewScene, AGltfCharacterOpensOnItsClipAndShowsTheOthers) {
  const fs::path dir = fixtures::copyAsset("fox", "new-scene-gltf");
  Session s;
  ASSERT_TRUE(s.open((dir / "Fox.gltf").string())) << s.error();
  EXPECT_TRUE(s.document().untitled());
  const scene::Scene& opened = s.document().scene();
  EXPECT_EQ(opened.cage.vertexCount(), 290);
  EXPECT_EQ(opened.animation.gltf.clip, "Survey");  // the file's first clip, as init takes it
  EXPECT_EQ(opened.layers[0].poseSpace.tracker.kind, scene::TrackerKind::Joint);
  // The same document `squashpose init Fox.gltf` writes.
  const scene::Scene init = scene::makeStarterScene((dir / "Fox.gltf").string(), (dir / "Fox.json").string());
  EXPECT_EQ(scene::sceneToJson(opened), scene::sceneToJson(init));

  // The Fox's own scene, on the Walk; shown on the Run, then back.
  ASSERT_TRUE(s.open((dir / "fox.json").string())) << s.error();
  EXPECT_EQ(s.view().timeline().last(), 18);
  s.view().timeline().setFrame(12);
  ASSERT_TRUE(s.showClip("Run")) << s.error();
  EXPECT_EQ(s.document().scene().animation.gltf.clip, "Run");
  EXPECT_EQ(s.document().scene().animation.gltf.scalesClip, "Walk");
  EXPECT_EQ(s.document().rig().frames().last, 29);  // 1.158 s at 24 fps, as bake --clip Run
  EXPECT_EQ(s.view().timeline().last(), 29);
  EXPECT_EQ(s.view().timeline().frame(), 12);
  EXPECT_TRUE(s.document().modified());
  EXPECT_FALSE(s.showClip("Trot"));
  EXPECT_NE(s.error().find("show clip 'Trot' refused: "), std::string::npos) << s.error();
  EXPECT_EQ(s.document().scene().animation.gltf.clip, "Run");
  ASSERT_TRUE(s.showClip("Walk")) << s.error();
  EXPECT_EQ(s.view().timeline().last(), 18);
  // Showing a clip is an undo step: undo shows the one before, with its frames
  // and the frame the timeline was on; redo shows it again.
  s.view().timeline().setFrame(17);
  ASSERT_TRUE(s.document().undo());
  EXPECT_EQ(s.document().scene().animation.gltf.clip, "Run");
  EXPECT_EQ(s.document().scene().animation.gltf.scalesClip, "Walk");
  EXPECT_EQ(s.document().rig().frames().last, 29);
  EXPECT_EQ(s.view().timeline().last(), 29);
  EXPECT_EQ(s.view().timeline().frame(), 12);  // where it was when Walk was shown
  ASSERT_TRUE(s.document().undo());
  EXPECT_EQ(s.document().scene().animation.gltf.clip, "Walk");
  EXPECT_EQ(s.document().rig().frames().last, 18);
  EXPECT_EQ(s.view().timeline().last(), 18);
  EXPECT_EQ(s.view().timeline().frame(), 12);
  EXPECT_FALSE(s.document().canUndo());
  ASSERT_TRUE(s.document().redo());
  EXPECT_EQ(s.document().scene().animation.gltf.clip, "Run");
  EXPECT_EQ(s.view().timeline().last(), 29);
  ASSERT_TRUE(s.document().redo());
  EXPECT_EQ(s.document().scene().animation.gltf.clip, "Walk");
  EXPECT_EQ(s.view().timeline().last(), 18);
  EXPECT_EQ(s.view().timeline().frame(), 17);

  // The tracker's joint: another of the skin's is taken, a name it lacks refused.
  EXPECT_TRUE(s.document().editLayer(
      0, [](scene::Layer& l) { l.poseSpace.tracker.joint = "b_Spine01_02"; }, "track joint"))
      << s.error();
  EXPECT_EQ(s.document().scene().layers[0].poseSpace.tracker.joint, "b_Spine01_02");
  EXPECT_FALSE(s.document().editLayer(
      0, [](scene::Layer& l) { l.poseSpace.tracker.joint = "tail"; }, "track joint"));
  EXPECT_NE(s.error().find("no joint named \"tail\""), std::string::npos) << s.error();
  EXPECT_EQ(s.document().scene().layers[0].poseSpace.tracker.joint, "b_Spine01_02");
}
