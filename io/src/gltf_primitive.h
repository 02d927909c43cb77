#pragma once
// One glTF primitive's vertex data: triangles of a mesh with normals split at a crease
// angle, in glTF's Y-up frame and float32.

#include <array>
#include <cstdint>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"

namespace coons::io::detail {

struct GltfPrimitiveData {
  std::vector<std::array<float, 3>> positions;
  std::vector<std::array<float, 3>> normals;  ///< unit length
  std::vector<std::array<float, 4>> colors;   ///< empty unless vertex colours were given
  std::vector<std::uint32_t> indices;         ///< three per triangle
};

/// Coons (x, y, z) -> glTF (x, z, -y), exact.
inline kernel::Vec3 ToGltfFrame(const kernel::Vec3& p) { return {p.x, p.z, -p.y}; }
/// glTF (x, y, z) -> Coons (x, -z, y), exact.
inline kernel::Vec3 FromGltfFrame(const kernel::Vec3& p) { return {p.x, -p.z, p.y}; }

/// Builds the vertices of `triangles` (indices into `mesh`): a corner's normal is the
/// area-weighted mean of the normals of the triangles around its vertex (among `triangles`)
/// that are within `creaseDegrees` of its own triangle; corners with equal position and normal
/// share a vertex. `vertexColors` is empty or one per mesh position.
GltfPrimitiveData BuildPrimitive(const kernel::Mesh& mesh,
                                 const std::vector<std::uint32_t>& triangles, double creaseDegrees,
                                 const std::vector<kernel::Vec4>& vertexColors);

}  // namespace coons::io::detail
