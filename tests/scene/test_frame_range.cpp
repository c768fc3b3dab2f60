// The one rule for a frame range a caller asks for (docs/design.md 3.8): a
// non-empty part of the shot, both ends included, else an InputError in the
// library's words. Checked at the edges a user reaches: first-1, first, last,
// last+1, a reversed range, one-frame shots and shots before frame 0.
#include <gtest/gtest.h>

#include <string>

#include "base/error.h"
#include "scene/frame_range.h"

namespace {

using squashpose::InputError;
using squashpose::scene::FrameRange;
using squashpose::scene::requireFramesInShot;

std::string refusal(FrameRange frames, FrameRange shot) {
  try {
    requireFramesInShot(frames, shot);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FramesInShot, BothEndsOfTheShotAreInside) {
  const FrameRange shot{1, 96};
  EXPECT_EQ(refusal({1, 96}, shot), "");
  EXPECT_EQ(refusal({1, 1}, shot), "");
  EXPECT_EQ(refusal({96, 96}, shot), "");
  EXPECT_EQ(refusal({2, 95}, shot), "");
}

TEST(FramesInShot, OneFrameBeyondEitherEndIsRefused) {
  const FrameRange shot{1, 96};
  EXPECT_EQ(refusal({0, 96}, shot), "frame range 0:96: outside the shot's frames 1:96");
  EXPECT_EQ(refusal({1, 97}, shot), "frame range 1:97: outside the shot's frames 1:96");
  EXPECT_EQ(refusal({0, 0}, shot), "frame range 0:0: outside the shot's frames 1:96");
  EXPECT_EQ(refusal({97, 97}, shot), "frame range 97:97: outside the shot's frames 1:96");
}

TEST(FramesInShot, AReversedRangeIsRefusedAsSuch) {
  EXPECT_EQ(refusal({5, 4}, {1, 96}), "frame range 5:4: the first frame is after the last");
  // Reversed and outside: the reversal is what the user got wrong first.
  EXPECT_EQ(refusal({200, 100}, {1, 96}), "frame range 200:100: the first frame is after the last");
}

TEST(FramesInShot, OneFrameShots) {
  const FrameRange shot{7, 7};
  EXPECT_EQ(refusal({7, 7}, shot), "");
  EXPECT_EQ(refusal({6, 7}, shot), "frame range 6:7: outside the shot's frames 7:7");
  EXPECT_EQ(refusal({7, 8}, shot), "frame range 7:8: outside the shot's frames 7:7");
}

TEST(FramesInShot, ShotsBeforeFrameZero) {
  const FrameRange shot{-3, 2};
  EXPECT_EQ(refusal({-3, 2}, shot), "");
  EXPECT_EQ(refusal({-4, 0}, shot), "frame range -4:0: outside the shot's frames -3:2");
}

}  // namespace
