#pragma once
// What one viewport shows, drawn through the Renderer interface: the ground
// grid, the shaded surface (with or without the deformation), ghosts of the
// nearest pose instances, the tracker's path with the instance frames, and the
// editable carrier (cage wireframe and vertices, or lattice) with its
// selection. GPU-free: tests run it against a recording renderer.
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "viewer/core/cached.h"
#include "viewer/core/renderer.h"
#include "viewer/core/session.h"
#include "viewer/core/view_options.h"

namespace squashpose::viewer {

/// The viewer's palette, in one place so the look stays consistent.
namespace palette {
inline constexpr Rgba kSurface{0.80f, 0.56f, 0.43f, 1.0f};  ///< warm clay
inline constexpr Rgba kGhostSculpt{0.50f, 0.70f, 1.00f, 0.22f};
inline constexpr Rgba kGhostNull{0.75f, 0.75f, 0.78f, 0.14f};
inline constexpr Rgba kCageWire{0.92f, 0.92f, 0.96f, 0.70f};
inline constexpr Rgba kCageVertex{0.10f, 0.10f, 0.12f, 1.0f};
inline constexpr Rgba kSelected{1.00f, 0.55f, 0.08f, 1.0f};  ///< Blender's selection orange
inline constexpr Rgba kLattice{0.72f, 0.48f, 1.00f, 0.85f};
inline constexpr Rgba kPath{0.35f, 0.78f, 1.00f, 0.85f};
inline constexpr Rgba kTracker{1.00f, 0.90f, 0.25f, 1.0f};
inline constexpr Rgba kInstanceMark{0.35f, 0.95f, 0.45f, 1.0f};
inline constexpr Rgba kNullMark{0.75f, 0.75f, 0.80f, 1.0f};
inline constexpr Rgba kDisabledMark{0.40f, 0.40f, 0.42f, 1.0f};
}  // namespace palette

/// Mesh slots of the renderer.
enum MeshSlot : int { kSlotSurface = 0, kSlotUndeformed = 1, kSlotGhostFirst = 2 };

class ViewportPainter {
 public:
  /// Draws one viewport. `deformed` false draws the undeformed animation
  /// (the "without" side of the comparison): surface, cage and lattice alike.
  /// `editable` draws the carrier with its selection.
  void paint(Renderer& renderer, Session& session, const ViewOptions& options, const OrbitCamera& camera,
             const Viewport& viewport, bool deformed, bool editable);

  /// Milliseconds spent in Renderer::upload during the last paint.
  double lastUploadMs() const { return uploadMs_; }

 private:
  void paintCarrier(Renderer& r, Session& s, const ViewOptions& o, const FrameOutput& shown);
  void paintPath(Renderer& r, Session& s);
  void paintGhosts(Renderer& r, Session& s, const ViewOptions& o);

  using Edges = std::vector<std::pair<int, int>>;
  Cached<Edges, Revision> cageEdges_;               // by surface
  Cached<Edges, std::array<int, 3>> latticeEdges_;  // by the lattice's points
  std::vector<OverlayVertex> lines_, points_;
  double uploadMs_ = 0.0;
};

}  // namespace squashpose::viewer
