#pragma once
// Triangle coverage with fixed-point edge functions and the top-left fill rule.
//
// Coordinates are in "sample units" (one unit per sample, y down) snapped to 1/256 (8
// sub-pixel bits). Sample (sx, sy) sits at (sx + 0.5, sy + 0.5). Edge functions are exact
// 64-bit integers, so two triangles sharing an edge never both cover a sample on it, and
// together leave no gap (the top-left rule decides ties).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "coons/kernel/math.h"

namespace coons::render {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelOne = std::int64_t{1} << kSubpixelBits;

/// Snaps a sample-space coordinate to fixed point (round to nearest, halves away from zero).
/// Precondition: |v| * 256 < 2^31.
inline std::int32_t SnapToFixed(double v) {
  const double s = v * static_cast<double>(kSubpixelOne);
  return static_cast<std::int32_t>(s >= 0.0 ? s + 0.5 : s - 0.5);
}

/// E(P) = a * Px + b * Py + c for one edge, in fixed point; a sample is inside when E >= 0
/// (the top-left bias is folded into c).
struct EdgeFunction {
  std::int64_t a = 0, b = 0, c = 0;
  std::int64_t At(std::int64_t px, std::int64_t py) const { return a * px + b * py + c; }
};

/// A triangle ready for coverage tests: oriented so that the inside is E >= 0 for all edges.
struct TriangleEdges {
  std::array<std::int32_t, 3> x{}, y{};  ///< Snapped vertices after orientation.
  std::array<EdgeFunction, 3> edges;     ///< edges[i] is opposite vertex i.
  std::int64_t area2 = 0;                ///< Twice the area in fixed point squared (> 0).
  bool swapped = false;  ///< Vertices 1 and 2 were swapped (input was clockwise on screen).
  int minX = 0, minY = 0, maxX = -1, maxY = -1;  ///< Inclusive sample bounds (maybe empty).
};

/// True when edge a->b of a triangle whose inside is E >= 0 is a top or a left edge (y down):
/// a horizontal edge with the inside below it, or an edge with the inside to its right.
inline bool IsTopLeft(std::int32_t ax, std::int32_t ay, std::int32_t bx, std::int32_t by) {
  const std::int64_t dx = std::int64_t{bx} - ax, dy = std::int64_t{by} - ay;
  return (dy == 0 && dx > 0) || dy < 0;
}

/// The edge functions of an oriented snapped triangle (inside = all E >= 0); edges[i] is
/// opposite vertex i, with the top-left bias folded into c.
inline std::array<EdgeFunction, 3> EdgeFunctions(const std::array<std::int32_t, 3>& x,
                                                 const std::array<std::int32_t, 3>& y) {
  std::array<EdgeFunction, 3> edges;
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    EdgeFunction& e = edges[i];
    e.a = std::int64_t{y[a]} - y[b];
    e.b = std::int64_t{x[b]} - x[a];
    e.c = -e.a * x[a] - e.b * y[a] - (IsTopLeft(x[a], y[a], x[b], y[b]) ? 0 : 1);
  }
  return edges;
}

/// Floor division for the sample bounds.
inline std::int64_t FloorDiv(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

/// Builds the edge functions of a snapped triangle and clips its sample bounds to
/// [0, width) x [0, height). Returns false for a zero-area triangle. A clockwise (on screen,
/// y down) input is reoriented and `swapped` set.
inline bool SetupTriangleEdges(std::array<std::int32_t, 3> x, std::array<std::int32_t, 3> y,
                               int width, int height, TriangleEdges& out) {
  std::int64_t area2 = (std::int64_t{x[1]} - x[0]) * (std::int64_t{y[2]} - y[0]) -
                       (std::int64_t{y[1]} - y[0]) * (std::int64_t{x[2]} - x[0]);
  if (area2 == 0) return false;
  out.swapped = area2 < 0;
  if (out.swapped) {
    std::swap(x[1], x[2]);
    std::swap(y[1], y[2]);
    area2 = -area2;
  }
  out.x = x;
  out.y = y;
  out.area2 = area2;
  out.edges = EdgeFunctions(x, y);
  const std::int64_t half = kSubpixelOne / 2;
  const std::int64_t lox = std::min({x[0], x[1], x[2]});
  const std::int64_t hix = std::max({x[0], x[1], x[2]});
  const std::int64_t loy = std::min({y[0], y[1], y[2]});
  const std::int64_t hiy = std::max({y[0], y[1], y[2]});
  out.minX = static_cast<int>(std::max<std::int64_t>(0, -FloorDiv(half - lox, kSubpixelOne)));
  out.minY = static_cast<int>(std::max<std::int64_t>(0, -FloorDiv(half - loy, kSubpixelOne)));
  out.maxX =
      static_cast<int>(std::min<std::int64_t>(width - 1, FloorDiv(hix - half, kSubpixelOne)));
  out.maxY =
      static_cast<int>(std::min<std::int64_t>(height - 1, FloorDiv(hiy - half, kSubpixelOne)));
  return true;
}

/// Fixed-point position of sample index s (its centre).
inline std::int64_t SampleCenterFixed(int s) {
  return std::int64_t{s} * kSubpixelOne + kSubpixelOne / 2;
}

/// Calls fn(sx, sy) for every sample of [0, width) x [0, height) that the triangle with
/// sample-space vertices `v` covers under the top-left rule (either winding).
template <typename Fn>
void ForEachCoveredSample(const std::array<kernel::Vec2, 3>& v, int width, int height, Fn&& fn) {
  TriangleEdges t;
  if (!SetupTriangleEdges({SnapToFixed(v[0].x), SnapToFixed(v[1].x), SnapToFixed(v[2].x)},
                          {SnapToFixed(v[0].y), SnapToFixed(v[1].y), SnapToFixed(v[2].y)}, width,
                          height, t)) {
    return;
  }
  for (int sy = t.minY; sy <= t.maxY; ++sy) {
    const std::int64_t py = SampleCenterFixed(sy);
    for (int sx = t.minX; sx <= t.maxX; ++sx) {
      const std::int64_t px = SampleCenterFixed(sx);
      if ((t.edges[0].At(px, py) | t.edges[1].At(px, py) | t.edges[2].At(px, py)) >= 0) fn(sx, sy);
    }
  }
}

}  // namespace coons::render
