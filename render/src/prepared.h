#pragma once
// Private: the prepared form of a scene (world-space float vertices, crease normals,
// per-triangle materials).

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "coons/render/scene.h"

namespace coons::render::detail {

struct PreparedData {
  Scene scene;
  double creaseAngleDegrees = 30.0;
  std::vector<glm::vec3> positions;       ///< World space, split at creases and material seams.
  std::vector<glm::vec3> normals;         ///< World space, unit.
  std::vector<glm::vec2> uvs;             ///< Empty unless some material has a texture.
  std::vector<std::uint32_t> positionId;  ///< Same id for split copies of one input vertex.
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<glm::vec3> faceNormals;  ///< World space, unit (zero if degenerate).
  std::vector<std::uint32_t> triMaterial;
  std::vector<Material> materials;
  kernel::AABB bounds;
  bool anyTexture = false;
};

}  // namespace coons::render::detail
