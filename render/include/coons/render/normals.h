#pragma once
// Vertex normals with a crease angle: a hard edge keeps two normals.

#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"

namespace coons::render {

/// A mesh whose vertices carry normals; vertices on creases are split.
struct NormalMesh {
  std::vector<kernel::Vec3> positions;
  std::vector<kernel::Vec3> normals;        ///< Unit length (zero for isolated degeneracy).
  std::vector<kernel::Triangle> triangles;  ///< Same order as the input triangles.
  std::vector<std::uint32_t> sourceVertex;  ///< Input vertex of each output vertex.
};

/// For each triangle corner, averages (weighted by corner angle) the face normals of the
/// triangles around that vertex whose normal is within `creaseAngleDegrees` of the corner's
/// own face normal; corners with equal results share a vertex. Degenerate triangles add
/// nothing. Precondition: mesh.IndicesValid().
NormalMesh ComputeCreaseNormals(const kernel::Mesh& mesh, double creaseAngleDegrees);

}  // namespace coons::render
