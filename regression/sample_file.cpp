#include "regression/sample_file.h"

#include <charconv>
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

template <typename T>
bool parseWhole(std::string_view s, T& out) {
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);  // from_chars refuses a leading '+'
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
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
      throw InputError(where + "expected 3 fields face,u,v, got " + std::to_string(f.size()) +
                       " in '" + std::string(line.substr(0, 60)) + "'");
    SurfaceSample sample;
    if (!parseWhole(f[0], sample.face) || sample.face < 0)
      throw InputError(where + "face: expected a 0-based face index, got '" + std::string(f[0]) +
                       "'");
    if (!parseWhole(f[1], sample.u) || !std::isfinite(sample.u))
      throw InputError(where + "u: expected a number, got '" + std::string(f[1]) + "'");
    if (!parseWhole(f[2], sample.v) || !std::isfinite(sample.v))
      throw InputError(where + "v: expected a number, got '" + std::string(f[2]) + "'");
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
