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
/// extension (case-insensitive), and validates it. Throws InputError
/// ("file:line: what") on any problem; never crashes whatever the bytes.
/// The returned cage has the default scheme (Catmull-Clark): no file format
/// says which scheme a cage is meant for, so the caller chooses.
Cage loadCage(const std::string& path, LoadReport* report = nullptr);

/// As above, for a cage meant for `scheme`: it is set before validation, so a
/// Loop cage with a non-triangle is refused naming the face's line.
Cage loadCage(const std::string& path, Scheme scheme, LoadReport* report = nullptr);

/// Parses OBJ text; `name` is used in messages in place of a file name.
/// Vertices keep the file's order; faces keep their vertex order (and first
/// vertex). Tags follow OpenSubdiv's regression shapes: `t name nint/nfloat/nstring
/// ints... floats... strings...`, indices 0-based; `t crease` takes pairs of
/// vertices with one sharpness for all or one per pair, `t corner` and `t hole`
/// take any number of indices. Face-varying tags are ignored with a warning
/// (the cage has no face-varying data); hierarchical edits are refused.
Cage parseObj(std::string_view text, const std::string& name, LoadReport* report = nullptr);
Cage parseObj(std::string_view text, const std::string& name, Scheme scheme,
              LoadReport* report = nullptr);

/// Reads an OFF or PLY file through OpenMesh. Refuses (InputError) any file
/// whose vertices or faces OpenMesh could not keep exactly as written (it drops
/// faces with repeated vertices and splits non-manifold faces off onto copied
/// vertices); such a cage can be converted to OBJ, which keeps any topology.
/// OpenMesh 9 reads coordinates as floats, so an ASCII or double-precision file
/// loses digits: report gets a warning saying so (binary float PLY is exact).
/// Its OFF reader accepts no `#` comments. Not validated: loadCage does that.
Cage readMeshWithOpenMesh(const std::string& path, LoadReport* report = nullptr);

/// OBJ text of a cage with its tags; parseObj(writeObjText(c)) == c (the scheme
/// aside, which OBJ does not carry). Coordinates and sharpness are written in
/// the shortest form that reads back to the same double / float, so the text is
/// deterministic and the round trip exact. Optional tags are written only when
/// present. `t creasemethod` is written as OpenSubdiv spells it (`normal` for
/// Uniform, `chaikin`), `t smoothtriangles` as `catmark` or `smooth`.
std::string writeObjText(const Cage& cage);

/// Writes atomically (`path.tmp.<pid>`, then rename), so an interrupted save
/// never leaves a truncated file under `path`. Throws InputError if the
/// destination cannot be written (the temporary file is removed).
void saveObj(const Cage& cage, const std::string& path);

/// Checks what a cage must satisfy (indices, repeated vertices, tags,
/// sharpness, Loop on non-triangles, empty mesh, NaN). Throws InputError naming
/// `name`; fills report with non-fatal findings (non-manifold edges/vertices).
void validateCage(const Cage& cage, const std::string& name, LoadReport* report = nullptr);

/// Where each element of a cage came from in its file, so that validation
/// messages can say `name:line:`. Each vector is either empty (unknown: the
/// message names the element by index instead) or parallel to the cage's.
struct CageSourceLines {
  std::vector<int> faces;    ///< #F, line of each face
  std::vector<int> creases;  ///< line of each entry of Cage::creases
  std::vector<int> corners;  ///< line of each entry of Cage::corners
  std::vector<int> holes;    ///< line of each entry of Cage::holes
};

/// validateCage with line numbers for the messages.
void validateCage(const Cage& cage, const std::string& name, const CageSourceLines& lines,
                  LoadReport* report = nullptr);

}  // namespace squashpose::cage
