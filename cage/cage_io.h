#pragma once
// Reading and writing cages. OBJ, OFF and PLY are read by this project's own
// parsers: a general mesh library may merge, duplicate or drop vertices and
// faces, which would silently renumber the degrees of freedom, and a cage file
// comes from anywhere, so no bytes may crash or hang a reader. Coordinates are
// read in double precision exactly as written.
#include <string>
#include <string_view>
#include <vector>

#include "cage/cage.h"

namespace squashpose::cage {

/// A problem that does not stop loading (e.g. a non-manifold edge OpenSubdiv
/// can still refine). Each is one line naming the file.
struct LoadReport {
  std::vector<std::string> warnings;
  /// Non-manifold edges, mis-wound edges and non-manifold vertices found (each
  /// also a warning): a reader that needs a manifold cage refuses when > 0.
  std::size_t nonManifold = 0;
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
Cage parseObj(std::string_view text, const std::string& name, Scheme scheme, LoadReport* report = nullptr);

/// Parses ASCII OFF text (`[ST][C][N]OFF`, counts, one vertex and one face per
/// line, `#` comments, 0-based indices; extra vertex fields of the ST/C/N
/// variants and face colours are skipped) and validates it. `name` is used in
/// messages ("name:LINE: what"). The header's counts are checked against the
/// text's size before anything is allocated. Throws InputError on any problem.
Cage parseOff(std::string_view text, const std::string& name, Scheme scheme = Scheme::CatmullClark,
              LoadReport* report = nullptr);

/// Parses PLY bytes (ascii, binary_little_endian, binary_big_endian; any scalar
/// type for x, y, z and the face indices, which are 0-based; elements in any
/// order, unknown elements and properties read past) and validates it. Every
/// element count is checked against the bytes after the header before anything
/// is allocated. Messages: "name:LINE: what" in the header and ASCII data,
/// "name: face 12: what" in binary data. Throws InputError on any problem.
Cage parsePly(std::string_view bytes, const std::string& name, Scheme scheme = Scheme::CatmullClark,
              LoadReport* report = nullptr);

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
