#pragma once
// The kernel's triangle mesh: flat arrays, triangles counter-clockwise seen from outside.

#include <array>
#include <cstdint>
#include <vector>

#include "coons/kernel/aabb.h"
#include "coons/kernel/math.h"
#include "coons/kernel/transform.h"

namespace coons::kernel {

using Triangle = std::array<std::uint32_t, 3>;

/// A triangle mesh. `positions` are shared vertices; `triangles` index into them with
/// counter-clockwise winding seen from outside; `sourceIds` has one entry per triangle
/// naming the leaf (primitive, imported mesh) the triangle came from, which carries colour
/// and material through booleans. A Mesh is a plain value; share it as
/// std::shared_ptr<const Mesh> when it must be shared.
struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Triangle> triangles;
  std::vector<std::uint32_t> sourceIds;  ///< Empty, or the same size as `triangles`.

  std::size_t VertexCount() const { return positions.size(); }
  std::size_t TriangleCount() const { return triangles.size(); }
  bool Empty() const { return triangles.empty(); }
  /// Source id of triangle `t` (0 when the mesh carries none).
  std::uint32_t SourceId(std::size_t t) const { return sourceIds.empty() ? 0 : sourceIds[t]; }

  /// Sets every triangle's source id to `id`.
  void SetSourceId(std::uint32_t id) { sourceIds.assign(triangles.size(), id); }
  /// Appends `other`, offsetting its indices. Source ids are kept (0 where absent).
  void Append(const Mesh& other);
  /// Returns a copy with the transform applied; winding is reversed when `xf` reverses
  /// orientation, so triangles stay outward.
  Mesh Transformed(const Transform& xf) const;
  /// Reverses the winding of every triangle.
  void Flip();
  /// Unit normal of triangle `t` (zero vector for a degenerate triangle).
  Vec3 FaceNormal(std::size_t t) const;
  /// True if all indices are in range and `sourceIds` is empty or one per triangle.
  bool IndicesValid() const;
};

}  // namespace coons::kernel
