#include "scene/frame_range.h"

#include "base/error.h"

namespace squashpose::scene {

std::string frameRangeText(FrameRange frames) {
  return std::to_string(frames.first) + ":" + std::to_string(frames.last);
}

void requireFramesInShot(FrameRange frames, FrameRange shot) {
  if (frames.first > frames.last)
    throw InputError("frame range " + frameRangeText(frames) + ": the first frame is after the last");
  if (frames.first < shot.first || frames.last > shot.last)
    throw InputError("frame range " + frameRangeText(frames) + ": outside the shot's frames " + frameRangeText(shot));
}

}  // namespace squashpose::scene
