#pragma once
// The parts glTF and 3MF export share: a mesh's triangles grouped by object and material,
// with names every consumer keeps unchanged.

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "coons/io/gltf.h"
#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"

namespace coons::io::detail {

/// Blinn-Phong exponent used for colours without a scene material (SceneMaterial's default).
inline constexpr double kDefaultShininess = 32.0;

struct PartMaterial {
  std::string name;    ///< portable and unique among the materials
  kernel::Vec4 srgba;  ///< display colour, sRGB with alpha
  double shininess = kDefaultShininess;
  std::optional<kernel::Vec3> specular;  ///< a scene material's specular colour (sRGB)
};

struct PartObject {
  std::string name;  ///< portable and unique among the objects
  /// For each material (index into SceneParts::materials), this object's triangles (indices
  /// into the mesh) in mesh order; materials the object does not use are empty.
  std::vector<std::vector<std::uint32_t>> trianglesByMaterial;
};

struct SceneParts {
  std::vector<PartMaterial> materials;  ///< only those some triangle uses, first use first
  std::vector<PartObject> objects;      ///< only those with triangles, in the scene's order
  bool anyColor = false;                ///< some material comes from the scene (not default)
};

/// Groups `mesh`'s triangles (indices valid) by object and material as `scene` says.
SceneParts SplitScene(const kernel::Mesh& mesh, const SceneExport& scene);

/// `name` made unique in `used` by appending _2, _3, ... (within 63 bytes); the result is
/// added to `used`.
std::string UniqueName(const std::string& name, std::set<std::string>& used);

/// Roughness of the glTF metallic-roughness model matching a Blinn-Phong exponent: the
/// Beckmann slope alpha = sqrt(2 / (n + 2)) and glTF's alpha = roughness^2.
double RoughnessFromShininess(double shininess);

}  // namespace coons::io::detail
