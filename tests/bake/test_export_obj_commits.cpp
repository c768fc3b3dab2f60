// The OBJ sequence's background commits: every file in place after finish(),
// in the order handed over; a failure reported to the bake; nothing half-done
// left behind when the bake stops early.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bake/export_obj_sequence_commits.h"
#include "bake/test_export_scene.h"
#include "base/error.h"

namespace sp = squashpose;
using squashpose::bake::detail::BackgroundCommits;
namespace fs = std::filesystem;

namespace {

// "f3" (built by appending: GCC 12 misreports "f" + std::string under -Wrestrict).
std::string numbered(const char* prefix, int k) {
  std::string name = prefix;
  name += std::to_string(k);
  return name;
}

std::unique_ptr<sp::AtomicFile> written(const fs::path& path, const std::string& bytes) {
  auto file = std::make_unique<sp::AtomicFile>(path.string());
  file->write(bytes);
  return file;
}

TEST(ObjCommits, PutsEveryFileInPlaceInOrder) {
  const fs::path dir = sp::test::freshDir("obj-commits");
  std::vector<std::string> order;
  {
    // At each commit, the newest file in place (names sort as they were handed over).
    auto newestInPlace = [&] {
      std::string newest;
      for (const std::string& name : sp::test::listDir(dir))
        if (name.find(".tmp") == std::string::npos) newest = name;
      order.push_back(newest);
    };
    BackgroundCommits commits(2, newestInPlace);
    for (int k = 0; k < 7; ++k) commits.add(written(dir / numbered("f", k), std::string(k, 'x')));
    commits.finish();
    EXPECT_EQ(order.size(), 7u);
  }
  std::vector<std::string> names;
  for (int k = 0; k < 7; ++k) {
    names.push_back(numbered("f", k));
    EXPECT_EQ(sp::test::fileBytes(dir / names.back()), std::string(k, 'x'));
  }
  EXPECT_EQ(sp::test::listDir(dir), names);  // no temporaries
  EXPECT_EQ(order, names);
}

TEST(ObjCommits, AFailedCommitReachesTheBakeAndStopsTheRest) {
  const fs::path dir = sp::test::freshDir("obj-commits-failed");
  fs::create_directories(dir / "gone");
  BackgroundCommits commits(4, {});
  auto first = written(dir / "gone" / "a.obj", "a");
  fs::remove_all(dir / "gone");  // its rename can only fail
  commits.add(std::move(first));
  EXPECT_THROW(
      {
        for (int k = 0; k < 100; ++k) commits.add(written(dir / numbered("b", k), "b"));
        commits.finish();
      },
      sp::InputError);
  EXPECT_THROW(commits.finish(), sp::InputError);
}

TEST(ObjCommits, WithoutFinishNothingWaitingIsPutInPlace) {
  const fs::path dir = sp::test::freshDir("obj-commits-dropped");
  {
    BackgroundCommits commits(64, {});
    for (int k = 0; k < 20; ++k) commits.add(written(dir / numbered("f", k), "x"));
  }
  // Whatever was committed before the end is whole; nothing else is left.
  for (const std::string& name : sp::test::listDir(dir)) {
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
    EXPECT_EQ(sp::test::fileBytes(dir / name), "x");
  }
}

}  // namespace
