#include "coons/tessellate/heightmap.h"

#include <cmath>
#include <string>

namespace coons::tessellate {

Result<kernel::Mesh> HeightmapMesh(const HeightGrid& g, bool center) {
  if (g.values.size() != g.rows * g.columns)
    return MakeError(ErrorCode::kInvalidArgument,
                     "height grid has " + std::to_string(g.values.size()) + " values for " +
                         std::to_string(g.rows) + " x " + std::to_string(g.columns));
  for (double v : g.values)
    if (!std::isfinite(v))
      return MakeError(ErrorCode::kInvalidArgument, "height grid value is not finite");
  if (!std::isfinite(g.base))
    return MakeError(ErrorCode::kInvalidArgument, "height grid base is not finite");
  kernel::Mesh m;
  if (g.rows < 2 || g.columns < 2) return m;
  const std::size_t rows = g.rows, cols = g.columns;
  const double ox = center ? -(static_cast<double>(cols) - 1) / 2.0 : 0.0;
  const double oy = center ? -(static_cast<double>(rows) - 1) / 2.0 : 0.0;
  using Index = std::uint32_t;
  auto top = [&](std::size_t i, std::size_t j) { return static_cast<Index>(i * cols + j); };
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j)
      m.positions.emplace_back(ox + static_cast<double>(j), oy + static_cast<double>(i),
                               g.At(i, j));
  for (std::size_t i = 1; i < rows; ++i)
    for (std::size_t j = 1; j < cols; ++j) {
      const double vx = (g.At(i - 1, j - 1) + g.At(i - 1, j) + g.At(i, j - 1) + g.At(i, j)) / 4;
      const auto c = static_cast<Index>(m.positions.size());
      m.positions.emplace_back(ox + static_cast<double>(j) - 0.5, oy + static_cast<double>(i) - 0.5,
                               vx);
      const Index v1 = top(i - 1, j - 1), v2 = top(i - 1, j), v3 = top(i, j - 1), v4 = top(i, j);
      m.triangles.push_back({v1, v2, c});
      m.triangles.push_back({v2, v4, c});
      m.triangles.push_back({v4, v3, c});
      m.triangles.push_back({v3, v1, c});
    }
  // The border counter-clockwise from above: along y = 0, up x = max, back along y = max,
  // down x = 0; each with its vertex at the base.
  std::vector<std::pair<std::size_t, std::size_t>> ring;
  for (std::size_t j = 0; j + 1 < cols; ++j) ring.emplace_back(0, j);
  for (std::size_t i = 0; i + 1 < rows; ++i) ring.emplace_back(i, cols - 1);
  for (std::size_t j = cols - 1; j > 0; --j) ring.emplace_back(rows - 1, j);
  for (std::size_t i = rows - 1; i > 0; --i) ring.emplace_back(i, 0);
  const auto firstBase = static_cast<Index>(m.positions.size());
  for (const auto& [i, j] : ring)
    m.positions.emplace_back(ox + static_cast<double>(j), oy + static_cast<double>(i), g.base);
  const auto n = static_cast<Index>(ring.size());
  for (Index k = 0; k < n; ++k) {
    const Index k1 = (k + 1) % n;
    const Index t0 = top(ring[k].first, ring[k].second), t1 = top(ring[k1].first, ring[k1].second);
    const Index b0 = firstBase + k, b1 = firstBase + k1;
    // wall quad b0 b1 t1 t0, outward for a counter-clockwise ring
    m.triangles.push_back({b0, b1, t1});
    m.triangles.push_back({b0, t1, t0});
  }
  const auto mid = static_cast<Index>(m.positions.size());
  m.positions.emplace_back(ox + (static_cast<double>(cols) - 1) / 2.0,
                           oy + (static_cast<double>(rows) - 1) / 2.0, g.base);
  for (Index k = 0; k < n; ++k)
    m.triangles.push_back({mid, firstBase + (k + 1) % n, firstBase + k});
  return m;
}

}  // namespace coons::tessellate
