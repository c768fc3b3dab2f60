#include "viewer/core/viewport_painter.h"

#include <chrono>
#include <cmath>

#include "viewer/core/overlay_geometry.h"

namespace squashpose::viewer {

namespace {
OverlayVertex vertex(const Eigen::Vector3d& p, const Rgba& c) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()), c};
}
Rgba withAlpha(Rgba c, float a) {
  c.a = a;
  return c;
}
}  // namespace

void ViewportPainter::paint(Renderer& r, Session& s, const ViewOptions& o, const OrbitCamera& camera,
                            const Viewport& viewport, bool deformed, bool editable) {
  r.setView(viewport, camera);
  uploadMs_ = 0.0;
  if (!s.hasScene()) {
    if (o.grid) r.drawGrid(Eigen::Vector3d::Zero(), 0.1, 50);
    return;
  }
  if (o.grid) {
    // Minor lines at a power of ten suited to the zoom, major lines ten times that.
    const double spacing = std::pow(10.0, std::floor(std::log10(std::max(camera.distance, 1e-3) / 4.0)));
    r.drawGrid(Eigen::Vector3d(camera.target.x(), 0.0, camera.target.z()), spacing, 60);
  }
  if (o.surface) {
    const auto t0 = std::chrono::steady_clock::now();
    const int slot = deformed ? kSlotSurface : kSlotUndeformed;
    const FrameOutput& out = deformed ? s.view().output() : s.view().undeformed();
    r.setTopology(slot, s.view().triangles(), s.view().surfaceRevision());
    r.upload(slot, out.positions, out.normals, out.positionsVersion);
    uploadMs_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    MeshStyle style;
    style.colour = palette::kSurface;
    style.wireframeOver = o.surfaceWireframe;
    r.drawMesh(slot, style);
  }
  if (o.path) paintPath(r, s);
  if (editable && o.cage) paintCarrier(r, s, o, deformed ? s.view().output() : s.view().undeformed());
  if (deformed && o.ghosts) paintGhosts(r, s, o);
}

void ViewportPainter::paintCarrier(Renderer& r, Session& s, const ViewOptions& o, const FrameOutput& shown) {
  // (A new scene is a new surface too.)
  const Edges& edges =
      cageEdges_.get(s.view().surfaceRevision(), [&](Edges& e) { e = cageEdges(s.document().scene().cage); });
  const Points3d& cage = shown.worldCage;
  const deformer::Lattice* lattice = s.sculpt().activeLattice();
  const Selection& sel = s.sculpt().selection();

  // The cage: a lattice layer shows it faintly (its vertices are not editable there).
  lines_.clear();
  const Rgba wire = lattice ? withAlpha(palette::kCageWire, 0.25f) : palette::kCageWire;
  for (const auto& [a, b] : edges) {
    lines_.push_back(vertex(cage.row(a).transpose(), wire));
    lines_.push_back(vertex(cage.row(b).transpose(), wire));
  }
  // Hidden parts dimmed (drawn on top, faint), visible parts at full strength.
  std::vector<OverlayVertex> faint = lines_;
  for (OverlayVertex& v : faint) v.colour.a *= o.xray ? 0.6f : 0.22f;
  r.drawLines(faint, 1.0f, true);
  r.drawLines(lines_, 1.5f, false);

  const Points3d& pts = shown.carrierWorld;
  if (lattice) {
    const std::array<int, 3>& dims = lattice->spec.points;
    const Edges& grid = latticeEdges_.get(dims, [&](Edges& e) { e = latticeEdges(dims); });
    lines_.clear();
    for (const auto& [a, b] : grid) {
      lines_.push_back(vertex(pts.row(a).transpose(), palette::kLattice));
      lines_.push_back(vertex(pts.row(b).transpose(), palette::kLattice));
    }
    r.drawLines(lines_, 1.5f, true);
  }
  points_.clear();
  for (int i = 0; i < pts.rows(); ++i)
    if (!sel.isSelected(i))
      points_.push_back(vertex(pts.row(i).transpose(), lattice ? palette::kLattice : palette::kCageVertex));
  const bool onTop = lattice != nullptr || o.xray;
  std::vector<OverlayVertex> hidden = points_;
  for (OverlayVertex& v : hidden) v.colour.a = 0.25f;
  if (!onTop) r.drawPoints(hidden, 4.0f, true);
  r.drawPoints(points_, 5.0f, onTop);
  points_.clear();
  for (int i = 0; i < pts.rows(); ++i)
    if (sel.isSelected(i)) points_.push_back(vertex(pts.row(i).transpose(), palette::kSelected));
  r.drawPoints(points_, 7.0f, true);  // the selection is always visible, as in Blender
}

void ViewportPainter::paintPath(Renderer& r, Session& s) {
  const std::vector<Eigen::Vector3d>& path = s.view().trackerPath();
  if (path.size() < 2) return;
  lines_.clear();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    lines_.push_back(vertex(path[i], palette::kPath));
    lines_.push_back(vertex(path[i + 1], palette::kPath));
  }
  // Behind the object faintly, in front of it fully.
  std::vector<OverlayVertex> faint = lines_;
  for (OverlayVertex& v : faint) v.colour.a *= 0.3f;
  r.drawLines(faint, 1.5f, true);
  r.drawLines(lines_, 2.0f, false);
  // Frame ticks along the path, as Blender's motion paths show them.
  points_.clear();
  for (const Eigen::Vector3d& p : path) points_.push_back(vertex(p, withAlpha(palette::kPath, 0.6f)));
  r.drawPoints(points_, 3.0f, true);

  points_.clear();
  const int first = s.view().timeline().first();
  const scene::Layer& layer = s.document().scene().layers[s.sculpt().activeLayer()];
  for (const scene::PoseInstance& inst : layer.instances) {
    const int i = inst.frame - first;
    if (i < 0 || i >= static_cast<int>(path.size())) continue;
    const Rgba c = !inst.enabled                             ? palette::kDisabledMark
                   : inst.kind == scene::InstanceShape::Null ? palette::kNullMark
                                                             : palette::kInstanceMark;
    points_.push_back(vertex(path[i], c));
  }
  r.drawPoints(points_, 10.0f, true);
  points_.clear();
  points_.push_back(vertex(path[s.view().frame() - first], palette::kTracker));
  r.drawPoints(points_, 9.0f, true);
}

void ViewportPainter::paintGhosts(Renderer& r, Session& s, const ViewOptions& o) {
  const std::vector<Ghost> ghosts = s.view().ghosts(o.ghostCount);
  int slot = kSlotGhostFirst;
  for (const Ghost& g : ghosts) {
    if (g.frame == s.view().frame()) continue;  // the instance at this frame is the surface itself
    const std::uint64_t id = (s.document().rigRevision() << 24) ^ (s.view().surfaceRevision() << 12) ^
                             static_cast<std::uint64_t>(g.sceneIndex.value());
    const auto t0 = std::chrono::steady_clock::now();
    r.setTopology(slot, s.view().triangles(), s.view().surfaceRevision());
    r.upload(slot, *g.positions, *g.normals, id);
    uploadMs_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    MeshStyle style;
    style.colour = g.null ? palette::kGhostNull : palette::kGhostSculpt;
    r.drawMesh(slot, style);
    ++slot;
  }
}

}  // namespace squashpose::viewer
