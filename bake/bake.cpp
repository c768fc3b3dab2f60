#include "bake/bake.h"

#include <algorithm>
#include <atomic>
#include <climits>
#include <chrono>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "base/atomic_file.h"
#include "base/file_io.h"
#include "base/parallel.h"
#include "base/error.h"
#include "base/memory_limit.h"
#include "bake/export_csv.h"
#include "bake/export_glb.h"
#include "bake/export_obj_sequence_commits.h"
#include "bake/export_obj_sequence.h"
#include "bake/export_plot.h"
#include "base/staging_folder.h"
#include "deformer/shot_samples.h"
#include "bake/text_fields.h"
#include "base/number_text.h"
#include "base/text_quote.h"
#include "deformer/diagnostics.h"
#include "deformer/rig.h"
#include "scene/frame_range.h"
#include "scene/names.h"

namespace squashpose::bake {

namespace fs = std::filesystem;

namespace {

// OBJ frames written and waiting to be flushed and renamed; each holds a
// file descriptor, none holds memory (their bytes are in the page cache).
constexpr std::size_t kPendingObjFiles = 16;
// Threads waiting in fsync at once (bake/export_obj_sequence_commits.h).
constexpr int kObjCommitters = 4;

using Clock = std::chrono::steady_clock;

bool wants(const std::vector<std::string>& formats, const char* format) {
  return std::find(formats.begin(), formats.end(), format) != formats.end();
}

/// "glb, obj, csv or png" (lastJoin " or ") from the one format table.
std::string formatList(const char* lastJoin) {
  std::string out;
  for (std::size_t i = 0; i < scene::kOutputFormatNames.size(); ++i) {
    if (i > 0) out += i + 1 == scene::kOutputFormatNames.size() ? lastJoin : ", ";
    out += scene::kOutputFormatNames[i];
  }
  return out;
}

int parseInt(std::string_view text, std::string_view whole) {
  const std::optional<long long> value = parseInteger(text, INT_MIN, INT_MAX);
  if (!value) throw InputError("frame range: expected A:B with integer frames, got " + quotedToken(whole));
  return static_cast<int>(*value);
}

// A name as a message can show it: quoted, NUL and other control bytes as \xNN.
std::string printableName(const std::string& name) {
  std::string out = "'";
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) {
      out += c;
      continue;
    }
    static const char kHex[] = "0123456789abcdef";
    out += "\\x";
    out += kHex[byte >> 4];
    out += kHex[byte & 15];
  }
  return out + "'";
}

// Everything checked before a file is touched.
struct Plan {
  scene::FrameRange frames;
  std::vector<std::string> formats;
  std::string name;
  fs::path outDir;
  int level = 2;
  bool limit = true;
};

Plan makePlan(const scene::Scene& scene, const BakeOptions& options) {
  Plan plan;
  plan.formats = options.formats ? *options.formats : scene.output.formats;
  if (plan.formats.empty()) throw InputError("formats: nothing to bake (give some of " + formatList(", ") + ")");
  for (const std::string& format : plan.formats)
    if (!scene::isOutputFormat(format))
      throw InputError("formats: unknown format '" + format + "' (expected " + formatList(" or ") + ")");

  const scene::FrameRange shot = scene.animation.range;
  plan.frames = options.frames.value_or(shot);
  scene::requireFramesInShot(plan.frames, shot);

  plan.level = options.level.value_or(scene.output.level);
  if (plan.level < 0 || plan.level > 6) throw InputError("level " + std::to_string(plan.level) + ": expected 0..6");
  plan.limit = options.limit.value_or(scene.output.limit);

  plan.name = options.name.empty() ? defaultBakeName(scene) : options.name;
  if (plan.name.empty() || plan.name == "." || plan.name == ".." ||
      plan.name.find_first_of("/\\") != std::string::npos || plan.name.find('\0') != std::string::npos)
    throw InputError("output name " + printableName(plan.name) +
                     ": expected a file name without folders or NUL characters");

  plan.outDir = options.outDir.empty() ? fs::path(".") : fs::path(options.outDir);
  std::error_code ec;
  if (fs::exists(plan.outDir, ec) && !fs::is_directory(plan.outDir, ec))
    throw InputError(plan.outDir.string() + ": output path exists and is not a folder");
  return plan;
}

// Shared by the progress reports of all threads.
class ProgressReporter {
 public:
  ProgressReporter(const BakeOptions& options, int framesTotal, Clock::time_point start)
      : callback_(options.progress), framesTotal_(framesTotal), start_(start) {}

  void report(std::string_view stage, int done, int total, bool frame) {
    if (!callback_) {
      if (frame) ++framesDone_;
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (frame) ++framesDone_;
    BakeProgress progress;
    progress.stage = stage;
    progress.done = done;
    progress.total = total;
    progress.framesDone = framesDone_;
    progress.framesTotal = framesTotal_;
    progress.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    callback_(progress);
  }

 private:
  std::function<void(const BakeProgress&)> callback_;
  std::mutex mutex_;
  std::atomic<int> framesDone_{0};
  int framesTotal_;
  Clock::time_point start_;
};

// The OBJ sequence, frames shared out over threads. Each frame's bytes depend
// only on the frame, so the files do not depend on the thread count. The files
// are put in place in the background (BackgroundCommits), so a frame is done
// when its file is.
void writeObjSequence(const deformer::Rig& rig, const Plan& plan, int threads, ProgressReporter& reporter,
                      std::vector<std::string>& files, std::uint64_t& bytes) {
  const int count = plan.frames.count();
  std::vector<std::string> paths(count);
  std::vector<std::uint64_t> sizes(count, 0);
  const subdiv::Refiner& refiner = rig.refiner();
  const std::string kind = plan.limit ? "limit surface" : "level-" + std::to_string(plan.level) + " vertices";
  int done = 0;  // counted by the committers, one report at a time
  detail::BackgroundCommits commits(kObjCommitters, kPendingObjFiles,
                                    [&] { reporter.report("obj", ++done, count, true); });

  struct FrameState {
    std::unique_ptr<deformer::Rig::Workspace> workspace;
    cage::Points3f positions, normals;
    ObjFrameWriter writer;
  };
  auto makeState = [&] {
    const int n = refiner.outputVertexCount();
    return FrameState{rig.makeWorkspace(), cage::Points3f(n, 3), cage::Points3f(n, 3), {}};
  };
  parallelFor(count, std::clamp(threads, 1, count), makeState, [&](FrameState& s, int k) {
    const int frame = plan.frames.first + k;
    rig.evaluate(frame, *s.workspace, s.positions, s.normals);
    paths[k] = (plan.outDir / objFrameFileName(plan.name, frame)).string();
    auto file = std::make_unique<AtomicFile>(paths[k]);
    s.writer.write(s.positions, s.normals, refiner.outputVerticesPerFace(), refiner.outputFaceIndices(),
                   "squashpose " + plan.name + " frame " + std::to_string(frame) + ", level " +
                       std::to_string(plan.level) + " " + kind + ", world space",
                   [&](std::string_view piece) { file->write(piece); });
    sizes[k] = file->bytesWritten();
    commits.add(std::move(file));
  });
  commits.finish();
  for (int k = 0; k < count; ++k) {
    files.push_back(paths[k]);
    bytes += sizes[k];
  }
}

/// A glTF character's GLB keeps its rig, its morph targets applied before
/// skinning (bind space, as its cage deltas are). A lattice layer's deltas
/// stay in object space, after the skinning: no morph target of the skinned
/// mesh is them, so such a layer with shapes is refused rather than written wrong.
void refuseObjectSpaceTargets(const deformer::Rig& rig) {
  for (int l = 0; l < rig.layerCount(); ++l) {
    if (!rig.lattice(l)) continue;
    for (const deformer::EnabledInstanceIndex i : rig.enabledInstances(l))
      if (!rig.instanceCageDelta(l, i).isZero(0.0))
        throw InputError("formats: glb: layers[" + std::to_string(l) +
                         "] is a lattice layer, whose deltas stay in "
                         "object space, after the skin: the glTF character's GLB carries bind-space cage deltas "
                         "only; bake obj, csv or png");
  }
}

}  // namespace

std::string defaultBakeName(const scene::Scene& scene) {
  if (!scene.output.name.empty()) return scene.output.name;
  if (!scene.path.empty()) {
    const std::string stem = fs::path(scene.path).stem().string();
    if (!stem.empty()) return stem;
  }
  return "scene";
}

scene::FrameRange parseFrameRange(std::string_view text) {
  const std::size_t colon = text.find(':');
  scene::FrameRange range;
  if (colon == std::string_view::npos) {
    range.first = range.last = parseInt(text, text);
  } else {
    range.first = parseInt(text.substr(0, colon), text);
    range.last = parseInt(text.substr(colon + 1), text);
  }
  if (range.first > range.last)
    throw InputError("frame range " + std::string(text) + ": the first frame is after the last");
  return range;
}

std::vector<std::string> parseFormats(std::string_view text) {
  std::vector<std::string> formats;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string format(text.substr(start, comma - start));
    if (format.empty()) throw InputError("formats '" + std::string(text) + "': empty format name");
    if (!scene::isOutputFormat(format))
      throw InputError("formats: unknown format '" + format + "' (expected " + formatList(" or ") + ")");
    if (!wants(formats, format.c_str())) formats.push_back(format);
    start = comma + 1;
  }
  return formats;
}

BakeResult bake(const scene::Scene& scene, const BakeOptions& options) {
  const Clock::time_point start = Clock::now();
  const Plan plan = makePlan(scene, options);
  const bool glb = wants(plan.formats, "glb"), obj = wants(plan.formats, "obj");
  const bool csv = wants(plan.formats, "csv"), png = wants(plan.formats, "png");

  checkMemoryEstimate(
      "baking " + std::to_string(plan.frames.count()) + " frames at level " + std::to_string(plan.level),
      estimateBakeMemory(scene, options));
  deformer::RigOptions rigOptions;
  rigOptions.buildRefiner = glb || obj;
  rigOptions.level = plan.level;
  rigOptions.limit = plan.limit;
  const Clock::time_point compileStart = Clock::now();
  const deformer::Rig rig = deformer::Rig::compile(scene, rigOptions);
  const bool perVertex = rig.hasPerVertexAnimation();
  const double compileSeconds = std::chrono::duration<double>(Clock::now() - compileStart).count();
  const cage::GltfCharacter* character = scene.animation.gltf.character.get();
  if (glb && character) refuseObjectSpaceTargets(rig);
  if (glb) planGlb(rig, plan.frames, perVertex && !character, character);  // size check before anything is written

  BakeResult result;
  result.compileSeconds = compileSeconds;
  result.warnings = deformer::shotWarnings(scene, rig);
  result.frames = plan.frames.count();

  // Every file goes to a staging folder first and is moved into place only
  // when all are written: a failed bake leaves the output folder as it was.
  StagingFolder staging(plan.outDir, plan.name);
  Plan staged = plan;
  staged.outDir = staging.path();

  // Errors name the file the user asked for, not its staged copy.
  try {
    ProgressReporter reporter(options, plan.frames.count(), start);
    const deformer::ShotSamples samples = deformer::sampleShot(rig, plan.frames);
    auto write = [&](const std::string& file, std::string_view bytes) {
      const std::string path = (staged.outDir / file).string();
      writeFileAtomically(path, bytes);
      result.files.push_back(path);
      result.bytes += bytes.size();
    };

    if (obj) writeObjSequence(rig, staged, options.threads, reporter, result.files, result.bytes);
    if (glb) {
      GlbOptions glbOptions;
      glbOptions.name = plan.name;
      glbOptions.perVertexFrames = perVertex && !character;
      glbOptions.restCage = &rig.restCage();
      glbOptions.character = character;
      if (character && !scene.animation.gltf.clip.empty())
        glbOptions.clip = cage::findGltfClip(*character, scene.animation.gltf.clip);
      glbOptions.progress = [&](int done, int total) { reporter.report("glb", done, total, false); };
      const std::string path = (staged.outDir / (plan.name + ".glb")).string();
      result.bytes += writeGlbFile(rig, samples, glbOptions, path);
      result.files.push_back(path);
    }
    if (csv)
      for (int l = 0; l < static_cast<int>(samples.layers.size()); ++l) {
        write(poseCsvFileName(samples, plan.name, l), poseCsvText(samples, l));
        reporter.report("csv", l + 1, static_cast<int>(samples.layers.size()), false);
      }
    if (png) {
      PlotOptions plotOptions;
      std::string fps;
      appendNumber(fps, samples.fps);
      plotOptions.title = plan.name + "  FRAMES " + std::to_string(plan.frames.first) + "-" +
                          std::to_string(plan.frames.last) + "  " + fps + " FPS";
      write(plan.name + ".png", posePlotPng(samples, plotOptions));
      reporter.report("png", 1, 1, false);
    }
  } catch (const InputError& e) {
    throw InputError(staging.inFinalTerms(e.what()));
  }
  result.files = staging.commit(result.files);
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace squashpose::bake
