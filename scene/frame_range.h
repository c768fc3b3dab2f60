#pragma once
// The one rule for frames a caller asks for (docs/design.md, "Frames outside
// the shot"): a range given to a library entry point — the bake plan, shot
// sampling, the limit-surface tables — lies inside the shot, else it is an
// InputError in these words. Only the Rig's per-frame queries take any frame
// and hold the shot's first or last one (they run per frame and do not throw).
#include <string>

#include "scene/scene.h"

namespace squashpose::scene {

/// "12:40".
std::string frameRangeText(FrameRange frames);

/// Throws InputError "frame range A:B: the first frame is after the last" or
/// "frame range A:B: outside the shot's frames F:L" unless `frames` is a
/// non-empty sub-range of `shot` (its ends included).
void requireFramesInShot(FrameRange frames, FrameRange shot);

/// The frames clip `clip` of `character` spans at `fps` from frame `first`:
/// first .. first + round(duration × fps). Throws InputError "clip 'NAME':
/// ... over the limit of 1000000 frames per shot" for a longer clip.
FrameRange gltfClipFrames(const cage::GltfCharacter& character, int clip, int first, double fps);

}  // namespace squashpose::scene
