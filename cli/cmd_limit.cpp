// squashpose limit CAGE|SCENE --samples SET: exact limit-surface points and
// normals of a cage, or of a scene's deformed shot frame by frame; with
// --expect, their comparison against a golden (exit 0 within tolerance, 1 not).
#include <optional>
#include <cmath>
#include <limits>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "bake/bake.h"
#include "base/number_text.h"
#include "cli/args.h"
#include "cli/cage_options.h"
#include "cli/command.h"
#include "cli/flag_errors.h"
#include "regression/check.h"
#include "regression/comparison_json.h"
#include "regression/comparison_summary.h"
#include "regression/sample_file.h"

namespace squashpose::cli {
namespace {

using Files = std::vector<std::pair<std::string, std::string>>;

ArgParser limitParser() {
  ArgParser p("limit", "CAGE|SCENE --samples SET [options]",
              "Evaluates the limit surface of a cage, or of a scene's deformed cage at each\n"
              "frame, at (face, u, v) samples and writes CSV rows x,y,z,nx,ny,nz (unit normals,\n"
              "17 significant digits); a scene's frames are blocks after '# frame F' lines.\n"
              "SET is a CSV file of rows face,u,v (face 0-based; header optional), or\n"
              "vertices:L (the level-L vertices refine --limit writes), grid:N (N x N points\n"
              "on every face) or random:K:SEED (K points, the same for the same seed).\n"
              "With --expect the values are compared with a golden written earlier by the\n"
              "same command: exit 0 when every sample is within tolerance, 1 when not.");
  p.positional("CAGE|SCENE", "the control cage, or a scene (.json)");
  addSchemeOption(p);
  p.option("--samples", "SET", "the samples: S.csv, vertices:L, grid:N or random:K:SEED (required)");
  p.option("--frames", "A:B", "a scene's frames, inside the shot (default the whole shot)");
  p.option("--output", "OUT.csv",
           "where to write (default: standard output); a pattern with %04d writes a file per frame", "-o");
  p.option("--write-samples", "FILE", "also write the samples used, as face,u,v CSV");
  p.option("--expect", "GOLDEN.csv", "compare with a golden (one file, or a %04d pattern)");
  p.option("--tolerance", "T", "position tolerance (default 1e-6)");
  p.option("--relative-to", "bbox|absolute",
           "T as a fraction of each frame's bounding-box diagonal (default) or in scene units");
  p.option("--normal-tolerance", "DEG", "normal tolerance in degrees, 0..180 (default 0.001)");
  p.option("--report", "REPORT.json", "write every sample's difference as JSON (with --expect)");
  p.option("--threads", "N", "threads over frames, 1..64 (default 2; output does not depend on it)");
  addMemoryOption(p);
  return p;
}

// A value of [0, max]; `what` is how the message names that range.
double rangeValue(const ArgParser& parser, const ParsedArgs& parsed, std::string_view name, double fallback, double max,
                  const std::string& what) {
  const auto text = parsed.value(name);
  if (!text) return fallback;
  const std::optional<double> v = parseDouble(*text);
  if (!v || !(*v >= 0) || !(*v <= max)) parser.fail(std::string(name) + ": " + expectedNumber(what, *text));
  return *v == 0 ? 0.0 : *v;  // -0 is 0
}

void checkCombinations(const ArgParser& parser, const ParsedArgs& parsed, bool scene) {
  if (!parsed.value("--samples")) parser.fail("missing --samples SET (a file, vertices:L, grid:N or random:K:SEED)");
  if (scene && parsed.has("--scheme")) parser.fail("--scheme is for a cage; a scene names its own scheme");
  if (!scene && parsed.has("--frames")) parser.fail("--frames is for a scene; a cage has no frames");
  if (!parsed.has("--expect"))
    for (const char* option : {"--tolerance", "--relative-to", "--normal-tolerance", "--report"})
      if (parsed.has(option)) parser.fail(std::string(option) + " needs --expect GOLDEN.csv");
}

regression::ShotCheck shotCheck(const ArgParser& parser, const ParsedArgs& parsed) {
  regression::ShotCheck check;
  check.input = parsed.positional[0];
  const bool scene = regression::isScenePath(check.input);
  checkCombinations(parser, parsed, scene);
  check.samples = *parsed.value("--samples");
  if (const auto frames = parsed.value("--frames"))
    check.frames = namingFlag("--frames", "frame range", [&] { return bake::parseFrameRange(*frames); });
  if (!scene) check.scheme = schemeValue(parser, parsed);
  check.golden = parsed.value("--expect").value_or("");
  check.tolerance.position = rangeValue(parser, parsed, "--tolerance", check.tolerance.position,
                                        std::numeric_limits<double>::max(), "a number >= 0");
  // Two unit normals are at most 180 degrees apart: a larger tolerance says nothing more.
  check.tolerance.normalDegrees = rangeValue(parser, parsed, "--normal-tolerance", check.tolerance.normalDegrees, 180,
                                             "an angle in degrees, 0..180");
  const std::string scale =
      parser.choiceValue(parsed, "--relative-to", std::string(regression::kToleranceScaleNames[0].name),
                         namesOf(regression::kToleranceScaleNames));
  check.tolerance.relativeTo = valueNamed(regression::kToleranceScaleNames, scale).value_or(check.tolerance.relativeTo);
  check.threads = parser.intValue(parsed, "--threads", 2, 1, 64);
  return check;
}

std::string countText(const regression::LimitRun& run) {
  std::string text = std::to_string(run.samples.size()) + (run.samples.size() == 1 ? " sample" : " samples");
  if (!run.table.empty() && run.table.front().frame)
    text += " x " + std::to_string(run.table.size()) + (run.table.size() == 1 ? " frame" : " frames");
  return text;
}

int runLimit(Args args) {
  const ArgParser parser = limitParser();
  const ParsedArgs parsed = parser.parse(args);
  if (parsed.helpRequested) {
    std::cout << parser.help();
    return 0;
  }
  applyMemoryOption(parser, parsed);
  const regression::ShotCheck check = shotCheck(parser, parsed);
  const regression::LimitRun run =
      namingFlag("--frames", "frame range", [&] { return regression::evaluateInput(check); });
  for (const std::string& w : run.warnings) std::cerr << "squashpose: warning: " << w << "\n";

  // Everything is computed and checked before the first file is written.
  std::optional<regression::Comparison> comparison;
  if (!check.golden.empty()) {
    std::optional<scene::FrameRange> frames;
    if (run.table.front().frame) frames = scene::FrameRange{*run.table.front().frame, *run.table.back().frame};
    const regression::LimitTable golden = regression::readLimitTable(check.golden, frames);
    comparison = regression::compareLimitTables(golden, run.table, run.samples, check.tolerance, check.golden);
  }
  Files files;
  if (const auto samplesOut = parsed.value("--write-samples"))
    files.emplace_back(*samplesOut, regression::sampleFileText(run.samples.samples));
  const auto output = parsed.value("--output");
  if (output)
    for (auto& file : regression::limitTableFiles(run.table, *output)) files.push_back(std::move(file));
  if (const auto report = parsed.value("--report"))
    files.emplace_back(*report, regression::comparisonJson(*comparison));
  for (const auto& [path, text] : files) writeOutputFile(path, text);

  if (output) std::cout << "limit: wrote " << *output << ": " << countText(run) << "\n";
  if (comparison) {
    std::cout << "limit: " << regression::comparisonSummary(*comparison);
    return comparison->passed() ? 0 : 1;
  }
  if (!output) std::cout << regression::limitTableText(run.table);
  return 0;
}

}  // namespace

SQUASHPOSE_COMMAND("limit", "limit surface of a cage or a scene's frames at samples; compare with goldens", runLimit);

}  // namespace squashpose::cli
