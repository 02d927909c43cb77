#pragma once
// Private: wireframe and feature-edge overlay (Liang-Barsky clipping, Wu lines).

#include <glm/glm.hpp>
#include <vector>

#include "coons/render/color.h"
#include "coons/render/render_options.h"
#include "prepared.h"

namespace coons::render::detail {

/// Draws the edges `options` asks for over `image`, depth-tested against `pixelDepth` (the
/// nearest reversed depth per pixel, -1 where empty). Sequential, so deterministic.
void DrawLines(const PreparedData& scene, const glm::dmat4& viewProj, const RenderOptions& options,
               const std::vector<float>& pixelDepth, LinearImage& image);

/// Calls plot(x, y, coverage, t) for Wu's anti-aliased line from a to b (pixel units, pixel
/// centres at +0.5); t in [0, 1] is the position along the line.
template <typename Plot>
void WuLine(glm::dvec2 a, glm::dvec2 b, Plot&& plot) {
  a -= 0.5;
  b -= 0.5;
  const bool steep = std::abs(b.y - a.y) > std::abs(b.x - a.x);
  if (steep) {
    std::swap(a.x, a.y);
    std::swap(b.x, b.y);
  }
  bool reversed = false;
  if (a.x > b.x) {
    std::swap(a, b);
    reversed = true;
  }
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double g = dx == 0.0 ? 0.0 : dy / dx;
  const int xs = static_cast<int>(std::lround(a.x)), xe = static_cast<int>(std::lround(b.x));
  for (int x = xs; x <= xe; ++x) {
    const double y = a.y + g * (x - a.x);
    const int iy = static_cast<int>(std::floor(y));
    const double fy = y - iy;
    double t = dx == 0.0 ? 0.0 : std::clamp((x - a.x) / dx, 0.0, 1.0);
    if (reversed) t = 1.0 - t;
    if (steep) {
      plot(iy, x, 1.0 - fy, t);
      plot(iy + 1, x, fy, t);
    } else {
      plot(x, iy, 1.0 - fy, t);
      plot(x, iy + 1, fy, t);
    }
  }
}

}  // namespace coons::render::detail
