#pragma once
// Benchmark scenes shared by the Coons and the llvmpipe sides: the meshes, the view and the
// lighting, so that both render exactly the same thing.

#include <string>
#include <vector>

#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"
#include "coons/render/camera.h"
#include "coons/render/normals.h"

namespace coons::bench {

struct BenchCase {
  std::string name;
  kernel::Mesh mesh;
  render::Camera camera;
  bool ortho2d = false;  // Triangle-size sweep: drawn in order, no culling.
};

/// UV sphere with `slices` x `stacks` (2 * slices * (stacks - 1) triangles).
kernel::Mesh UvSphere(const kernel::Vec3& c, double r, int slices, int stacks);
/// 8 x 8 spheres of ~31 k triangles each (about 2 M).
kernel::Mesh SphereGrid();
/// The Utah teapot (32 bicubic patches in BPT format), each patch on an n x n grid, welded.
Result<kernel::Mesh> Teapot(const std::string& bptPath, int n);
/// Screen-filling layers of right triangles of `areaPx` pixels each at width x height, drawn
/// back to front (every layer passes the depth test).
kernel::Mesh SizeSweep(double areaPx, int width, int height, int layers);

/// Framing camera for a mesh (the same for both renderers).
render::Camera FrameMesh(const kernel::Mesh& mesh, double aspect);

/// The material and light of every case (Blinn-Phong, one directional light + ambient).
struct Look {
  kernel::Vec3 albedo{0.75, 0.3, 0.15};
  kernel::Vec3 ambient{0.12, 0.12, 0.12};
  double specular = 0.4;
  double shininess = 32.0;
  kernel::Vec3 lightDir{0.4, 0.6, -0.7};  // Travel direction.
  double creaseDegrees = 60.0;
};

}  // namespace coons::bench
