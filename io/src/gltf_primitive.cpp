#include "gltf_primitive.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace coons::io::detail {
namespace {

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
  // Triangles around each vertex (compressed rows over the vertices this primitive uses),
  // indexed through a table over the mesh's vertices: the hash maps this replaced took most
  // of the time.
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> local(mesh.positions.size(), kNone);
  std::uint32_t localCount = 0;
  for (std::uint32_t tri : triangles)
    for (std::uint32_t v : mesh.triangles[tri])
      if (local[v] == kNone) local[v] = localCount++;
  std::vector<std::uint32_t> rowStart(localCount + 1, 0);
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
  // The output vertices of each local vertex, as a chain: first[local], then next[output].
  std::vector<std::uint32_t> first(localCount, kNone);
  std::vector<std::uint32_t> next;
  out.indices.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t v : mesh.triangles[triangles[i]]) {
      const std::uint32_t row = local[v];
      kernel::Vec3 sum = weighted[i];
      if (!flat) {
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
      // Corners share a vertex when their normals are equal bit for bit.
      std::uint32_t o = first[row];
      while (o != kNone && std::memcmp(out.normals[o].data(), normal.data(), sizeof normal) != 0)
        o = next[o];
      if (o == kNone) {
        o = static_cast<std::uint32_t>(out.positions.size());
        next.push_back(first[row]);
        first[row] = o;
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
      out.indices.push_back(o);
    }
  }
  return out;
}

}  // namespace coons::io::detail
