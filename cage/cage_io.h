#pragma once
// Reading and writing cages. OBJ is read by this project's own parser (OpenMesh's
// OBJ reader may merge or duplicate vertices, which would silently renumber the
// degrees of freedom); OFF and PLY go through OpenMesh and are checked to keep
// the file's vertex order.
#include <string>
#include <string_view>
#include <vector>

#include "cage/cage.h"

namespace squashpose::cage {

/// A problem that does not stop loading (e.g. a non-manifold edge OpenSubdiv
/// can still refine). Each is one line naming the file.
struct LoadReport {
  std::vector<std::string> warnings;
};

/// Reads an OBJ (with OpenSubdiv's `t` tags), OFF or PLY file, chosen by
/// extension, and validates it. Throws InputError ("file:line: what") on any
/// problem; never crashes whatever the bytes.
Cage loadCage(const std::string& path, LoadReport* report = nullptr);

/// Parses OBJ text; `name` is used in messages in place of a file name.
Cage parseObj(std::string_view text, const std::string& name, LoadReport* report = nullptr);

/// OBJ text of a cage with its tags; parseObj(writeObjText(c)) == c.
std::string writeObjText(const Cage& cage);

/// Writes atomically (temporary file, then rename). Throws InputError if the
/// destination cannot be written.
void saveObj(const Cage& cage, const std::string& path);

/// Checks everything DESIGN.md §5 lists (indices, repeated vertices, tags,
/// sharpness, Loop on non-triangles, empty mesh, NaN). Throws InputError naming
/// `name`; fills report with non-fatal findings (non-manifold edges/vertices).
void validateCage(const Cage& cage, const std::string& name, LoadReport* report = nullptr);

}  // namespace squashpose::cage
