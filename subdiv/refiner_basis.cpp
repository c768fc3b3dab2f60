// The 1D tables the grid kernels share (refiner_tables.h, Basis1D): uniform
// cubic B-spline values, derivatives and subdivision weights at the level-L
// points of a patch of depth L - k, with the phantom points of a boundary
// folded in; then the same in the layouts the kernels read.
#include <array>
#include <cstddef>
#include <vector>

#include "subdiv/refiner_tables.h"

namespace squashpose::subdiv::detail {

namespace {

// Phantom points outside a boundary edge are linear extrapolations
// (P0 = 2 P1 - P2), so folding them into the weights keeps everything separable.
void fold(double w[4], int f) {
  if (f & 1) {
    w[1] += 2.0 * w[0];
    w[2] -= w[0];
    w[0] = 0.0;
  }
  if (f & 2) {
    w[2] += 2.0 * w[3];
    w[1] -= w[3];
    w[3] = 0.0;
  }
}

void push(std::vector<float>& dst, double w[4], int f) {
  fold(w, f);
  for (int a = 0; a < 4; ++a) dst.push_back(static_cast<float>(w[a]));
}

}  // namespace

void Basis1D::build() {
  for (int k = 0; k <= kMaxGridDepth; ++k) {
    const int n = 1 << k;
    // 1D B-spline subdivision of control points at positions -1,0,1,2 (level-d
    // spacing): each step keeps the span whose points depend on these four only.
    // After k steps that span is positions -1..n+1 in level-L spacing.
    std::vector<std::array<double, 4>> pts(4);
    for (int i = 0; i < 4; ++i)
      pts[i] = {i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0, i == 3 ? 1.0 : 0.0};
    for (int s = 0; s < k; ++s) {
      std::vector<std::array<double, 4>> next;
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        if (i > 0) {  // vertex point at old point i: (1,6,1)/8
          std::array<double, 4> v{};
          for (int a = 0; a < 4; ++a) v[a] = (pts[i - 1][a] + 6.0 * pts[i][a] + pts[i + 1][a]) / 8.0;
          next.push_back(v);
        }
        std::array<double, 4> e{};  // edge point between i and i+1
        for (int a = 0; a < 4; ++a) e[a] = 0.5 * (pts[i][a] + pts[i + 1][a]);
        next.push_back(e);
      }
      pts = std::move(next);
    }
    for (int f = 0; f < 4; ++f) {
      std::vector<float> val, der;  // 4 weights per row, transposed into planar below
      auto& ref = refine[k][f];
      ref.clear();
      for (int i = 0; i <= n; ++i) {
        const double t = static_cast<double>(i) / n, t2 = t * t, t3 = t2 * t, s = 1.0 - t;
        double w[4] = {s * s * s / 6.0, (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0, (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0,
                       t3 / 6.0};
        double d[4] = {-0.5 * s * s, 1.5 * t2 - 2.0 * t, -1.5 * t2 + t + 0.5, 0.5 * t2};
        push(val, w, f);
        push(der, d, f);
      }
      for (std::size_t i = 0; i < pts.size(); ++i) {
        double w[4] = {pts[i][0], pts[i][1], pts[i][2], pts[i][3]};
        push(ref, w, f);
      }
      const std::size_t row = static_cast<std::size_t>(paddedRow(k));
      auto& pl = planar[k][f];
      pl.assign(8 * row, 0.0f);
      for (int i = 0; i <= n; ++i)
        for (int s = 0; s < 4; ++s) {
          pl[s * row + static_cast<std::size_t>(i)] = val[static_cast<std::size_t>(4 * i + s)];
          pl[(4 + s) * row + static_cast<std::size_t>(i)] = der[static_cast<std::size_t>(4 * i + s)];
        }
      const std::size_t extRow = static_cast<std::size_t>(paddedRefineRow(k));
      auto& pr = planarRefine[k][f];
      pr.assign(4 * extRow, 0.0f);
      for (std::size_t i = 0; i < pts.size(); ++i)
        for (std::size_t s = 0; s < 4; ++s) pr[s * extRow + i] = ref[4 * i + s];
    }
  }
}

void Basis1D::buildSpread(int k) {
  const int m = (1 << k) + 1, all = m * m, row = paddedRow(k);
  for (int f = 0; f < 4; ++f) {
    std::vector<float>& s = spread[k][f];
    s.assign(static_cast<std::size_t>(8 * all), 0.0f);
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        for (int r = 0; r < 4; ++r) {
          s[static_cast<std::size_t>(r * all + j * m + i)] = planar[k][f][static_cast<std::size_t>(r * row + j)];
          s[static_cast<std::size_t>((4 + r) * all + j * m + i)] =
              planar[k][f][static_cast<std::size_t>((4 + r) * row + j)];
        }
  }
}

}  // namespace squashpose::subdiv::detail
