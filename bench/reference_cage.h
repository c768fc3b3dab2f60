#pragma once
// The reference cage of docs/design.md §6, shared by the benchmarks.
#include "cage/cage.h"

namespace squashpose::bench {

/// A quad sphere: a cube with k x k quads per side, vertices shared along the
/// cube's edges and corners, projected to the unit sphere. 6k² faces and
/// 6k² + 2 vertices (k = 41: 10,086 faces, 10,088 vertices); the 8 cube corners
/// are the only extraordinary vertices (valence 3). Catmull-Clark, no tags,
/// faces wound outward. k >= 1.
cage::Cage makeQuadSphere(int k);

}  // namespace squashpose::bench
