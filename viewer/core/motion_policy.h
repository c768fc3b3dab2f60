#pragma once
// What the viewer does while the frame is changing (playing or scrubbing) and
// a frame takes longer to show than the scene's rate allows: Blender's
// "Frame Dropping" keeps time by skipping frames; lowering the level keeps
// every frame at a coarser surface. The user chooses; idle, the surface is
// always at the display level.
#include <array>

#include "base/name_table.h"

namespace squashpose::viewer {

enum class MotionPolicy { SkipFrames, LowerLevel };

/// The policy's names in the Display panel, one row per value.
inline constexpr std::array<Named<MotionPolicy>, 2> kMotionPolicyNames = {{
    {"skip frames", MotionPolicy::SkipFrames},
    {"lower level", MotionPolicy::LowerLevel},
}};

}  // namespace squashpose::viewer
