#pragma once
// Pose and weight curves as CSV, one file per layer: a header row, then one
// row per frame — frame, time, the raw pose dimensions, the normalised ones,
// and every instance's α. Numbers are shortest round-trip, so the same shot
// gives the same bytes, and the rows of a frame do not depend on the range.
#include <string>

#include "deformer/shot_samples.h"

namespace squashpose::bake {

/// Header: `frame,time,raw:<dim>...,normalised:<dim>...,alpha:<instance>...`
/// (dimension names from Rig::poseSpace; fields quoted when needed).
std::string poseCsvText(const deformer::ShotSamples& samples, int layer);

/// File name of a layer's CSV: `NAME.<layer>.csv` with the layer name made file-safe;
/// the layer's index is used instead when the name is empty or repeated.
std::string poseCsvFileName(const deformer::ShotSamples& samples, const std::string& name, int layer);

}  // namespace squashpose::bake
