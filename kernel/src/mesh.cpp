#include "coons/kernel/mesh.h"

#include <algorithm>

namespace coons::kernel {

void Mesh::Append(const Mesh& other) {
  const auto offset = static_cast<std::uint32_t>(positions.size());
  const bool keepIds = !sourceIds.empty() || !other.sourceIds.empty();
  if (keepIds && sourceIds.empty()) sourceIds.assign(triangles.size(), 0);
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (std::size_t t = 0; t < other.triangles.size(); ++t) {
    const Triangle& tri = other.triangles[t];
    triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
    if (keepIds) sourceIds.push_back(other.SourceId(t));
  }
}

Mesh Mesh::Transformed(const Transform& xf) const {
  Mesh out = *this;
  for (Vec3& p : out.positions) p = xf.ApplyPoint(p);
  if (xf.ReversesOrientation()) out.Flip();
  return out;
}

void Mesh::Flip() {
  for (Triangle& t : triangles) std::swap(t[1], t[2]);
}

Vec3 Mesh::FaceNormal(std::size_t t) const {
  const Triangle& tri = triangles[t];
  Vec3 n = glm::cross(positions[tri[1]] - positions[tri[0]], positions[tri[2]] - positions[tri[0]]);
  double len = glm::length(n);
  return len > 0.0 ? n / len : Vec3(0.0);
}

bool Mesh::IndicesValid() const {
  if (!sourceIds.empty() && sourceIds.size() != triangles.size()) return false;
  const std::size_t n = positions.size();
  return std::all_of(triangles.begin(), triangles.end(),
                     [n](const Triangle& t) { return t[0] < n && t[1] < n && t[2] < n; });
}

}  // namespace coons::kernel
