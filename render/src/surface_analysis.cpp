#include "surface_analysis.h"

#include <algorithm>
#include <cmath>

#include "coons/kernel/mesh_curvature.h"

namespace coons::render::detail {

std::vector<float> PreparedMeanCurvature(const PreparedData& s) {
  // The prepared vertices are split at creases; curvature is a property of the surface, so it
  // is measured on the mesh of the input vertices they came from.
  kernel::Mesh mesh;
  std::uint32_t ids = 0;
  for (std::uint32_t id : s.positionId) ids = std::max(ids, id + 1);
  mesh.positions.assign(ids, kernel::Vec3(0.0));
  for (std::size_t v = 0; v < s.positions.size(); ++v)
    mesh.positions[s.positionId[v]] = kernel::Vec3(s.positions[v]);
  mesh.triangles.reserve(s.triangles.size());
  for (const auto& t : s.triangles)
    mesh.triangles.push_back({s.positionId[t[0]], s.positionId[t[1]], s.positionId[t[2]]});
  const std::vector<double> h = kernel::MeanCurvature(mesh);
  std::vector<float> out(s.positions.size());
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = static_cast<float>(h[s.positionId[v]]);
  return out;
}

float CurvatureRange(const std::vector<float>& h, const CurvatureOptions& o) {
  if (o.range > 0.0) return static_cast<float>(o.range);
  std::vector<float> mag(h.size());
  std::transform(h.begin(), h.end(), mag.begin(), [](float x) { return std::abs(x); });
  if (mag.empty()) return 1.0f;
  const std::size_t k = std::min(mag.size() - 1, mag.size() * 95 / 100);
  std::nth_element(mag.begin(), mag.begin() + static_cast<std::ptrdiff_t>(k), mag.end());
  return mag[k] > 0.0f ? mag[k] : 1.0f;
}

}  // namespace coons::render::detail
