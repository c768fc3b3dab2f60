#pragma once
// Enclosed volume of a triangle mesh by the divergence theorem: the sum of the
// signed volumes of the tetrahedra (origin, a, b, c). Exact for closed meshes
// whatever the origin; for a surface with holes it is the volume closed by
// fans through the origin, which is still a fair measure of change over time.
#include <cstdint>
#include <span>

#include "cage/cage.h"

namespace squashpose::viewer {

/// positions: #V by 3; triangles: 3 indices each, into positions. Counter-
/// clockwise outward faces give a positive volume.
double meshVolume(const cage::Points3f& positions, std::span<const std::uint32_t> triangles);

}  // namespace squashpose::viewer
