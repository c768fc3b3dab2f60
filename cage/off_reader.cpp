// The OFF reader: this project's own, so that coordinates are read in double
// precision exactly as written and nothing is merged, dropped or renumbered
// (vertex order is the identity of every degree of freedom). Grammar:
//   [ST][C][N]OFF [V F E]    keyword; the counts here or on the next line
//   V F E                    vertex, face and (ignored) edge counts
//   x y z [...]              one vertex per line; with an ST/C/N prefix the
//                            line carries more fields, which are skipped
//   n i0 ... i(n-1) [...]    one face per line, 0-based indices; a colour may follow
// `#` starts a comment anywhere. 4OFF, nOFF and binary OFF are refused. The
// counts are checked against the size of the text before anything is
// allocated, so a header cannot make the reader reserve more than the file holds.
#include <climits>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "cage/cage_io.h"
#include "base/number_text.h"
#include "base/text_quote.h"
#include "cage/reader_tokens.h"

namespace squashpose::cage {
namespace {

using detail::TokenScanner;

// The shortest vertex line ("0 0 0\n") and face line ("3 0 1 2\n").
constexpr std::size_t kMinVertexBytes = 6;
constexpr std::size_t kMinFaceBytes = 8;
// OpenSubdiv's Vtr::VALENCE_LIMIT; validateCage says so for smaller faces too.
constexpr std::int64_t kMaxFaceVertices = (1 << 16) - 1;

class OffParser {
 public:
  OffParser(std::string_view text, const std::string& name) : scan_(text, true), name_(name) {}

  Cage parse(Scheme scheme, LoadReport* report) {
    const bool extraVertexFields = readKeyword();
    readCounts();
    readVertices(extraVertexFields);
    readFaces();
    if (const std::string_view extra = scan_.next(); !extra.empty())
      fail("unexpected " + quotedToken(extra) + " after the " + std::to_string(faceCount_) +
           " faces the header declares");
    cage_.scheme = scheme;
    validateCage(cage_, name_, lines_, report);
    return std::move(cage_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(scan_.line()) + ": " + what);
  }

  // True when the keyword announces more fields per vertex (ST, C, N).
  bool readKeyword() {
    const std::string_view keyword = scan_.next();
    if (keyword.size() < 3 || !keyword.ends_with("OFF"))
      fail("not an OFF file (expected the keyword OFF, found " +
           (looksLikeKeyword(keyword) ? quotedToken(keyword) : std::string("no keyword")) + ")");
    std::string_view prefix = keyword.substr(0, keyword.size() - 3);
    if (prefix.find('n') != std::string_view::npos || prefix.find('4') != std::string_view::npos)
      fail(quotedToken(keyword) + ": OFF in other than three dimensions is not supported");
    if (prefix.starts_with("ST")) prefix.remove_prefix(2);
    if (prefix.starts_with("C")) prefix.remove_prefix(1);
    if (prefix.starts_with("N")) prefix.remove_prefix(1);
    if (!prefix.empty()) fail("unknown OFF keyword " + quotedToken(keyword));
    return keyword.size() > 3;
  }

  std::int64_t count(const char* what) {
    const std::string_view token = scan_.next();
    if (token == "BINARY") fail("binary OFF is not supported (save as ASCII OFF, PLY or OBJ)");
    const auto n = parseInteger(token);
    if (!n) fail(std::string("expected the ") + what + " count, found " + quotedToken(token));
    if (*n < 0) fail(std::string("negative ") + what + " count " + std::to_string(*n));
    return *n;
  }

  void readCounts() {
    const std::int64_t vertices = count("vertex");
    const std::int64_t faces = count("face");
    count("edge");  // informational, often 0
    const std::size_t left = scan_.remaining();
    if (vertices > INT_MAX || faces > INT_MAX ||
        static_cast<std::uint64_t>(vertices) * kMinVertexBytes + static_cast<std::uint64_t>(faces) * kMinFaceBytes >
            left + 1)  // the last line may lack its newline
      fail("the header declares " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
           " faces, more than the " + std::to_string(left) + " bytes after it can hold");
    vertexCount_ = static_cast<int>(vertices);
    faceCount_ = static_cast<int>(faces);
  }

  void readVertices(bool extraFields) {
    cage_.restPositions.resize(vertexCount_, 3);
    for (int v = 0; v < vertexCount_; ++v) {
      const std::string_view first = scan_.next();
      if (first.empty())
        fail("the file ends after " + std::to_string(v) + " of " + std::to_string(vertexCount_) + " vertices");
      for (int c = 0; c < 3; ++c) {
        const std::string_view token = c == 0 ? first : scan_.nextOnLine();
        if (token.empty())
          fail("vertex " + std::to_string(v) + " has " + std::to_string(c) + " coordinates, expected 3");
        const auto x = parseDouble(token);
        if (!x) fail("vertex " + std::to_string(v) + ": " + expectedNumber("a coordinate", token));
        cage_.restPositions(v, c) = *x;
      }
      const std::string_view more = scan_.nextOnLine();
      if (more.empty()) continue;
      if (!extraFields)
        fail("vertex " + std::to_string(v) + " has more than 3 coordinates (found " + quotedToken(more) + ")");
      scan_.skipLine();
    }
  }

  void readFaces() {
    cage_.faceVertexCounts.reserve(static_cast<std::size_t>(faceCount_));
    lines_.faces.reserve(static_cast<std::size_t>(faceCount_));
    for (int f = 0; f < faceCount_; ++f) {
      const std::string_view first = scan_.next();
      if (first.empty())
        fail("the file ends after " + std::to_string(f) + " of " + std::to_string(faceCount_) + " faces");
      const auto n = parseInteger(first);
      if (!n) fail("face " + std::to_string(f) + ": expected its vertex count, found " + quotedToken(first));
      if (*n < 3 || *n > kMaxFaceVertices)
        fail("face " + std::to_string(f) + " has " + std::to_string(*n) + " vertices (expected 3.." +
             std::to_string(kMaxFaceVertices) + ")");
      lines_.faces.push_back(scan_.line());
      for (std::int64_t k = 0; k < *n; ++k) {
        const std::string_view token = scan_.nextOnLine();
        if (token.empty())
          fail("face " + std::to_string(f) + " lists " + std::to_string(k) + " of its " + std::to_string(*n) +
               " vertices");
        const auto index = parseInteger(token);
        if (!index) fail("face " + std::to_string(f) + ": bad vertex index " + quotedToken(token));
        if (*index < 0 || *index >= vertexCount_)
          fail("face " + std::to_string(f) + ": vertex index " + std::to_string(*index) + " out of range (valid 0.." +
               std::to_string(vertexCount_ - 1) + ")");
        cage_.faceVertexIndices.push_back(static_cast<int>(*index));
      }
      cage_.faceVertexCounts.push_back(static_cast<int>(*n));
      scan_.skipLine();  // a face colour, if any
    }
  }

  TokenScanner scan_;
  const std::string& name_;
  int vertexCount_ = 0;
  int faceCount_ = 0;
  Cage cage_;
  CageSourceLines lines_;
};

}  // namespace

Cage parseOff(std::string_view text, const std::string& name, Scheme scheme, LoadReport* report) {
  requireText(text, name, "an OFF file");
  return OffParser(text, name).parse(scheme, report);
}

}  // namespace squashpose::cage
