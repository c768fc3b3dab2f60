#pragma once
// Sculpt files: an OBJ whose `v` lines are the carrier's points in dof order.
// Lattice sculpts have no faces, which the cage reader refuses (an empty mesh),
// so points are read here; faces, when present, are left to the caller.
#include <string>
#include <string_view>

#include "cage/cage.h"

namespace squashpose::scene {

struct PointFile {
  cage::Points3d points;  ///< #v lines by 3, in file order
  bool hasFaces = false;  ///< the file has `f` lines
};

/// Reads the `v x y z [w]` lines of OBJ text; every other line is ignored.
/// Throws InputError "NAME:LINE: ..." for a bad `v` line or a non-finite number.
PointFile parsePointFile(std::string_view text, const std::string& name);

/// OBJ text of bare points: a comment line, then `v x y z` per row, numbers in
/// the shortest form that reads back exactly.
std::string writePointFile(const cage::Points3d& points, const std::string& comment);

}  // namespace squashpose::scene
