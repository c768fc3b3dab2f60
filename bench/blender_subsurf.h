#pragma once
// Blender on the refinement's per-frame work (bench/blender_subsurf.py), for
// the ratio the refinement benchmark prints when Blender is installed.
#include <optional>

namespace squashpose::bench {

/// Blender's milliseconds per frame for a quad sphere of k quads per cube side,
/// `keys` keyed shape keys and a Subdivision Surface modifier at `level`, over
/// `frames` frames; nothing when `blender` is not on PATH, when
/// SQUASHPOSE_BENCH_BLENDER=0, or when the run fails.
std::optional<double> blenderSubsurfMsPerFrame(int k, int level, int keys, int frames);

}  // namespace squashpose::bench
