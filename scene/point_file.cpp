#include "scene/point_file.h"

#include <optional>
#include <cmath>
#include <vector>

#include "base/error.h"
#include "base/number_text.h"

namespace squashpose::scene {

namespace {
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }
}  // namespace

PointFile parsePointFile(std::string_view text, const std::string& name) {
  std::vector<double> xyz;
  PointFile out;
  int lineNumber = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++lineNumber;
    while (!line.empty() && isSpace(line.front())) line.remove_prefix(1);
    if (line.size() >= 2 && line[0] == 'f' && isSpace(line[1])) out.hasFaces = true;
    if (line.size() < 2 || line[0] != 'v' || !isSpace(line[1])) continue;
    line.remove_prefix(2);
    double values[4];
    int count = 0;
    while (true) {
      while (!line.empty() && isSpace(line.front())) line.remove_prefix(1);
      if (line.empty()) break;
      if (count == 4) throw InputError(name + ":" + std::to_string(lineNumber) + ": too many numbers on a v line");
      std::size_t length = 0;
      while (length < line.size() && !isSpace(line[length])) ++length;
      const std::string_view token = line.substr(0, length);
      const std::optional<double> value = parseDouble(token);
      if (!value || !std::isfinite(*value))
        throw InputError(name + ":" + std::to_string(lineNumber) +
                         ": v line: " + expectedNumber("a finite number", token));
      values[count] = *value;
      line.remove_prefix(length);
      ++count;
    }
    if (count < 3) throw InputError(name + ":" + std::to_string(lineNumber) + ": a v line needs x y z");
    xyz.insert(xyz.end(), values, values + 3);
  }
  out.points = Eigen::Map<const cage::Points3d>(xyz.data(), static_cast<Eigen::Index>(xyz.size() / 3), 3);
  return out;
}

std::string writePointFile(const cage::Points3d& points, const std::string& comment) {
  std::string out = "# " + comment + "\n";
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    out += 'v';
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      appendNumber(out, points(i, k));
    }
    out += '\n';
  }
  return out;
}

}  // namespace squashpose::scene
