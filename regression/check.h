#pragma once
// One call for a pipeline's own test suite (GoogleTest, pytest through the
// Python module): evaluate a cage or a scene's shot at a sample set, write it
// as a golden, or compare it with one. The same steps `squashpose limit` runs.
//
//   squashpose::regression::ShotCheck check;
//   check.input = "ball.json";  check.frames = {{1, 24}};
//   check.samples = "grid:3";   check.golden = "ball_golden.csv";
//   const auto result = squashpose::regression::checkAgainstGolden(check);
//   EXPECT_TRUE(result.passed()) << squashpose::regression::comparisonSummary(result);
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "regression/compare.h"
#include "regression/limit_table.h"
#include "regression/sample_sets.h"

namespace squashpose::regression {

struct ShotCheck {
  std::string input;                        ///< a scene (.json) or a cage (OBJ, OFF, PLY)
  std::optional<scene::FrameRange> frames;  ///< scene only; default the whole shot
  std::optional<cage::Scheme> scheme;       ///< cage only; default Catmull-Clark (a scene names its own)
  std::string samples = "grid:3";           ///< as `--samples` takes it: vertices:L, grid:N, random:K:SEED or a file
  std::string golden;                       ///< a file of blocks, or a frame pattern ("golden_%04d.csv")
  Tolerance tolerance;
  int threads = 2;  ///< over frames; results do not depend on it
};

/// Whether `path` names a scene (its extension is .json, in any case).
bool isScenePath(const std::string& path);

/// What the input and its sample set evaluate to.
struct LimitRun {
  SampleSet samples;
  LimitTable table;
  std::vector<std::string> warnings;  ///< the cage loader's (a scene's are errors)
};

/// Loads the input (scene or cage), makes the sample set and evaluates the
/// limit surface (every frame of `frames` for a scene). Bad input of any kind
/// is an InputError naming the file. `frames` given for a cage, or `scheme`
/// for a scene, is an InputError.
LimitRun evaluateInput(const ShotCheck& check);

/// evaluateInput, then the golden read and compared. Throws InputError for bad
/// input or a golden of other frames or samples; a surface that moved is not
/// an error but a Comparison that has not passed().
Comparison checkAgainstGolden(const ShotCheck& check);

/// evaluateInput, then the values written to `check.golden` (atomically; one
/// file per frame for a frame pattern). The round trip: a golden written here
/// compares with zero error.
void writeGolden(const ShotCheck& check);

/// The files `table` is written as at `pathOrPattern`: (path, text) for one file
/// of blocks, or one per frame for a frame pattern.
std::vector<std::pair<std::string, std::string>> limitTableFiles(const LimitTable& table,
                                                                 const std::string& pathOrPattern);

/// limitTableFiles, each written atomically (into existing folders).
void writeLimitTable(const LimitTable& table, const std::string& pathOrPattern);

}  // namespace squashpose::regression
