#include "scene/frame_range.h"

#include <cmath>
#include <limits>

#include "base/error.h"
#include "base/number_text.h"
#include "base/text_quote.h"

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

FrameRange gltfClipFrames(const cage::GltfCharacter& character, int clip, int first, double fps) {
  const double span = std::round(character.clips[static_cast<std::size_t>(clip)].duration * fps);
  if (!(span + 1 <= kMaxShotFrames) || !(first + span <= std::numeric_limits<int>::max()))
    throw InputError("clip " + quotedToken(cage::gltfClipLabel(character, clip)) + ": " +
                     numberText(character.clips[static_cast<std::size_t>(clip)].duration) + " s at " + numberText(fps) +
                     " fps spans over the limit of " + std::to_string(kMaxShotFrames) + " frames per shot");
  return {first, first + static_cast<int>(span)};
}

}  // namespace squashpose::scene
