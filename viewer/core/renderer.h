#pragma once
// The small interface the viewer draws through (as polyscope keeps its logic
// apart from its GL backend): meshes live in numbered slots and are uploaded
// only when their content id changes; overlays are immediate lines and points.
// viewer/gl/gl_renderer.h implements it with OpenGL 3.3; tests record the calls.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "cage/cage.h"
#include "viewer/core/camera.h"

namespace squashpose::viewer {

struct Rgba {
  float r = 1, g = 1, b = 1, a = 1;
};

struct OverlayVertex {
  float x = 0, y = 0, z = 0;
  Rgba colour;
};

struct MeshStyle {
  Rgba colour;                 ///< base colour; alpha < 1 draws transparently (ghosts)
  bool wireframeOver = false;  ///< thin edges of the triangles drawn over the shading
};

class Renderer {
 public:
  virtual ~Renderer() = default;

  /// Starts a frame of `width` by `height` pixels (clears to the background).
  virtual void beginFrame(int width, int height) = 0;
  /// Sets the viewport rectangle and camera for what follows.
  virtual void setView(const Viewport& viewport, const OrbitCamera& camera) = 0;

  /// Triangles of a slot (3 indices each); re-sent only when topologyId changes.
  virtual void setTopology(int slot, std::span<const std::uint32_t> triangles, std::uint64_t topologyId) = 0;
  /// Vertex data of a slot; re-sent only when contentId changes. Returns true if uploaded.
  virtual bool upload(int slot, const cage::Points3f& positions, const cage::Points3f& normals,
                      std::uint64_t contentId) = 0;
  virtual void drawMesh(int slot, const MeshStyle& style) = 0;

  /// Ground grid on y = 0 around `centre`: minor lines every `spacing`, major every 10.
  virtual void drawGrid(const Eigen::Vector3d& centre, double spacing, int halfCount) = 0;
  /// Pairs of vertices; width in pixels; onTop ignores depth (still dimmed when hidden).
  virtual void drawLines(std::span<const OverlayVertex> segments, float width, bool onTop) = 0;
  /// Round points, size in pixels.
  virtual void drawPoints(std::span<const OverlayVertex> points, float size, bool onTop) = 0;
};

}  // namespace squashpose::viewer
