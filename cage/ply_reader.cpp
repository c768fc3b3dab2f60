// The PLY reader (ASCII, binary little- and big-endian): this project's own, so
// that coordinates are read in double precision exactly as stored and nothing
// is merged, dropped or renumbered (vertex order is the identity of every
// degree of freedom). The header is checked line by line against the grammar
//   ply / format F 1.0 / {comment|obj_info ...} /
//   {element NAME COUNT / {property TYPE NAME | property list CTYPE ITYPE NAME}} /
//   end_header
// and every element count against the bytes that follow it, before anything is
// allocated. Elements come in any order; the cage takes x, y, z of `vertex` and
// the `vertex_indices` (or `vertex_index`) list of `face`; every other element
// and property is read past.
#include <bit>
#include <climits>
#include <cstdint>
#include <cstring>
#include <optional>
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

enum class Kind { Int, Float };
struct ScalarType {
  const char* name;
  const char* alias;
  int bytes;
  Kind kind;
  bool isSigned;
};
// The PLY scalar types, by both of their names.
constexpr ScalarType kScalarTypes[] = {
    {"char", "int8", 1, Kind::Int, true},       {"uchar", "uint8", 1, Kind::Int, false},
    {"short", "int16", 2, Kind::Int, true},     {"ushort", "uint16", 2, Kind::Int, false},
    {"int", "int32", 4, Kind::Int, true},       {"uint", "uint32", 4, Kind::Int, false},
    {"float", "float32", 4, Kind::Float, true}, {"double", "float64", 8, Kind::Float, true},
};

enum class Format { Ascii, BinaryLittle, BinaryBig };
struct FormatName {
  const char* name;
  Format format;
};
constexpr FormatName kFormats[] = {
    {"ascii", Format::Ascii}, {"binary_little_endian", Format::BinaryLittle}, {"binary_big_endian", Format::BinaryBig}};

// OpenSubdiv's Vtr::VALENCE_LIMIT; validateCage says so for smaller faces too.
constexpr std::int64_t kMaxFaceVertices = (1 << 16) - 1;

enum class Role { Other, X, Y, Z, FaceIndices };

struct Property {
  std::string name;
  const ScalarType* type = nullptr;
  const ScalarType* countType = nullptr;  // set for a list
  Role role = Role::Other;
};

struct Element {
  std::string name;
  std::int64_t count = 0;
  std::vector<Property> properties;
  int line = 0;
  // Fewest bytes one element takes: binary sizes, or 2 per ASCII value ("0 ").
  std::uint64_t minBytes(bool binary) const {
    std::uint64_t bytes = 0;
    for (const Property& p : properties)
      bytes += binary ? static_cast<std::uint64_t>((p.countType ? p.countType : p.type)->bytes) : 2;
    return bytes;
  }
};

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t dataStart = 0;  // byte offset just past "end_header\n"
  int dataLine = 0;           // line of the first data byte
};

const ScalarType* scalarType(std::string_view name) {
  for (const ScalarType& t : kScalarTypes)
    if (name == t.name || name == t.alias) return &t;
  return nullptr;
}

// Splits a header line into words (PLY separates them with spaces).
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  TokenScanner scan(line, false);
  for (std::string_view w = scan.next(); !w.empty(); w = scan.next()) out.push_back(w);
  return out;
}

class HeaderParser {
 public:
  HeaderParser(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  Header parse() {
    std::string_view line = nextLine();
    if (line != "ply") {
      line_ = 1;
      fail("not a PLY file (the first line must be 'ply')");
    }
    bool formatSeen = false;
    while (at_ < bytes_.size()) {
      line = nextLine();
      const std::vector<std::string_view> w = words(line);
      if (w.empty()) fail("empty header line");
      if (w[0] == "end_header") {
        if (w.size() != 1) fail("unexpected " + quotedToken(w[1]) + " after end_header");
        if (!formatSeen) fail("the header has no 'format' line");
        header_.dataStart = at_;
        header_.dataLine = line_ + 1;
        return std::move(header_);
      }
      if (w[0] == "comment" || w[0] == "obj_info") continue;
      if (w[0] == "format") {
        if (formatSeen || !header_.elements.empty()) fail("'format' must come once, before the elements");
        readFormat(w);
        formatSeen = true;
      } else if (w[0] == "element") {
        if (!formatSeen) fail("'element' before the 'format' line");
        readElement(w);
      } else if (w[0] == "property") {
        if (header_.elements.empty()) fail("'property' before any 'element'");
        readProperty(w);
      } else {
        fail("unknown header keyword " + quotedToken(w[0]) +
             " (expected format, element, property, comment, obj_info or end_header)");
      }
    }
    fail("the header has no end_header line");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line_) + ": " + what);
  }

  std::string_view nextLine() {
    ++line_;
    const std::size_t end = bytes_.find('\n', at_);
    std::string_view line = bytes_.substr(at_, end == std::string_view::npos ? std::string_view::npos : end - at_);
    at_ = end == std::string_view::npos ? bytes_.size() : end + 1;
    if (line.ends_with('\r')) line.remove_suffix(1);
    return line;
  }

  void readFormat(const std::vector<std::string_view>& w) {
    if (w.size() != 3) fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
    const FormatName* found = nullptr;
    for (const FormatName& f : kFormats)
      if (w[1] == f.name) found = &f;
    if (!found)
      fail("unknown PLY format " + quotedToken(w[1]) + " (expected ascii, binary_little_endian or binary_big_endian)");
    if (w[2] != "1.0") fail("PLY version " + quotedToken(w[2]) + " is not supported (expected 1.0)");
    header_.format = found->format;
  }

  void readElement(const std::vector<std::string_view>& w) {
    if (w.size() != 3) fail("expected 'element NAME COUNT'");
    const auto count = parseInteger(w[2]);
    if (!count || *count < 0) fail("element " + quotedToken(w[1]) + ": bad count " + quotedToken(w[2]));
    for (const Element& e : header_.elements)
      if (e.name == w[1]) fail("element " + quotedToken(w[1]) + " is declared twice");
    if ((w[1] == "vertex" || w[1] == "face") && *count > INT_MAX)
      fail("element " + std::string(w[1]) + ": count " + std::to_string(*count) + " is over the limit of " +
           std::to_string(INT_MAX));
    header_.elements.push_back(Element{std::string(w[1]), *count, {}, line_});
  }

  void readProperty(const std::vector<std::string_view>& w) {
    Element& element = header_.elements.back();
    Property p;
    const bool list = w.size() >= 2 && w[1] == "list";
    if (list ? w.size() != 5 : w.size() != 3)
      fail("expected 'property TYPE NAME' or 'property list COUNT_TYPE ITEM_TYPE NAME'");
    p.name = std::string(w.back());
    p.type = scalarType(w[list ? 3 : 1]);
    if (!p.type) fail("unknown property type " + quotedToken(w[list ? 3 : 1]));
    if (list) {
      p.countType = scalarType(w[2]);
      if (!p.countType || p.countType->kind != Kind::Int)
        fail("a list's count type must be an integer type, got " + quotedToken(w[2]));
    }
    for (const Property& q : element.properties)
      if (q.name == p.name) fail("property " + quotedToken(p.name) + " is declared twice in element " + element.name);
    p.role = roleOf(element.name, p, list);
    element.properties.push_back(std::move(p));
  }

  Role roleOf(const std::string& element, const Property& p, bool list) const {
    if (element == "vertex" && (p.name == "x" || p.name == "y" || p.name == "z")) {
      if (list) fail("vertex property " + p.name + " must be a number, not a list");
      return p.name == "x" ? Role::X : p.name == "y" ? Role::Y : Role::Z;
    }
    if (element == "face" && (p.name == "vertex_indices" || p.name == "vertex_index")) {
      if (!list || p.type->kind != Kind::Int) fail("face property " + p.name + " must be a list of integers");
      return Role::FaceIndices;
    }
    return Role::Other;
  }

  std::string_view bytes_;
  const std::string& name_;
  std::size_t at_ = 0;
  int line_ = 0;
  Header header_;
};

// Values of the data section, one at a time, as text tokens or binary words.
class DataReader {
 public:
  DataReader(std::string_view data, Format format, const std::string& name, int firstLine)
      : data_(data), format_(format), name_(name), scan_(data, false), firstLine_(firstLine) {}

  bool binary() const { return format_ != Format::Ascii; }
  std::size_t remaining() const { return binary() ? data_.size() - at_ : scan_.remaining(); }
  int line() const { return firstLine_ + scan_.line() - 1; }

  // "NAME:LINE: " (ASCII) or "NAME: face 12: " (binary), for messages.
  std::string where(const std::string& element, std::int64_t index) const {
    if (!binary()) return name_ + ":" + std::to_string(line()) + ": ";
    return name_ + ": " + element + " " + std::to_string(index) + ": ";
  }

  double number(const ScalarType& type, const std::string& element, std::int64_t index) {
    if (binary()) return decode(type, element, index);
    const std::string_view token = scan_.next();
    if (token.empty())
      throw InputError(where(element, index) + "the file ends inside element " + element + " " + std::to_string(index));
    const std::optional<double> value = type.kind == Kind::Int ? integerToken(token, type) : parseDouble(token);
    if (!value)
      throw InputError(where(element, index) + expectedNumber(std::string("a ") + type.name + " value", token));
    return *value;
  }

  void expectEnd() {
    if (binary()) {
      if (at_ != data_.size())
        throw InputError(name_ + ": " + std::to_string(data_.size() - at_) +
                         " bytes after the last element the header declares");
      return;
    }
    if (const std::string_view extra = scan_.next(); !extra.empty())
      throw InputError(name_ + ":" + std::to_string(line()) + ": unexpected " + quotedToken(extra) +
                       " after the last element the header declares");
  }

 private:
  static std::optional<double> integerToken(std::string_view token, const ScalarType& type) {
    const auto v = parseInteger(token);
    if (!v) return std::nullopt;
    const std::int64_t bits = 8 * type.bytes;
    const std::int64_t lo = type.isSigned ? -(std::int64_t{1} << (bits - 1)) : 0;
    const std::int64_t hi = type.isSigned ? (std::int64_t{1} << (bits - 1)) - 1 : (std::int64_t{1} << bits) - 1;
    if (*v < lo || *v > hi) return std::nullopt;
    return static_cast<double>(*v);
  }

  double decode(const ScalarType& type, const std::string& element, std::int64_t index) {
    const auto size = static_cast<std::size_t>(type.bytes);
    if (data_.size() - at_ < size)
      throw InputError(where(element, index) + "the file ends inside element " + element + " " + std::to_string(index));
    unsigned char raw[8];
    std::memcpy(raw, data_.data() + at_, size);
    at_ += size;
    const bool little = format_ == Format::BinaryLittle;
    if (little != (std::endian::native == std::endian::little))
      for (std::size_t i = 0; i < size / 2; ++i) std::swap(raw[i], raw[size - 1 - i]);
    auto as = [&raw]<typename T>(T value) {
      std::memcpy(&value, raw, sizeof value);
      return static_cast<double>(value);
    };
    if (type.kind == Kind::Float) return size == 4 ? as(float{}) : as(double{});
    switch (size) {
      case 1:
        return type.isSigned ? as(std::int8_t{}) : as(std::uint8_t{});
      case 2:
        return type.isSigned ? as(std::int16_t{}) : as(std::uint16_t{});
      default:
        return type.isSigned ? as(std::int32_t{}) : as(std::uint32_t{});
    }
  }

  std::string_view data_;
  Format format_;
  const std::string& name_;
  TokenScanner scan_;
  int firstLine_;
  std::size_t at_ = 0;
};

class PlyParser {
 public:
  PlyParser(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  Cage parse(Scheme scheme, LoadReport* report) {
    const Header header = HeaderParser(bytes_, name_).parse();
    DataReader data(bytes_.substr(header.dataStart), header.format, name_, header.dataLine);
    checkHeader(header, data);
    for (const Element& element : header.elements) readElement(element, data);
    data.expectEnd();
    cage_.scheme = scheme;
    validateCage(cage_, name_, lines_, report);
    return std::move(cage_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line) + ": " + what);
  }

  void checkHeader(const Header& header, const DataReader& data) {
    const Element* vertex = nullptr;
    for (const Element& e : header.elements) {
      if (e.name == "vertex") vertex = &e;
      if (e.count > 0 && e.properties.empty()) fail(e.line, "element " + e.name + " has no properties");
      if (e.name == "face" && count(e, Role::FaceIndices) != 1)
        fail(e.line, "element face needs one list vertex_indices (or vertex_index)");
    }
    if (!vertex) throw InputError(name_ + ": the header has no 'element vertex'");
    if (!has(*vertex, Role::X) || !has(*vertex, Role::Y) || !has(*vertex, Role::Z))
      fail(vertex->line, "element vertex needs properties x, y and z");
    // Each element takes a least number of bytes, so the counts must fit the data.
    std::uint64_t least = 0;
    for (const Element& e : header.elements) {
      const std::uint64_t each = e.minBytes(data.binary());
      if (each > 0 && static_cast<std::uint64_t>(e.count) > (data.remaining() + 1) / each)
        fail(e.line, "element " + e.name + " declares " + std::to_string(e.count) + " elements, more than the " +
                         std::to_string(data.remaining()) + " bytes of data can hold");
      least += static_cast<std::uint64_t>(e.count) * each;
    }
    if (least > data.remaining() + 1)
      throw InputError(name_ + ": the header declares more elements than the " + std::to_string(data.remaining()) +
                       " bytes of data can hold");
    vertexCount_ = static_cast<int>(vertex->count);
    cage_.restPositions.setZero(vertexCount_, 3);
  }

  static int count(const Element& e, Role role) {
    int n = 0;
    for (const Property& p : e.properties) n += p.role == role;
    return n;
  }
  static bool has(const Element& e, Role role) { return count(e, role) > 0; }

  void readElement(const Element& element, DataReader& data) {
    const bool face = element.name == "face";
    if (face) {
      cage_.faceVertexCounts.reserve(static_cast<std::size_t>(element.count));
      if (!data.binary()) lines_.faces.reserve(static_cast<std::size_t>(element.count));
    }
    for (std::int64_t i = 0; i < element.count; ++i) {
      for (const Property& p : element.properties) {
        if (p.countType) {
          readList(element, i, p, data);
          continue;
        }
        const double value = data.number(*p.type, element.name, i);
        if (p.role == Role::X || p.role == Role::Y || p.role == Role::Z)
          cage_.restPositions(static_cast<Eigen::Index>(i), static_cast<int>(p.role) - static_cast<int>(Role::X)) =
              value;
      }
      if (face && !data.binary()) lines_.faces.push_back(data.line());  // the line of its last value
    }
  }

  void readList(const Element& element, std::int64_t i, const Property& p, DataReader& data) {
    const double n = data.number(*p.countType, element.name, i);
    const std::string where = data.where(element.name, i);
    if (n < 0) throw InputError(where + "negative list length " + std::to_string(static_cast<std::int64_t>(n)));
    const bool indices = p.role == Role::FaceIndices;
    if (indices && (n < 3 || n > kMaxFaceVertices))
      throw InputError(where + "face has " + std::to_string(static_cast<std::int64_t>(n)) + " vertices (expected 3.." +
                       std::to_string(kMaxFaceVertices) + ")");
    const std::uint64_t each = data.binary() ? static_cast<std::uint64_t>(p.type->bytes) : 2;
    if (static_cast<std::uint64_t>(n) > (data.remaining() + 1) / each)
      throw InputError(where + "list of " + std::to_string(static_cast<std::int64_t>(n)) +
                       " values, more than the rest of the file holds");
    for (std::int64_t k = 0; k < static_cast<std::int64_t>(n); ++k) {
      const double v = data.number(*p.type, element.name, i);
      if (!indices) continue;
      if (v < 0 || v >= vertexCount_)
        throw InputError(where + "vertex index " + std::to_string(static_cast<std::int64_t>(v)) +
                         " out of range (valid 0.." + std::to_string(vertexCount_ - 1) + ")");
      cage_.faceVertexIndices.push_back(static_cast<int>(v));
    }
    if (indices) cage_.faceVertexCounts.push_back(static_cast<int>(n));
  }

  std::string_view bytes_;
  const std::string& name_;
  int vertexCount_ = 0;
  Cage cage_;
  CageSourceLines lines_;
};

}  // namespace

Cage parsePly(std::string_view bytes, const std::string& name, Scheme scheme, LoadReport* report) {
  return PlyParser(bytes, name).parse(scheme, report);
}

}  // namespace squashpose::cage
