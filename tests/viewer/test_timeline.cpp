#include <gtest/gtest.h>

#include <vector>

#include "viewer/core/timeline.h"

using namespace squashpose::viewer;

TEST(ViewerTimeline, StepClampsAndStopsPlayback) {
  Timeline t;
  t.setRange(1, 10, 24);
  EXPECT_EQ(t.frame(), 1);
  EXPECT_FALSE(t.step(-1));
  EXPECT_TRUE(t.step(3));
  EXPECT_EQ(t.frame(), 4);
  t.togglePlay();
  t.step(100);
  EXPECT_EQ(t.frame(), 10);
  EXPECT_FALSE(t.playing());
}

TEST(ViewerTimeline, PlaybackFollowsWallClockAndLoops) {
  Timeline t;
  t.setRange(1, 10, 24);
  t.togglePlay();
  EXPECT_FALSE(t.tick(0.5 / 24));
  EXPECT_TRUE(t.tick(0.6 / 24));  // 1.1 periods in total
  EXPECT_EQ(t.frame(), 2);
  t.tick(3.0 / 24 + 1e-9);  // slow frame: three periods at once are not lost
  EXPECT_EQ(t.frame(), 5);
  t.tick(6.0 / 24 + 1e-9);  // 5 + 6 = 11 -> wraps to 1
  EXPECT_EQ(t.frame(), 1);
}

TEST(ViewerTimeline, NotPlayingDoesNotAdvance) {
  Timeline t;
  t.setRange(1, 10, 24);
  EXPECT_FALSE(t.tick(1.0));
  EXPECT_EQ(t.frame(), 1);
}

TEST(ViewerTimeline, PreviousAndNextInstanceFrames) {
  Timeline t;
  t.setRange(1, 100, 24);
  t.setFrame(30);
  const std::vector<int> frames{50, 10, 30, 80};
  EXPECT_EQ(t.nextOf(frames), 50);
  EXPECT_EQ(t.previousOf(frames), 10);
  t.setFrame(90);
  EXPECT_EQ(t.nextOf(frames), 90);  // none after: stay
  EXPECT_EQ(t.previousOf(frames), 80);
}

TEST(ViewerTimeline, RangeChangeClampsTheFrame) {
  Timeline t;
  t.setRange(1, 100, 24);
  t.setFrame(90);
  t.setRange(1, 48, 30);
  EXPECT_EQ(t.frame(), 48);
  EXPECT_EQ(t.fps(), 30);
}
