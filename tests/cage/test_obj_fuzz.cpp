// Whatever the bytes, parseObj returns a cage or throws InputError: random
// bytes, random OBJ-like tokens, truncations and single-byte mutations of a
// valid tagged file.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "cage/cage_io.h"
#include "base/error.h"

namespace squashpose::cage {
namespace {

// Returns true when parsed, false when refused; any other outcome fails.
bool parsesOrRefuses(const std::string& text) {
  try {
    LoadReport report;
    const Cage cage = parseObj(text, "fuzz.obj", &report);
    EXPECT_GT(cage.vertexCount(), 0);
    EXPECT_GT(cage.faceCount(), 0);
    return true;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("fuzz.obj:", 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return false;
  }
}

const std::string kValid =
    "# tagged\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
    "f 1/1 2/2 3/3 4/4\nf 2//1 5//1 6//1 3//1\nf -4 -1 -3\n"
    "t crease 2/1/0 0 1 10\nt crease 4/2/0 1 4 4 5 1 2\nt corner 1/1/0 3 2\n"
    "t hole 1/0/0 1\nt interpolateboundary 1/0/0 1\nt creasemethod 0/0/1 chaikin\n"
    "t smoothtriangles 0/0/1 smooth\n";

TEST(ObjFuzz, ValidSeedParses) { EXPECT_TRUE(parsesOrRefuses(kValid)); }

TEST(ObjFuzz, EveryTruncation) {
  for (std::size_t n = 0; n <= kValid.size(); ++n) parsesOrRefuses(kValid.substr(0, n));
}

TEST(ObjFuzz, SingleByteMutations) {
  std::mt19937 random(7);
  static const char kAlphabet[] = "0123456789-+./ \n\t#eEnaifvt\x00\xff";
  const std::string alphabet(kAlphabet, sizeof kAlphabet - 1);  // keeps the NUL byte
  for (int i = 0; i < 20000; ++i) {
    std::string text = kValid;
    const int edits = 1 + static_cast<int>(random() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = random() % text.size();
      switch (random() % 3) {
        case 0:
          text[at] = alphabet[random() % alphabet.size()];
          break;
        case 1:
          text.erase(at, 1 + random() % 8);
          break;
        default:
          text.insert(at, 1, alphabet[random() % alphabet.size()]);
          break;
      }
      if (text.empty()) text.push_back('v');
    }
    parsesOrRefuses(text);
  }
}

TEST(ObjFuzz, RandomBytes) {
  std::mt19937 random(11);
  for (int i = 0; i < 5000; ++i) {
    std::string text(random() % 200, '\0');
    for (char& c : text) c = static_cast<char>(random() & 0xff);
    EXPECT_FALSE(parsesOrRefuses(text));
  }
}

TEST(ObjFuzz, RandomTokens) {
  std::mt19937 random(13);
  const char* tokens[] = {"v",     "f",          "t",           "crease", "corner", "hole", "interpolateboundary",
                          "2/1/0", "1/1/0",      "1/0/0",       "0",      "1",      "2",    "3",
                          "-1",    "-7",         "1e309",       "nan",    "1/2/3",  "1//2", "//",
                          "/",     "4294967297", "-2147483649", "\n",     "\n",     "\n"};
  int parsed = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    const int n = static_cast<int>(random() % 40);
    for (int k = 0; k < n; ++k) {
      text += tokens[random() % std::size(tokens)];
      text += ' ';
    }
    parsed += parsesOrRefuses(text) ? 1 : 0;
  }
  RecordProperty("parsed", parsed);
}

}  // namespace
}  // namespace squashpose::cage
