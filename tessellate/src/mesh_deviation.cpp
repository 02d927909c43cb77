#include "coons/tessellate/mesh_deviation.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "coons/kernel/octree.h"
#include "patch_evaluator.h"

namespace coons::tessellate {

using kernel::Vec2;
using kernel::Vec3;

Result<DeviationReport> MeasureDeviation(std::span<const surfaces::BSplineSurface> patches,
                                         const kernel::Mesh& mesh,
                                         std::span<const std::uint32_t> patchIds,
                                         std::span<const std::array<Vec2, 3>> cornerUV, int order) {
  const std::size_t n = mesh.TriangleCount();
  if (patchIds.size() != n || cornerUV.size() != n)
    return MakeError(ErrorCode::kInvalidArgument,
                     "deviation: " + std::to_string(patchIds.size()) + " patch ids and " +
                         std::to_string(cornerUV.size()) + " corner parameter sets for " +
                         std::to_string(n) + " triangles");
  if (order < 1 || order > 64)
    return MakeError(
        ErrorCode::kInvalidArgument,
        "deviation: lattice order must be in [1, 64] (got " + std::to_string(order) + ")");
  if (!mesh.IndicesValid())
    return MakeError(ErrorCode::kInvalidArgument, "deviation: mesh indices out of range");
  std::vector<detail::PatchEvaluator> evals;
  evals.reserve(patches.size());
  for (const auto& p : patches) evals.emplace_back(p);
  // The triangles beside each triangle's edges (a surface sample may drift sideways across an
  // edge, onto the neighbour, without leaving the mesh).
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> byEdge;
  byEdge.reserve(n * 2);
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  };
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k)
      byEdge[key(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3])].push_back(
          static_cast<std::uint32_t>(t));
  std::vector<std::uint32_t> near;
  DeviationReport r;
  for (std::size_t t = 0; t < n; ++t) {
    near.assign(1, static_cast<std::uint32_t>(t));
    for (int k = 0; k < 3; ++k)
      for (std::uint32_t o : byEdge[key(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3])])
        if (o != t) near.push_back(o);
    if (patchIds[t] >= evals.size())
      return MakeError(ErrorCode::kInvalidArgument,
                       "deviation: triangle " + std::to_string(t) + " names patch " +
                           std::to_string(patchIds[t]) + " of " + std::to_string(evals.size()));
    const detail::PatchEvaluator& e = evals[patchIds[t]];
    const auto& uv = cornerUV[t];
    for (int i = 0; i <= order; ++i)
      for (int j = 0; i + j <= order; ++j) {
        const double l1 = double(i) / order, l2 = double(j) / order, l0 = 1.0 - l1 - l2;
        const Vec2 p = l0 * uv[0] + l1 * uv[1] + l2 * uv[2];
        const Vec3 s = e.Point(p.x, p.y);
        double d = INFINITY;
        for (std::uint32_t o : near) {
          const auto& tri = mesh.triangles[o];
          const Vec3 q = kernel::ClosestPointOnTriangle(
              s, mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]);
          d = std::min(d, glm::length(s - q));
        }
        ++r.samples;
        if (d > r.maxDeviation) {
          r.maxDeviation = d;
          r.triangle = t;
          r.uv = p;
        }
      }
  }
  return r;
}

}  // namespace coons::tessellate
