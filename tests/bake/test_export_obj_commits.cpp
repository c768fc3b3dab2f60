// The OBJ sequence's background commits: every file in place after finish(),
// by one committer or several; a failure reported to the bake; nothing half-done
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

TEST(ObjCommits, PutsEveryFileInPlace) {
  for (int committers : {1, 4}) {
    const fs::path dir = sp::test::freshDir("obj-commits");
    int reports = 0, reporting = 0, overlapped = 0;
    {
      // Each report comes after its file is in place, one report at a time.
      auto committed = [&] {
        if (reporting++ > 0) ++overlapped;
        int inPlace = 0;
        for (const std::string& name : sp::test::listDir(dir))
          if (name.find(".tmp") == std::string::npos) ++inPlace;
        EXPECT_GE(inPlace, ++reports);
        --reporting;
      };
      BackgroundCommits commits(committers, 2, committed);
      for (int k = 0; k < 7; ++k) commits.add(written(dir / numbered("f", k), std::string(k, 'x')));
      commits.finish();
      EXPECT_EQ(reports, 7);
      EXPECT_EQ(overlapped, 0);
    }
    std::vector<std::string> names;
    for (int k = 0; k < 7; ++k) {
      names.push_back(numbered("f", k));
      EXPECT_EQ(sp::test::fileBytes(dir / names.back()), std::string(k, 'x'));
    }
    EXPECT_EQ(sp::test::listDir(dir), names) << committers << " committers";  // no temporaries
  }
}

TEST(ObjCommits, AFailedCommitReachesTheBakeAndStopsTheRest) {
  const fs::path dir = sp::test::freshDir("obj-commits-failed");
  fs::create_directories(dir / "gone");
  BackgroundCommits commits(1, 4, {});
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
    BackgroundCommits commits(1, 64, {});
    for (int k = 0; k < 20; ++k) commits.add(written(dir / numbered("f", k), "x"));
  }
  // Whatever was committed before the end is whole; nothing else is left.
  for (const std::string& name : sp::test::listDir(dir)) {
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
    EXPECT_EQ(sp::test::fileBytes(dir / name), "x");
  }
}

}  // namespace
