// The OBJ reader. Written here rather than taken from OpenMesh because the
// order of `v` lines is the identity of every degree of freedom: nothing may be
// merged, split or renumbered. Errors are checked where the line is known;
// whole-mesh checks (tags naming edges, Loop triangles, manifoldness) are left
// to validateCage, given the line of each element.
#include <algorithm>
#include <climits>
#include <cmath>
#include <string>
#include <string_view>
#include <span>
#include <system_error>
#include <vector>

#include "cage/cage_io.h"
#include "base/error.h"
#include "base/number_text.h"
#include "base/text_quote.h"
#include "cage/reader_tokens.h"

namespace squashpose::cage {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// A vertex a face visits twice at positions that are not cyclically adjacent
// (a figure-eight face), or -1. Adjacent repeats are collapsed edges, which
// OpenSubdiv refines (its regression shapes use them for quad poles).
int repeatedVertexApart(std::span<const int> face) {
  std::vector<int> collapsed;
  const std::size_t n = face.size();
  for (std::size_t k = 0; k < n; ++k)
    if (face[k] != face[(k + 1) % n]) collapsed.push_back(face[k]);
  std::sort(collapsed.begin(), collapsed.end());
  const auto repeat = std::adjacent_find(collapsed.begin(), collapsed.end());
  return repeat == collapsed.end() ? -1 : *repeat;
}

void splitTokens(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
}

class ObjParser {
 public:
  ObjParser(const std::string& name, LoadReport* report) : name_(name), report_(report) {}

  Cage parse(std::string_view text, Scheme scheme) {
    std::size_t pos = 0;
    while (pos < text.size()) {
      ++lineNumber_;
      std::size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(pos, end - pos);
      pos = end + 1;
      if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
      splitTokens(line, tokens_);
      if (!tokens_.empty()) statement();
    }
    return finish(scheme);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(lineNumber_) + ": " + what);
  }
  void warn(const std::string& what) const {
    if (report_) report_->warnings.push_back(name_ + ":" + std::to_string(lineNumber_) + ": " + what);
  }

  void statement() {
    const std::string_view keyword = tokens_[0];
    if (keyword == "v") {
      vertex();
    } else if (keyword == "f") {
      face();
    } else if (keyword == "t") {
      tag();
    } else if (keyword == "vt" || keyword == "vn" || keyword == "vp" || keyword == "o" || keyword == "g" ||
               keyword == "s" || keyword == "usemtl" || keyword == "mtllib" || keyword == "l" || keyword == "p") {
      // Texture coordinates, normals, grouping, materials, smoothing groups,
      // polylines and points do not affect the cage.
    } else {
      if (!looksLikeKeyword(keyword)) fail("not an OBJ statement (no keyword starts the line; is this an OBJ file?)");
      fail("unknown OBJ statement " + quotedToken(keyword));
    }
  }

  double number(std::string_view token) const {
    const std::optional<double> value = parseDouble(token);
    if (!value) fail(expectedNumber("a number", token));
    return *value;
  }

  float sharpness(std::string_view token) const {
    const std::optional<float> value = parseFloat(token);
    if (!value) fail(expectedNumber("a number", token));
    if (!std::isfinite(*value)) fail("sharpness " + quotedToken(token) + " is not a finite number");
    if (*value < 0.0f) fail("negative sharpness " + quotedToken(token));
    return *value;
  }

  int integer(std::string_view token) const {
    const std::optional<long long> value = parseInteger(token, INT_MIN, INT_MAX);
    if (!value) fail(expectedNumber("an integer", token));
    return static_cast<int>(*value);
  }

  void vertex() {
    // x y z, optionally w (ignored, as OpenSubdiv does) or a colour after it.
    const std::size_t n = tokens_.size() - 1;
    if (n < 3) fail("vertex needs 3 coordinates, got " + std::to_string(n));
    if (n > 7) fail("vertex has " + std::to_string(n) + " numbers (at most x y z w r g b)");
    for (std::size_t i = 1; i <= n; ++i) {
      const double value = number(tokens_[i]);
      if (i <= 3) {
        if (!std::isfinite(value)) fail("vertex coordinate " + quotedToken(tokens_[i]) + " is not finite");
        positions_.push_back(value);
      }
    }
  }

  void face() {
    const std::size_t n = tokens_.size() - 1;
    if (n < 3) fail("face has " + std::to_string(n) + " vertices (at least 3 needed)");
    const int verticesSoFar = static_cast<int>(positions_.size() / 3);
    const std::size_t first = cage_.faceVertexIndices.size();
    for (std::size_t i = 1; i <= n; ++i) {
      // v, v/vt, v/vt/vn or v//vn: only v matters, the rest must be well formed.
      const std::string_view token = tokens_[i];
      const std::size_t slash = token.find('/');
      const std::string_view vertexPart = token.substr(0, slash);
      if (slash != std::string_view::npos) {
        const std::string_view rest = token.substr(slash + 1);
        const std::size_t slash2 = rest.find('/');
        const std::string_view vt = rest.substr(0, slash2);
        const std::string_view vn = slash2 == std::string_view::npos ? std::string_view{} : rest.substr(slash2 + 1);
        const bool wellFormed = (vt.empty() || vt.find_first_not_of("-0123456789") == std::string_view::npos) &&
                                vn.find_first_not_of("-0123456789") == std::string_view::npos &&
                                !(slash2 != std::string_view::npos && vn.empty());
        if (!wellFormed) fail("bad face vertex " + quotedToken(token) + " (expected v, v/vt, v/vt/vn or v//vn)");
      }
      if (vertexPart.empty()) fail("bad face vertex " + quotedToken(token) + " (no vertex index)");
      const int index = integer(vertexPart);
      if (index == 0) fail("face index 0 is invalid (OBJ indices start at 1)");
      int resolved = 0;
      if (index < 0) {
        // Relative: -1 is the last vertex read before this line.
        if (-static_cast<long long>(index) > verticesSoFar)
          fail("face index " + std::to_string(index) + " out of range (" + std::to_string(verticesSoFar) +
               " vertices precede this line, so valid relative indices are -" + std::to_string(verticesSoFar) +
               "..-1)");
        resolved = verticesSoFar + index;
      } else {
        resolved = index - 1;  // range checked at the end: vertices may follow
      }
      cage_.faceVertexIndices.push_back(resolved);
    }
    if (const int repeated = repeatedVertexApart(std::span(cage_.faceVertexIndices).subspan(first)); repeated >= 0)
      fail("face uses vertex " + std::to_string(repeated + 1) +
           " twice, not side by side (only a collapsed edge, a vertex repeated next to itself, is allowed)");
    cage_.faceVertexCounts.push_back(static_cast<int>(n));
    lines_.faces.push_back(lineNumber_);
  }

  // `t name nint/nfloat/nstring ints... floats... strings...`, as OpenSubdiv's
  // regression shapes write them.
  void tag() {
    if (tokens_.size() < 3) fail("tag needs a name and its nint/nfloat/nstring counts");
    const std::string_view tagName = tokens_[1];
    const std::string_view counts = tokens_[2];
    int declared[3] = {0, 0, 0};
    {
      std::size_t start = 0;
      for (int k = 0; k < 3; ++k) {
        const std::size_t slash = k < 2 ? counts.find('/', start) : counts.size();
        if (slash == std::string_view::npos) fail("bad tag counts " + quotedToken(counts) + " (expected like 2/1/0)");
        const std::string_view part = counts.substr(start, slash - start);
        const std::optional<long long> value = parseInteger(part, 0, INT_MAX);
        if (!value) fail("bad tag counts " + quotedToken(counts) + " (expected like 2/1/0)");
        declared[k] = static_cast<int>(*value);
        start = slash + 1;
      }
    }
    const auto [nint, nfloat, nstring] = declared;
    const long long total = static_cast<long long>(nint) + nfloat + nstring;
    if (total != static_cast<long long>(tokens_.size()) - 3)
      fail("tag " + quotedToken(tagName) + " declares " + std::string(counts) + ", " + std::to_string(total) +
           " arguments, but has " + std::to_string(tokens_.size() - 3));
    const auto args = std::span(tokens_).subspan(3);
    const auto ints = args.subspan(0, static_cast<std::size_t>(nint));
    const auto floats = args.subspan(static_cast<std::size_t>(nint), static_cast<std::size_t>(nfloat));
    const auto strings = args.subspan(static_cast<std::size_t>(nint) + static_cast<std::size_t>(nfloat));

    auto expect = [&](bool ok, const char* form) {
      if (!ok) fail("tag " + quotedToken(tagName) + " " + std::string(counts) + " is not of the form " + form);
    };
    if (tagName == "crease") {
      // Pairs of vertices (v0 v1 v2 v3 ... = edges v0-v1, v2-v3, ...), one
      // sharpness for all of them or one per edge.
      const int edges = nint / 2;
      expect(nint >= 2 && nint % 2 == 0 && (nfloat == 1 || nfloat == edges) && nstring == 0,
             "2k/1/0 or 2k/k/0 (k vertex pairs, then one sharpness or one per pair)");
      for (int e = 0; e < edges; ++e) {
        const float s = sharpness(floats[nfloat == 1 ? 0 : static_cast<std::size_t>(e)]);
        cage_.creases.push_back(
            {integer(ints[2 * static_cast<std::size_t>(e)]), integer(ints[2 * static_cast<std::size_t>(e) + 1]), s});
        lines_.creases.push_back(lineNumber_);
      }
    } else if (tagName == "corner") {
      expect(nint >= 1 && (nfloat == 1 || nfloat == nint) && nstring == 0,
             "k/1/0 or k/k/0 (k vertices, then one sharpness or one per vertex)");
      for (int i = 0; i < nint; ++i) {
        const float s = sharpness(floats[nfloat == 1 ? 0 : static_cast<std::size_t>(i)]);
        cage_.corners.push_back({integer(ints[static_cast<std::size_t>(i)]), s});
        lines_.corners.push_back(lineNumber_);
      }
    } else if (tagName == "hole") {
      expect(nint >= 1 && nfloat == 0 && nstring == 0, "k/0/0 (k faces)");
      for (const auto token : ints) {
        cage_.holes.push_back(integer(token));
        lines_.holes.push_back(lineNumber_);
      }
    } else if (tagName == "interpolateboundary") {
      expect(nint == 1 && nfloat == 0 && nstring == 0, "1/0/0");
      const int value = integer(ints[0]);
      if (value < 0 || value > 2)
        fail("interpolateboundary " + std::to_string(value) + " is not 0 (none), 1 (edge and corner) or 2 (edge only)");
      if (cage_.boundary) warn("interpolateboundary given again; this one replaces the earlier one");
      cage_.boundary = static_cast<BoundaryInterpolation>(value);
    } else if (tagName == "creasemethod") {
      expect(nint == 0 && nfloat == 0 && nstring == 1, "0/0/1");
      if (cage_.creaseMethod) warn("creasemethod given again; this one replaces the earlier one");
      // OpenSubdiv's shapes spell the uniform rule "normal".
      if (strings[0] == "normal" || strings[0] == "uniform")
        cage_.creaseMethod = CreaseMethod::Uniform;
      else if (strings[0] == "chaikin")
        cage_.creaseMethod = CreaseMethod::Chaikin;
      else
        fail("creasemethod " + quotedToken(strings[0]) + " is not normal, uniform or chaikin");
    } else if (tagName == "smoothtriangles") {
      expect(nint == 0 && nfloat == 0 && nstring == 1, "0/0/1");
      if (cage_.triangleSubdivision) warn("smoothtriangles given again; this one replaces the earlier one");
      if (strings[0] == "catmark")
        cage_.triangleSubdivision = TriangleSubdivision::CatmullClark;
      else if (strings[0] == "smooth")
        cage_.triangleSubdivision = TriangleSubdivision::Smooth;
      else
        fail("smoothtriangles " + quotedToken(strings[0]) + " is not catmark or smooth");
    } else if (tagName == "facevaryinginterpolateboundary" || tagName == "facevaryingpropagatecorners") {
      warn("tag " + quotedToken(tagName) + " ignored: the cage carries no face-varying data");
    } else if (tagName == "vertexedit" || tagName == "edgeedit" || tagName == "faceedit") {
      fail("tag " + quotedToken(tagName) +
           " is a hierarchical edit, which OpenSubdiv 3 cannot do (it was an Hbr feature of OpenSubdiv 2)");
    } else {
      fail("unknown tag " + quotedToken(tagName) +
           " (known: crease, corner, hole, interpolateboundary, creasemethod, smoothtriangles)");
    }
  }

  Cage finish(Scheme scheme) {
    const int vertexCount = static_cast<int>(positions_.size() / 3);
    if (vertexCount == 0) throw InputError(name_ + ": empty mesh: no vertices");
    if (cage_.faceVertexCounts.empty()) throw InputError(name_ + ": empty mesh: no faces");
    std::size_t offset = 0;
    for (std::size_t f = 0; f < cage_.faceVertexCounts.size(); ++f) {
      for (int k = 0; k < cage_.faceVertexCounts[f]; ++k) {
        const int v = cage_.faceVertexIndices[offset++];
        if (v >= vertexCount) {
          lineNumber_ = lines_.faces[f];
          fail("face index " + std::to_string(v + 1) + " out of range (valid 1.." + std::to_string(vertexCount) + ")");
        }
      }
    }
    cage_.restPositions.resize(vertexCount, 3);
    std::copy(positions_.begin(), positions_.end(), cage_.restPositions.data());
    cage_.scheme = scheme;
    validateCage(cage_, name_, lines_, report_);
    return std::move(cage_);
  }

  const std::string& name_;
  LoadReport* report_;
  int lineNumber_ = 0;
  std::vector<std::string_view> tokens_;
  std::vector<double> positions_;
  Cage cage_;
  CageSourceLines lines_;
};

}  // namespace

Cage parseObj(std::string_view text, const std::string& name, Scheme scheme, LoadReport* report) {
  requireText(text, name, "an OBJ file");
  return ObjParser(name, report).parse(text, scheme);
}

Cage parseObj(std::string_view text, const std::string& name, LoadReport* report) {
  return parseObj(text, name, Scheme::CatmullClark, report);
}

}  // namespace squashpose::cage
