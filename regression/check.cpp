#include "regression/check.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "base/error.h"
#include "base/file_io.h"
#include "cage/cage_io.h"
#include "scene/scene_io.h"

namespace squashpose::regression {

bool isScenePath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".json";
}

LimitRun evaluateInput(const ShotCheck& check) {
  const SampleSetSpec spec = parseSampleSetSpec(check.samples);
  LimitRun run;
  if (isScenePath(check.input)) {
    if (check.scheme) throw InputError(check.input + ": a scene names its own scheme; a scheme is for a cage");
    const scene::Scene scene = scene::loadScene(check.input);
    run.samples = makeSampleSet(scene.cage, spec);
    run.table = limitOfShot(scene, check.frames.value_or(scene.animation.range), run.samples, check.threads);
    return run;
  }
  if (check.frames) throw InputError(check.input + ": frames are for a scene; a cage has none");
  cage::LoadReport report;
  const cage::Cage cage = cage::loadCage(check.input, check.scheme.value_or(cage::Scheme::CatmullClark), &report);
  run.warnings = report.warnings;
  run.samples = makeSampleSet(cage, spec);
  run.table = limitOfCage(cage, run.samples);
  return run;
}

Comparison checkAgainstGolden(const ShotCheck& check) {
  const LimitRun run = evaluateInput(check);
  std::optional<scene::FrameRange> frames;
  if (!run.table.empty() && run.table.front().frame)
    frames = scene::FrameRange{*run.table.front().frame, *run.table.back().frame};
  const LimitTable golden = readLimitTable(check.golden, frames);
  return compareLimitTables(golden, run.table, run.samples, check.tolerance, check.golden);
}

void writeGolden(const ShotCheck& check) { writeLimitTable(evaluateInput(check).table, check.golden); }

std::vector<std::pair<std::string, std::string>> limitTableFiles(const LimitTable& table,
                                                                 const std::string& pathOrPattern) {
  if (!isFramePattern(pathOrPattern)) return {{pathOrPattern, limitTableText(table)}};
  std::vector<std::pair<std::string, std::string>> files;
  for (const LimitFrame& frame : table) {
    if (!frame.frame) throw InputError(pathOrPattern + ": a file per frame is for a scene's frames");
    files.emplace_back(framePath(pathOrPattern, *frame.frame), limitBlockText(frame));
  }
  return files;
}

void writeLimitTable(const LimitTable& table, const std::string& pathOrPattern) {
  for (const auto& [path, text] : limitTableFiles(table, pathOrPattern)) writeFileAtomically(path, text);
}

}  // namespace squashpose::regression
