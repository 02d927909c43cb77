// Painter's order from the kernel's BSP tree: the scene's triangles split where they
// overlap cyclically, in back-to-front order for the eye.
#include "painter.h"

#include <map>

#include "coons/kernel/bsp_tree.h"

namespace coons::render::detail {

Result<std::shared_ptr<const PreparedData>> PainterData(const PreparedData& s) {
  kernel::Mesh mesh;
  mesh.positions.reserve(s.positions.size());
  for (const glm::vec3& p : s.positions) mesh.positions.emplace_back(p);
  mesh.triangles.reserve(s.triangles.size());
  for (const auto& t : s.triangles) mesh.triangles.push_back({t[0], t[1], t[2]});
  mesh.sourceIds.resize(mesh.triangles.size());
  for (std::uint32_t t = 0; t < mesh.sourceIds.size(); ++t) mesh.sourceIds[t] = t;  // Origin.
  COONS_ASSIGN_OR_RETURN(kernel::BspTree tree, kernel::BspTree::Build(mesh));
  const Camera& cam = s.scene.camera;
  kernel::Vec3 eye = cam.eye;
  if (cam.projection == Projection::kOrthographic) {
    // An orthographic view is the limit of an eye infinitely far back.
    const double far = 1e6 * std::max(1.0, s.bounds.Diagonal() + glm::length(cam.eye));
    eye = cam.center - far * glm::normalize(cam.center - cam.eye);
  }
  const kernel::Mesh soup = tree.BackToFrontMesh(eye);

  auto d = std::make_shared<PreparedData>();
  d->scene = s.scene;
  d->creaseAngleDegrees = s.creaseAngleDegrees;
  d->materials = s.materials;
  d->bounds = s.bounds;
  d->anyTexture = s.anyTexture;
  std::map<std::array<float, 3>, std::uint32_t> ids;
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const std::uint32_t o = soup.sourceIds[t];
    const auto& ot = s.triangles[o];
    const glm::dvec3 a(s.positions[ot[0]]), b(s.positions[ot[1]]), c(s.positions[ot[2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double nn = glm::dot(n, n);
    std::array<std::uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 q = soup.positions[soup.triangles[t][k]];
      // Barycentric coordinates of q in the original triangle (areas against its normal).
      double w1 = nn > 0 ? glm::dot(glm::cross(q - a, c - a), n) / nn : 0.0;
      double w2 = nn > 0 ? glm::dot(glm::cross(b - a, q - a), n) / nn : 0.0;
      const double w0 = 1.0 - w1 - w2;
      const auto v = static_cast<std::uint32_t>(d->positions.size());
      d->positions.push_back(glm::vec3(q));
      glm::vec3 nv =
          glm::vec3(w0 * glm::dvec3(s.normals[ot[0]]) + w1 * glm::dvec3(s.normals[ot[1]]) +
                    w2 * glm::dvec3(s.normals[ot[2]]));
      const float len = glm::length(nv);
      d->normals.push_back(len > 0 ? nv / len : s.faceNormals[o]);
      if (!s.uvs.empty()) {
        d->uvs.push_back(glm::vec2(w0 * glm::dvec2(s.uvs[ot[0]]) + w1 * glm::dvec2(s.uvs[ot[1]]) +
                                   w2 * glm::dvec2(s.uvs[ot[2]])));
      }
      const std::array<float, 3> key = {static_cast<float>(q.x), static_cast<float>(q.y),
                                        static_cast<float>(q.z)};
      d->positionId.push_back(
          ids.emplace(key, static_cast<std::uint32_t>(ids.size())).first->second);
      tri[k] = v;
    }
    d->triangles.push_back(tri);
    d->faceNormals.push_back(s.faceNormals[o]);
    d->triMaterial.push_back(s.triMaterial[o]);
  }
  return std::shared_ptr<const PreparedData>(std::move(d));
}

}  // namespace coons::render::detail
