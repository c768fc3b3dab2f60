#include "regression/sample_file.h"

#include <climits>
#include <cmath>

#include "base/error.h"
#include "base/number_text.h"

namespace squashpose::regression {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

double finiteField(std::string_view field, const std::string& where) {
  const std::optional<double> value = parseDouble(field);
  if (!value || !std::isfinite(*value)) throw InputError(where + expectedNumber("a finite number", field));
  return *value;
}

}  // namespace

std::string SampleSet::where(std::size_t index) const {
  if (index < lines.size()) return name + ":" + std::to_string(lines[index]);
  return name + ": sample " + std::to_string(index);
}

SampleSet parseSampleFile(std::string_view text, const std::string& name) {
  SampleSet set;
  set.name = name;
  int lineNumber = 0;
  bool seenContent = false;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trim(text.substr(start, end - start));
    start = end + 1;
    ++lineNumber;
    if (line.empty()) continue;
    const std::vector<std::string_view> f = splitFields(line);
    const bool first = !seenContent;
    seenContent = true;
    if (first && f.size() == 3 && f[0] == "face" && f[1] == "u" && f[2] == "v") continue;
    const std::string where = name + ":" + std::to_string(lineNumber) + ": ";
    if (f.size() != 3)
      throw InputError(where + "expected 3 fields face,u,v, got " + std::to_string(f.size()) + " in '" +
                       std::string(line.substr(0, 60)) + "'");
    SurfaceSample sample;
    const std::optional<long long> face = parseInteger(f[0], 0, INT_MAX);
    if (!face) throw InputError(where + "face: " + expectedNumber("a 0-based face index", f[0]));
    sample.face = static_cast<int>(*face);
    sample.u = finiteField(f[1], where + "u: ");
    sample.v = finiteField(f[2], where + "v: ");
    set.samples.push_back(sample);
    set.lines.push_back(lineNumber);
  }
  return set;
}

std::string sampleFileText(const std::vector<SurfaceSample>& samples) {
  std::string out = "face,u,v\n";
  out.reserve(out.size() + samples.size() * 44);
  for (const SurfaceSample& s : samples) {
    appendNumber(out, static_cast<long long>(s.face));
    out += ',';
    appendNumber(out, s.u);
    out += ',';
    appendNumber(out, s.v);
    out += '\n';
  }
  return out;
}

}  // namespace squashpose::regression
