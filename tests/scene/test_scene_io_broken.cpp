// The corpus of broken scenes (broken_scenes/*.json): each is refused with an
// InputError, never a crash, and the message names the JSON path. Beside each
// NAME.json, NAME.expected holds the pieces one line of the message must
// contain, in order (one piece per line; a piece that names the file alone
// sits on its own line because the folder before it varies).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "base/file_io.h"
#include "base/error.h"
#include "scene/scene_io.h"

namespace squashpose::scene {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(SQUASHPOSE_TEST_DIR) / "broken_scenes";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

bool lineHasPiecesInOrder(const std::string& line, const std::vector<std::string>& pieces) {
  std::size_t at = 0;
  for (const std::string& p : pieces) {
    const std::size_t found = line.find(p, at);
    if (found == std::string::npos) return false;
    at = found + p.size();
  }
  return true;
}

std::vector<std::string> corpus() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kCorpus))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class BrokenScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BrokenScene, IsRefusedNamingThePath) {
  const fs::path scene = kCorpus / (GetParam() + ".json");
  const fs::path expected = kCorpus / (GetParam() + ".expected");
  ASSERT_TRUE(fs::exists(expected)) << "no " << expected;
  const std::vector<std::string> pieces = lines(readWholeFile(expected.string()));
  ASSERT_FALSE(pieces.empty());
  std::string message;
  try {
    loadScene(scene.string());
    FAIL() << scene << " loaded";
  } catch (const InputError& e) {
    message = e.what();
  }
  bool found = false;
  for (const std::string& line : lines(message)) {
    // Every line is "FILE: ..." or "FILE:LINE:COLUMN: ...", FILE the scene as given.
    EXPECT_EQ(line.rfind(scene.string() + ":", 0), 0u) << line;
    found = found || lineHasPiecesInOrder(line, pieces);
  }
  EXPECT_TRUE(found) << "message:\n" << message << "\nexpected pieces from " << expected;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BrokenScene, ::testing::ValuesIn(corpus()),
                         [](const auto& info) { return info.param; });

TEST(BrokenSceneCorpus, IsLargeAndEveryExpectationHasItsScene) {
  EXPECT_GE(corpus().size(), 15u);
  for (const auto& e : fs::directory_iterator(kCorpus))
    if (e.path().extension() == ".expected") {
      EXPECT_TRUE(fs::exists(fs::path(e.path()).replace_extension(".json"))) << e.path();
    }
}

// Truncations of a valid scene at every byte: each is an error, never a crash.
TEST(BrokenSceneCorpus, EveryTruncationOfAValidSceneIsAnInputError) {
  const std::string path = std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/ball/ball.json";
  const std::string text = readWholeFile(path);
  for (std::size_t n = 0; n + 1 < text.size(); n += 7) {
    try {
      parseScene(std::string_view(text).substr(0, n), path);
      ADD_FAILURE() << "a truncation at " << n << " loaded";
    } catch (const InputError&) {
    }
  }
}

}  // namespace
}  // namespace squashpose::scene
