#pragma once
// The limit surface at a sample set, for a bare cage or for each frame of a
// scene's deformed shot, and its text form: the CSV `squashpose limit` writes
// and a golden file is.
//
// Text form. One block per frame: the header `x,y,z,nx,ny,nz`, then one row per
// sample, in the sample set's order, each number as %.17g (reads back to the same
// double). A scene's block is preceded by a line `# frame F`; a cage's single
// block has none, so `limit CAGE` output is plain CSV. Written one file per
// frame, each file is one block without the frame line.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cage/cage.h"
#include "subdiv/refiner.h"
#include "regression/sample_file.h"
#include "scene/scene.h"

namespace squashpose::regression {

using cage::Points3d;

/// Limit positions and unit normals at each sample, in double precision.
struct LimitFrame {
  std::optional<int> frame;  ///< the scene frame; absent for a bare cage
  Points3d positions;        ///< samples by 3, world space
  Points3d normals;          ///< samples by 3; zero where the tangents are degenerate
};

/// Frames in increasing order (one frame, without number, for a cage).
using LimitTable = std::vector<LimitFrame>;

/// `refiner.evaluateLimitAt` at `samples` on `cagePositions`, with any refusal
/// (a (u, v) outside its face, a hole) named as the sample set names it
/// ("s.csv:12: face 3 has no limit surface (hole)").
LimitFrame evaluateLimit(const subdiv::Refiner& refiner, const Eigen::Ref<const Points3d>& cagePositions,
                         const SampleSet& samples);

/// The limit surface of the cage at its rest positions.
LimitTable limitOfCage(const cage::Cage& cage, const SampleSet& samples);

/// The limit surface of the scene's deformed cage at each frame of `frames`
/// (which must lie in the shot), through the same Rig::compile the bake uses:
/// world space, M(t)·(base(t) + Σ α d). Frames are spread over `threads`
/// threads; the result does not depend on it. Throws InputError for a bad
/// scene (as the bake does) or a frame range outside the shot.
LimitTable limitOfShot(const scene::Scene& scene, scene::FrameRange frames, const SampleSet& samples, int threads = 2);

/// One block: the header and the rows, without a frame line.
std::string limitBlockText(const LimitFrame& frame);

/// Every block, each scene frame after its `# frame F` line.
std::string limitTableText(const LimitTable& table);

/// Reads the text form back (one or more blocks). `name` names the file in
/// errors ("golden.csv:14: expected 6 numbers x,y,z,nx,ny,nz"). A block
/// without frame line is a cage's (or one frame of a per-frame file).
LimitTable parseLimitTable(std::string_view text, const std::string& name);

/// Whether an output or golden path stands for one file per frame: it holds a
/// printf frame field, %d or %0Nd ("golden_%04d.csv"; %% is a plain percent).
bool isFramePattern(const std::string& path);

/// `pattern` with the frame number in its frame field ("golden_0012.csv").
std::string framePath(const std::string& pattern, int frame);

/// A golden as written: one file of blocks, or for a frame pattern one file per
/// frame of `frames` (each block then takes its frame from its file name).
LimitTable readLimitTable(const std::string& pathOrPattern, std::optional<scene::FrameRange> frames);

}  // namespace squashpose::regression
