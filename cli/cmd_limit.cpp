// squashpose limit CAGE --samples S.csv: exact limit-surface points and normals.
#include <cstdio>
#include <iostream>
#include <vector>

#include "base/file_io.h"
#include "base/error.h"
#include "cage/refiner.h"
#include "cli/args.h"
#include "cli/cage_options.h"
#include "cli/command.h"
#include "cli/samples_csv.h"

namespace squashpose::cli {
namespace {

ArgParser limitParser() {
  ArgParser p("limit", "CAGE --samples S.csv [options]",
              "Evaluates the limit surface of a cage at (face, u, v) samples: reads CSV rows\n"
              "face,u,v (face 0-based; header line optional) and writes CSV rows\n"
              "x,y,z,nx,ny,nz (unit normals) with 17 significant digits.");
  p.positional("CAGE", "the control cage");
  addSchemeOption(p);
  p.option("--samples", "S.csv", "the samples to evaluate (required)");
  p.option("--output", "OUT.csv", "where to write (default: standard output)", "-o");
  addMemoryOption(p);
  return p;
}

// Runs the samples one by one to find which line the refiner refused, so the
// message names the file and line rather than just "sample out of range".
[[noreturn]] void rethrowWithLine(const cage::Refiner& refiner, const cage::Cage& cage,
                                  const std::vector<SampleRow>& rows, const std::string& name,
                                  const InputError& error) {
  cage::Points3d p(1, 3), n(1, 3);
  for (const SampleRow& row : rows) {
    try {
      refiner.evaluateLimitAt(cage.restPositions, {&row.sample, 1}, p, n);
    } catch (const InputError& e) {
      // The refiner numbers the sample within this one-sample call; the line says which.
      std::string what = e.what();
      if (const auto at = what.find("sample 0: "); at != std::string::npos) what.erase(0, at + 10);
      throw InputError(name + ":" + std::to_string(row.line) + ": " + what);
    }
  }
  throw error;
}

int runLimit(Args args) {
  const ArgParser parser = limitParser();
  const ParsedArgs parsed = parser.parse(args);
  if (parsed.helpRequested) {
    std::cout << parser.help();
    return 0;
  }
  applyMemoryOption(parser, parsed);
  const auto samplesPath = parsed.value("--samples");
  if (!samplesPath) parser.fail("missing --samples S.csv");
  const cage::Cage cage = loadCageWithScheme(parser, parsed, parsed.positional[0]);
  const std::vector<SampleRow> rows = parseSamplesCsv(readWholeFile(*samplesPath), *samplesPath);
  for (const SampleRow& row : rows)
    if (row.sample.face >= cage.faceCount())
      throw InputError(*samplesPath + ":" + std::to_string(row.line) + ": face " +
                       std::to_string(row.sample.face) + " out of range (the cage has faces 0.." +
                       std::to_string(cage.faceCount() - 1) + ")");

  cage::RefinerOptions options;
  options.level = 0;  // the limit is exact whatever the level; level 0 keeps the tables small
  options.limit = true;
  const cage::Refiner refiner(cage, options);
  std::vector<cage::SurfaceSample> samples;
  samples.reserve(rows.size());
  for (const SampleRow& row : rows) samples.push_back(row.sample);
  cage::Points3d positions(static_cast<Eigen::Index>(samples.size()), 3);
  cage::Points3d normals(static_cast<Eigen::Index>(samples.size()), 3);
  try {
    refiner.evaluateLimitAt(cage.restPositions, samples, positions, normals);
  } catch (const InputError& e) {
    rethrowWithLine(refiner, cage, rows, *samplesPath, e);
  }

  std::string out = "x,y,z,nx,ny,nz\n";
  char buffer[160];
  for (Eigen::Index i = 0; i < positions.rows(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", positions(i, 0),
                  positions(i, 1), positions(i, 2), normals(i, 0), normals(i, 1), normals(i, 2));
    out += buffer;
  }
  if (const auto output = parsed.value("--output")) {
    writeOutputFile(*output, out);
    std::cout << "limit: wrote " << *output << ": " << rows.size() << " samples\n";
  } else {
    std::cout << out;
  }
  return 0;
}

}  // namespace

SQUASHPOSE_COMMAND("limit", "evaluate the limit surface at face,u,v samples (CSV)", runLimit);

}  // namespace squashpose::cli
