// `squashpose bake SCENE`: a thin shell over bake::bake — arguments in,
// a progress bar on a terminal, one summary line out.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "base/error.h"
#include "cli/args.h"
#include "cli/cage_options.h"
#include "cli/command.h"
#include "cli/flag_errors.h"
#include "bake/bake.h"
#include "scene/scene_edits.h"
#include "scene/scene_io.h"

namespace squashpose::cli {

namespace {

std::string clock(double seconds) {
  const long s = seconds < 0 ? 0 : static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

std::string megabytes(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MB", bytes / 1e6);
  return text;
}

// One line on stderr, redrawn at most ten times a second: stage, bar, units
// done, rate, time left. Only used when stderr is a terminal.
class ProgressBar {
 public:
  void update(const bake::BakeProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    const bool last = p.done == p.total;
    if (!last && drawn_ && now - lastDraw_ < std::chrono::milliseconds(100)) return;
    lastDraw_ = now;
    drawn_ = true;
    const bool frames = p.stage == "obj";
    if (p.stage != stage_) {
      stage_ = std::string(p.stage);
      stageStart_ = p.seconds;
    }
    const double elapsed = p.seconds - stageStart_;
    const double rate = elapsed > 0 ? p.done / elapsed : 0.0;
    constexpr int width = 28;
    const int filled = p.total > 0 ? width * p.done / p.total : width;
    char line[160];
    std::snprintf(line, sizeof line, "\r%s [%s%s] %d/%d %s  %.1f/s  %s left\033[K", stage_.c_str(),
                  std::string(filled, '#').c_str(), std::string(width - filled, '-').c_str(), p.done, p.total,
                  frames             ? "frames"
                  : p.stage == "glb" ? "targets"
                                     : "files",
                  rate, clock(rate > 0 ? (p.total - p.done) / rate : 0).c_str());
    std::fputs(line, stderr);
    std::fflush(stderr);
  }
  void finish() {
    if (drawn_) std::fputs("\r\033[K", stderr);
  }

 private:
  bool drawn_ = false;
  std::string stage_;
  double stageStart_ = 0;
  std::chrono::steady_clock::time_point lastDraw_;
};

int runBake(Args args) {
  ArgParser parser("bake", "SCENE [options]",
                   "Bakes a scene's shot to files: a GLB blend-shape animation (glTF 2.0), an OBJ per\n"
                   "frame, the pose features and instance weights as CSV, and a PNG plot of them.\n"
                   "Options default to the scene's \"output\" settings. Nothing is written when the\n"
                   "scene or an option is bad (exit 2); the files are written all together or not at all.");
  parser.positional("SCENE", "the scene file (JSON)")
      .option("--output", "DIR", "folder for the files, created if missing (default .)", "-o")
      .option("--frames", "A:B", "frames to bake, inside the shot (default the whole shot)")
      .option("--clip", "NAME",
              "glTF scenes: bake another clip of the skeleton with the same instances\n"
              "(their poses and scales from the clip they were sculpted on)")
      .option("--level", "L", "refinement level 0..6 (default the scene's)")
      .flag("--limit", "limit surface positions and normals")
      .flag("--no-limit", "the level-L vertices instead of the limit surface")
      .option("--formats", "LIST", "comma-separated, of glb, obj, csv, png (default the scene's)")
      .option("--name", "NAME", "base name of the files (default the scene's, else its file name)")
      .option("--threads", "N", "threads over frames, 1..64 (default 2; output does not depend on it)")
      .flag("--quiet", "print errors only");
  addMemoryOption(parser);
  const ParsedArgs parsed = parser.parse(args);
  if (parsed.helpRequested) {
    std::cout << parser.help();
    return 0;
  }
  applyMemoryOption(parser, parsed);
  if (parsed.has("--limit") && parsed.has("--no-limit")) parser.fail("--limit and --no-limit contradict each other");

  bake::BakeOptions options;
  options.outDir = parsed.value("--output").value_or(".");
  if (const auto frames = parsed.value("--frames"))
    options.frames = namingFlag("--frames", "frame range", [&] { return bake::parseFrameRange(*frames); });
  if (parsed.has("--level")) options.level = parser.intValue(parsed, "--level", 2, 0, 6);
  if (parsed.has("--limit")) options.limit = true;
  if (parsed.has("--no-limit")) options.limit = false;
  if (const auto formats = parsed.value("--formats"))
    options.formats = namingFlag("--formats", "formats", [&] { return bake::parseFormats(*formats); });
  options.name = parsed.value("--name").value_or("");
  options.threads = parser.intValue(parsed, "--threads", 2, 1, 64);
  const bool quiet = parsed.has("--quiet");

  scene::Scene scene = scene::loadScene(parsed.positional[0]);
  if (const auto clip = parsed.value("--clip")) try {
      scene::showGltfClip(scene, *clip);
    } catch (const InputError& e) {
      throw InputError("--clip " + *clip + ": " + e.what());
    }
  ProgressBar bar;
  if (!quiet && isatty(STDERR_FILENO)) options.progress = [&bar](const bake::BakeProgress& p) { bar.update(p); };
  bake::BakeResult result;
  try {
    // Only --frames gives the bake a frame range, so the range the library
    // refuses is the flag's.
    result = namingFlag("--frames", "frame range", [&] { return bake::bake(scene, options); });
  } catch (...) {
    bar.finish();
    throw;
  }
  bar.finish();
  if (quiet) return 0;
  for (const std::string& warning : result.warnings) std::cerr << "squashpose: warning: " << warning << "\n";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.1f", result.seconds > 0 ? result.frames / result.seconds : 0.0);
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.2f", result.seconds);
  std::cout << "bake: " << result.files.size() << " files (" << megabytes(result.bytes) << ") for " << result.frames
            << (result.frames == 1 ? " frame in " : " frames in ") << seconds << " s (" << rate << " frames/s) in "
            << options.outDir << "\n";
  return 0;
}

}  // namespace

SQUASHPOSE_COMMAND("bake", "bake a scene to GLB, OBJ frames, pose CSV and a PNG plot", runBake);

}  // namespace squashpose::cli
