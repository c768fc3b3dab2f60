#pragma once
// The pose plot (PNG): one panel per layer, as the paper's Fig. 4 plots the
// hand's X and Z over the walk. Each panel has two charts over the baked
// frames: the normalised pose dimensions, and every instance's weight α(t).
// Each instance's frame is a dashed rule through both charts, numbered at
// the top and listed in the legend ("1 stretch-before @10"); a disc marks
// the trained pose on the pose curves and α at its own frame. An animator
// sees at a glance where each instance acts and where its pose recurs.
#include <string>

#include "deformer/shot_samples.h"

namespace squashpose::bake {

struct PlotOptions {
  int width = 1280;       ///< image width in pixels; default 1280
  int panelHeight = 460;  ///< height of one layer's panel; default 460
  std::string title;      ///< drawn at the top; default none
};

/// PNG bytes (RGB, 8 bit). Deterministic: the same samples give the same bytes.
std::string posePlotPng(const deformer::ShotSamples& samples, const PlotOptions& options = {});

}  // namespace squashpose::bake
