#pragma once
// Geometry of the overlays, computed from topology once and positioned per
// frame: the cage's edges, the lattice's grid edges.
#include <array>
#include <utility>
#include <vector>

#include "cage/cage.h"

namespace squashpose::viewer {

/// Unique undirected edges of the cage's faces (holes included: the cage is
/// the control hull the artist edits), as vertex index pairs, sorted.
std::vector<std::pair<int, int>> cageEdges(const cage::Cage& cage);

/// Edges between neighbouring lattice points, x fastest as in deformer::Lattice.
std::vector<std::pair<int, int>> latticeEdges(const std::array<int, 3>& points);

}  // namespace squashpose::viewer
