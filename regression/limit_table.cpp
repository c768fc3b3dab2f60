#include "regression/limit_table.h"

#include <climits>
#include <optional>
#include <cstdio>

#include "base/error.h"
#include "base/number_text.h"
#include "base/text_quote.h"
#include "scene/frame_range.h"
#include "base/file_io.h"
#include "base/memory_limit.h"
#include "regression/sample_sets.h"
#include "base/parallel.h"
#include "deformer/rig.h"
#include "scene/per_vertex_files.h"

namespace squashpose::regression {
namespace {

constexpr std::string_view kHeader = "x,y,z,nx,ny,nz";
constexpr std::string_view kFramePrefix = "# frame ";

// The refiner numbers the sample within the call ("refiner: sample 0: ...");
// the message keeps what follows and names the sample as its set does.
[[noreturn]] void rethrowNamingSample(const subdiv::Refiner& refiner, const Eigen::Ref<const Points3d>& cagePositions,
                                      const SampleSet& set, const InputError& error) {
  Points3d p(1, 3), n(1, 3);
  for (std::size_t i = 0; i < set.size(); ++i) {
    try {
      refiner.evaluateLimitAt(cagePositions, {&set.samples[i], 1}, p, n);
    } catch (const InputError& e) {
      std::string what = e.what();
      if (const auto at = what.find("sample 0: "); at != std::string::npos) what.erase(0, at + 10);
      throw InputError(set.where(i) + ": " + what);
    }
  }
  throw error;
}

std::string_view trimLine(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  return s;
}

// A field of a row: the number between its commas, blanks around it allowed
// (a hand-edited golden), nan and inf too (a comparison reports them).
std::optional<double> fieldNumber(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return parseDouble(s);
}

// Rows are gathered per block and copied into matrices when the block ends.
struct BlockBuilder {
  std::optional<int> frame;
  std::vector<double> values;  ///< 6 per row
  bool sawHeader = false;

  LimitFrame finish() const {
    LimitFrame f;
    f.frame = frame;
    const auto rows = static_cast<Eigen::Index>(values.size() / 6);
    f.positions.resize(rows, 3);
    f.normals.resize(rows, 3);
    for (Eigen::Index r = 0; r < rows; ++r)
      for (int k = 0; k < 3; ++k) {
        f.positions(r, k) = values[static_cast<std::size_t>(r * 6 + k)];
        f.normals(r, k) = values[static_cast<std::size_t>(r * 6 + 3 + k)];
      }
    return f;
  }
};

}  // namespace

LimitFrame evaluateLimit(const subdiv::Refiner& refiner, const Eigen::Ref<const Points3d>& cagePositions,
                         const SampleSet& samples) {
  LimitFrame out;
  const auto rows = static_cast<Eigen::Index>(samples.size());
  out.positions.resize(rows, 3);
  out.normals.resize(rows, 3);
  try {
    refiner.evaluateLimitAt(cagePositions, samples.samples, out.positions, out.normals);
  } catch (const InputError& e) {
    rethrowNamingSample(refiner, cagePositions, samples, e);
  }
  return out;
}

LimitTable limitOfCage(const cage::Cage& cage, const SampleSet& samples) {
  // The limit is exact whatever the level; level 0 keeps the tables small.
  const subdiv::Refiner refiner(cage, {.level = 0, .limit = true});
  return {evaluateLimit(refiner, cage.restPositions, samples)};
}

LimitTable limitOfShot(const scene::Scene& scene, scene::FrameRange frames, const SampleSet& samples, int threads) {
  const scene::FrameRange shot = scene.animation.range;
  scene::requireFramesInShot(frames, shot);
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (samples.samples[i].face >= scene.cage.faceCount())
      throw InputError(samples.where(i) + ": face " + std::to_string(samples.samples[i].face) +
                       " out of range (the cage has faces 0.." + std::to_string(scene.cage.faceCount() - 1) + ")");

  checkMemoryEstimate(
      "the limit at " + std::to_string(samples.size()) + " samples over " + std::to_string(frames.count()) + " frames",
      sampleRunBytes(samples.size(), static_cast<std::uint64_t>(frames.count())));
  deformer::RigOptions options;
  options.level = 0;  // the limit surface does not depend on the level
  options.limit = true;
  const deformer::Rig rig = deformer::Rig::compile(scene, options);
  LimitTable table(static_cast<std::size_t>(frames.count()));
  struct State {
    std::unique_ptr<deformer::Rig::Workspace> workspace;
    Points3d cage;
  };
  parallelFor(
      frames.count(), threads,
      [&] {
        return State{rig.makeWorkspace(), Points3d(rig.cageVertexCount(), 3)};
      },
      [&](State& state, int item) {
        const int frame = frames.first + item;
        rig.evaluateCage(frame, *state.workspace, state.cage);
        LimitFrame& out = table[static_cast<std::size_t>(item)];
        out = evaluateLimit(rig.refiner(), state.cage, samples);
        out.frame = frame;
      });
  return table;
}

std::string limitBlockText(const LimitFrame& frame) {
  std::string out(kHeader);
  out += '\n';
  out.reserve(out.size() + static_cast<std::size_t>(frame.positions.rows()) * 150);
  char buffer[160];
  for (Eigen::Index i = 0; i < frame.positions.rows(); ++i) {
    const auto& p = frame.positions;
    const auto& n = frame.normals;
    std::snprintf(buffer, sizeof buffer, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", p(i, 0), p(i, 1), p(i, 2), n(i, 0),
                  n(i, 1), n(i, 2));
    out += buffer;
  }
  return out;
}

std::string limitTableText(const LimitTable& table) {
  std::string out;
  for (const LimitFrame& frame : table) {
    if (frame.frame) {
      out += kFramePrefix;
      out += std::to_string(*frame.frame);
      out += '\n';
    }
    out += limitBlockText(frame);
  }
  return out;
}

LimitTable parseLimitTable(std::string_view text, const std::string& name) {
  LimitTable table;
  std::optional<BlockBuilder> block;
  int lineNumber = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trimLine(text.substr(start, end - start));
    start = end + 1;
    ++lineNumber;
    if (line.empty()) continue;
    const std::string where = name + ":" + std::to_string(lineNumber) + ": ";
    if (line.rfind(kFramePrefix, 0) == 0) {
      const std::optional<long long> parsed = parseInteger(line.substr(kFramePrefix.size()), INT_MIN, INT_MAX);
      if (!parsed) throw InputError(where + "expected '# frame F' with an integer frame, got " + quotedToken(line));
      const int frame = static_cast<int>(*parsed);
      if (block) table.push_back(block->finish());
      if (!table.empty() && (!table.back().frame || *table.back().frame >= frame))
        throw InputError(where + "frame " + std::to_string(frame) + " after frame " +
                         (table.back().frame ? std::to_string(*table.back().frame) : "(none)") +
                         ": frames must increase");
      block = BlockBuilder{};
      block->frame = frame;
      continue;
    }
    if (line == kHeader) {
      if (!block) block = BlockBuilder{};
      if (block->sawHeader) throw InputError(where + "a second header in one block (a '# frame F' line is missing)");
      block->sawHeader = true;
      continue;
    }
    if (!block || !block->sawHeader)
      throw InputError(where + "expected the header " + std::string(kHeader) + " before the numbers");
    std::size_t fieldStart = 0;
    int fields = 0;
    while (true) {
      const std::size_t comma = line.find(',', fieldStart);
      const std::string_view field = line.substr(fieldStart, comma - fieldStart);
      if (fields < 6) {
        const std::optional<double> value = fieldNumber(field);
        if (!value) throw InputError(where + expectedNumber("a number", field));
        block->values.push_back(*value);
      }
      ++fields;
      if (comma == std::string_view::npos) break;
      fieldStart = comma + 1;
    }
    if (fields != 6) throw InputError(where + "expected 6 numbers x,y,z,nx,ny,nz, got " + std::to_string(fields));
  }
  if (block) table.push_back(block->finish());
  if (table.empty()) throw InputError(name + ": no values (expected the header " + std::string(kHeader) + ")");
  return table;
}

bool isFramePattern(const std::string& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] != '%') continue;
    if (i + 1 < path.size() && path[i + 1] == '%') {
      ++i;
      continue;
    }
    return true;
  }
  return false;
}

std::string framePath(const std::string& pattern, int frame) {
  try {
    return scene::formatFramePath(pattern, frame);
  } catch (const InputError&) {
    throw InputError(pattern + ": a file per frame takes one frame field, %d or %0Nd (%% for a percent sign)");
  }
}

LimitTable readLimitTable(const std::string& pathOrPattern, std::optional<scene::FrameRange> frames) {
  if (!isFramePattern(pathOrPattern)) return parseLimitTable(readWholeFile(pathOrPattern), pathOrPattern);
  if (!frames) throw InputError(pathOrPattern + ": a file per frame needs the frames of a scene");
  LimitTable table;
  for (int frame = frames->first; frame <= frames->last; ++frame) {
    const std::string path = framePath(pathOrPattern, frame);
    LimitTable one = parseLimitTable(readWholeFile(path), path);
    if (one.size() != 1 || one[0].frame)
      throw InputError(path + ": expected one block without '# frame' line (one file per frame)");
    one[0].frame = frame;
    table.push_back(std::move(one[0]));
  }
  return table;
}

}  // namespace squashpose::regression
