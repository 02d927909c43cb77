#pragma once
// A scene: meshes with per-source-id materials, lights, ambient light and a camera.

#include <memory>
#include <optional>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"
#include "coons/kernel/transform.h"
#include "coons/render/camera.h"
#include "coons/render/light.h"
#include "coons/render/material.h"

namespace coons::render {

/// One mesh placed in the scene. Triangle t gets `sourceMaterials[mesh.SourceId(t)]` when
/// that entry exists and is set, else `material`.
struct SceneObject {
  std::shared_ptr<const kernel::Mesh> mesh;
  kernel::Transform transform;
  Material material;
  std::vector<std::optional<Material>> sourceMaterials;
  /// Optional per-vertex texture coordinates (one per mesh position) for UvSurface::kMesh.
  std::vector<kernel::Vec2> uvs;
};

/// Everything the renderer draws.
struct Scene {
  std::vector<SceneObject> objects;
  std::vector<Light> lights;
  /// Linear RGB ambient light, multiplied by each material's ambient * baseColor.
  kernel::Vec3 ambientLight{0.1, 0.1, 0.1};
  Camera camera;

  /// Bounding box of every object's transformed mesh.
  kernel::AABB Bounds() const;
};

/// The default lighting of the `coons` tool: a key light from the upper left front, a
/// weaker fill light, and ambient (two directional lights, the key one casting shadows).
std::vector<Light> DefaultLights();

}  // namespace coons::render
