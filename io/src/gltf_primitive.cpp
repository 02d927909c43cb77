#include "gltf_primitive.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_map>

namespace coons::io::detail {
namespace {

struct CornerKey {
  std::uint32_t vertex;
  std::array<std::uint32_t, 3> normal;
  bool operator==(const CornerKey&) const = default;
};

struct CornerHash {
  std::size_t operator()(const CornerKey& k) const {
    std::uint64_t h = k.vertex * 0x9E3779B97F4A7C15ull;
    for (std::uint32_t n : k.normal) h = (h ^ n) * 0xBF58476D1CE4E5B9ull;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

std::array<float, 3> ToFloat(const kernel::Vec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

// A unit float normal (re-normalized after rounding to float, so that validators see unit
// length); `fallback` when `n` is zero.
std::array<float, 3> UnitFloat(kernel::Vec3 n, const kernel::Vec3& fallback) {
  double len = glm::length(n);
  if (!(len > 0.0) || !std::isfinite(len)) {
    n = fallback;
    len = glm::length(n);
  }
  return ToFloat(n / len);
}

}  // namespace

GltfPrimitiveData BuildPrimitive(const kernel::Mesh& mesh,
                                 const std::vector<std::uint32_t>& triangles, double creaseDegrees,
                                 const std::vector<kernel::Vec4>& vertexColors) {
  GltfPrimitiveData out;
  const std::size_t n = triangles.size();
  // Twice-area-weighted face normals in glTF's frame.
  std::vector<kernel::Vec3> weighted(n);
  std::vector<kernel::Vec3> unit(n);
  for (std::size_t i = 0; i < n; ++i) {
    const kernel::Triangle& t = mesh.triangles[triangles[i]];
    const kernel::Vec3 a = ToGltfFrame(mesh.positions[t[0]]);
    const kernel::Vec3 b = ToGltfFrame(mesh.positions[t[1]]);
    const kernel::Vec3 c = ToGltfFrame(mesh.positions[t[2]]);
    weighted[i] = glm::cross(b - a, c - a);
    const double len = glm::length(weighted[i]);
    unit[i] = len > 0.0 && std::isfinite(len) ? weighted[i] / len : kernel::Vec3(0.0);
  }
  // Triangles around each vertex (compressed rows over the vertices this primitive uses).
  std::unordered_map<std::uint32_t, std::uint32_t> local;
  std::vector<std::uint32_t> rowStart;
  for (std::uint32_t tri : triangles)
    for (std::uint32_t v : mesh.triangles[tri])
      if (local.emplace(v, static_cast<std::uint32_t>(local.size())).second) rowStart.push_back(0);
  rowStart.push_back(0);
  for (std::uint32_t tri : triangles)
    for (std::uint32_t v : mesh.triangles[tri]) ++rowStart[local[v] + 1];
  for (std::size_t i = 1; i < rowStart.size(); ++i) rowStart[i] += rowStart[i - 1];
  std::vector<std::uint32_t> around(rowStart.back());
  std::vector<std::uint32_t> fill(rowStart.begin(), rowStart.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t v : mesh.triangles[triangles[i]])
      around[fill[local[v]]++] = static_cast<std::uint32_t>(i);

  const bool flat = creaseDegrees <= 0.0;
  const double cosCrease = std::cos(std::min(creaseDegrees, 180.0) * kernel::kPi / 180.0);
  const kernel::Vec3 up{0.0, 1.0, 0.0};
  std::unordered_map<CornerKey, std::uint32_t, CornerHash> vertices;
  out.indices.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t v : mesh.triangles[triangles[i]]) {
      kernel::Vec3 sum = weighted[i];
      if (!flat) {
        const std::uint32_t row = local[v];
        sum = kernel::Vec3(0.0);
        for (std::uint32_t k = rowStart[row]; k < rowStart[row + 1]; ++k) {
          const std::uint32_t f = around[k];
          // A degenerate corner takes the mean of its vertex's faces.
          if (f == i || unit[i] == kernel::Vec3(0.0) ||
              glm::dot(unit[i], unit[f]) >= cosCrease - 1e-12)
            sum += weighted[f];
        }
      }
      const kernel::Vec3 fallback = unit[i] != kernel::Vec3(0.0) ? unit[i] : up;
      const std::array<float, 3> normal = UnitFloat(sum, fallback);
      const CornerKey key{
          v,
          {std::bit_cast<std::uint32_t>(normal[0]), std::bit_cast<std::uint32_t>(normal[1]),
           std::bit_cast<std::uint32_t>(normal[2])}};
      auto [it, inserted] = vertices.emplace(key, static_cast<std::uint32_t>(out.positions.size()));
      if (inserted) {
        out.positions.push_back(ToFloat(ToGltfFrame(mesh.positions[v])));
        out.normals.push_back(normal);
        if (!vertexColors.empty()) {
          const kernel::Vec4& c = vertexColors[v];
          out.colors.push_back({static_cast<float>(std::clamp(c.r, 0.0, 1.0)),
                                static_cast<float>(std::clamp(c.g, 0.0, 1.0)),
                                static_cast<float>(std::clamp(c.b, 0.0, 1.0)),
                                static_cast<float>(std::clamp(c.a, 0.0, 1.0))});
        }
      }
      out.indices.push_back(it->second);
    }
  }
  return out;
}

}  // namespace coons::io::detail
