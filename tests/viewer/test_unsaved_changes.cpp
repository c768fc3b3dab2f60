// Quit, open and reload ask before throwing unsaved edits away.
#include <gtest/gtest.h>

#include "session_fixtures.h"
#include "viewer/core/session.h"
#include "viewer/core/unsaved_changes.h"

using namespace squashpose;
using namespace squashpose::viewer;

namespace {
using Kind = DiscardingAction::Kind;
using Answer = UnsavedChangesGuard::Answer;
}  // namespace

TEST(ViewerUnsavedChanges, NothingUnsavedGoesAheadAtOnce) {
  Session s;
  UnsavedChangesGuard guard;
  EXPECT_TRUE(guard.request(s.document(), {Kind::Quit, {}}));  // no scene
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  EXPECT_TRUE(guard.request(s.document(), {Kind::Open, "other.json"}));
  EXPECT_FALSE(guard.asking());
}

TEST(ViewerUnsavedChanges, ReloadWithEditsAsksAndCancelKeepsThem) {
  const std::filesystem::path dir = fixtures::copyAsset("ball", "reload");
  const std::string path = (dir / "ball.json").string();
  Session s;
  ASSERT_TRUE(s.open(path)) << s.error();
  s.sculpt().setFrame(30);
  ASSERT_TRUE(s.sculpt().storeNullInstance());
  const std::size_t edited = s.document().scene().layers[0].instances.size();
  UnsavedChangesGuard guard;
  EXPECT_FALSE(guard.request(s.document(), {Kind::Open, path}));
  ASSERT_TRUE(guard.asking());
  EXPECT_EQ(guard.pending().path, path);
  EXPECT_FALSE(guard.answer(s.document(), Answer::Cancel).has_value());
  EXPECT_FALSE(guard.asking());
  EXPECT_TRUE(s.document().modified());
  EXPECT_EQ(s.document().scene().layers[0].instances.size(), edited);
}

TEST(ViewerUnsavedChanges, DiscardGoesAheadWithoutSaving) {
  const std::filesystem::path dir = fixtures::copyAsset("ball", "discard");
  const std::string path = (dir / "ball.json").string();
  Session s;
  ASSERT_TRUE(s.open(path)) << s.error();
  const std::size_t before = s.document().scene().layers[0].instances.size();
  s.sculpt().setFrame(30);
  ASSERT_TRUE(s.sculpt().storeNullInstance());
  UnsavedChangesGuard guard;
  ASSERT_FALSE(guard.request(s.document(), {Kind::Open, path}));
  const auto go = guard.answer(s.document(), Answer::Discard);
  ASSERT_TRUE(go.has_value());
  EXPECT_EQ(go->kind, Kind::Open);
  ASSERT_TRUE(s.open(go->path)) << s.error();
  EXPECT_EQ(s.document().scene().layers[0].instances.size(), before);  // the file was not written
}

TEST(ViewerUnsavedChanges, SaveSavesThenGoesAhead) {
  const std::filesystem::path dir = fixtures::copyAsset("ball", "saveanswer");
  const std::string path = (dir / "ball.json").string();
  Session s;
  ASSERT_TRUE(s.open(path)) << s.error();
  const std::size_t before = s.document().scene().layers[0].instances.size();
  s.sculpt().setFrame(30);
  ASSERT_TRUE(s.sculpt().storeNullInstance());
  UnsavedChangesGuard guard;
  ASSERT_FALSE(guard.request(s.document(), {Kind::Quit, {}}));
  const auto go = guard.answer(s.document(), Answer::Save);
  ASSERT_TRUE(go.has_value());
  EXPECT_EQ(go->kind, Kind::Quit);
  Session reread;
  ASSERT_TRUE(reread.open(path)) << reread.error();
  EXPECT_EQ(reread.document().scene().layers[0].instances.size(), before + 1);
}

TEST(ViewerUnsavedChanges, AFailedSaveKeepsAsking) {
  const std::filesystem::path dir = fixtures::copyAsset("ball", "failedsave");
  const std::filesystem::path path = dir / "ball.json";
  Session s;
  ASSERT_TRUE(s.open(path.string())) << s.error();
  s.sculpt().setFrame(30);
  ASSERT_TRUE(s.sculpt().storeNullInstance());
  // The scene's file is now a folder that is not empty: the save cannot replace it.
  std::filesystem::remove(path);
  std::filesystem::create_directories(path / "in-the-way");
  UnsavedChangesGuard guard;
  ASSERT_FALSE(guard.request(s.document(), {Kind::Quit, {}}));
  EXPECT_FALSE(guard.answer(s.document(), Answer::Save).has_value());
  EXPECT_TRUE(guard.asking());
  EXPECT_FALSE(s.error().empty());
  EXPECT_TRUE(s.document().modified());
}
