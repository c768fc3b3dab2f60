#pragma once
// What the viewport shows; toggled from the View panel and a few keys.

namespace squashpose::viewer {

/// With/without comparison of the deformation (paper Fig. 7c, d).
enum class Comparison {
  With,        ///< the deformed surface (default)
  Without,     ///< the undeformed animation only (toggle with W)
  SideBySide,  ///< left: with, right: without (Shift+W)
};

struct ViewOptions {
  bool surface = true;            ///< shaded subdivision surface
  bool surfaceWireframe = false;  ///< refined edges over the shading
  bool cage = true;               ///< cage wireframe and vertices
  bool grid = true;               ///< ground grid at y = 0
  bool path = true;               ///< tracker motion path with instance frames
  bool ghosts = false;            ///< transparent pose-instance sculpts (paper Fig. 5)
  int ghostCount = 3;             ///< only the k nearest in pose space; <= 0 all
  bool xray = false;              ///< pick and show cage vertices behind the surface (Alt+Z)
  bool itemPanel = false;         ///< the viewport's sidebar with the selection's median (N)
  Comparison comparison = Comparison::With;
};

}  // namespace squashpose::viewer
