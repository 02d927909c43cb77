#include "coons/render/scene.h"

#include <cmath>
#include <string>

#include "coons/kernel/format.h"

namespace coons::render {
namespace {

bool Finite(const kernel::Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
Error Bad(const std::string& what, const std::string& m) {
  return MakeError(ErrorCode::kInvalidArgument, what + ": " + m);
}

}  // namespace

kernel::AABB Scene::Bounds() const {
  kernel::AABB box;
  for (const SceneObject& o : objects) {
    if (!o.mesh) continue;
    for (const kernel::Vec3& p : o.mesh->positions) box.Extend(o.transform.ApplyPoint(p));
  }
  return box;
}

std::vector<Light> DefaultLights() {
  Light key = DirectionalLight(glm::normalize(kernel::Vec3(1.0, 2.0, -3.0)), {1.0, 1.0, 1.0}, 0.85);
  key.castsShadows = true;
  Light fill =
      DirectionalLight(glm::normalize(kernel::Vec3(-2.0, -1.0, -0.5)), {0.85, 0.9, 1.0}, 0.3);
  fill.castsShadows = false;
  return {key, fill};
}

Status ValidateLight(const Light& l) {
  const std::string w = "light";
  if (!Finite(l.color) || l.color.x < 0 || l.color.y < 0 || l.color.z < 0) {
    return Bad(w, "color must be finite and >= 0");
  }
  if (!std::isfinite(l.intensity) || l.intensity < 0) {
    return Bad(w, "intensity (" + kernel::FormatNumber(l.intensity) + ") must be finite and >= 0");
  }
  if (l.type != LightType::kPoint && (!Finite(l.direction) || glm::length(l.direction) == 0.0)) {
    return Bad(w, "direction must be finite and non-zero");
  }
  if (l.type != LightType::kDirectional && !Finite(l.position)) {
    return Bad(w, "position must be finite");
  }
  if (l.type == LightType::kSpot &&
      !(l.spotInnerDegrees > 0 && l.spotInnerDegrees <= l.spotOuterDegrees &&
        l.spotOuterDegrees < 90)) {
    return Bad(w, "spot angles (inner " + kernel::FormatNumber(l.spotInnerDegrees) + ", outer " +
                      kernel::FormatNumber(l.spotOuterDegrees) +
                      ") must satisfy 0 < inner <= outer < 90");
  }
  const kernel::Vec3& a = l.attenuation;
  if (!Finite(a) || a.x < 0 || a.y < 0 || a.z < 0 || (a.x == 0 && a.y == 0 && a.z == 0)) {
    return Bad(w, "attenuation (c, l, q) must be >= 0 and not all zero");
  }
  return {};
}

Status ValidateMaterial(const Material& m) {
  const std::string w = "material";
  for (const auto* c : {&m.baseColor, &m.specularColor, &m.emissive}) {
    if (!Finite(*c) || c->x < 0 || c->y < 0 || c->z < 0) {
      return Bad(w, "colours must be finite and >= 0");
    }
  }
  for (double v : {m.ambient, m.diffuse, m.specular, m.bumpScale}) {
    if (!std::isfinite(v) || v < 0)
      return Bad(w, "coefficient (" + kernel::FormatNumber(v) + ") must be >= 0");
  }
  if (!(m.shininess >= 1.0) || !std::isfinite(m.shininess)) {
    return Bad(w, "shininess (" + kernel::FormatNumber(m.shininess) + ") must be >= 1");
  }
  if (!(m.opacity >= 0.0 && m.opacity <= 1.0)) {
    return Bad(w, "opacity (" + kernel::FormatNumber(m.opacity) + ") must be in [0, 1]");
  }
  return {};
}

}  // namespace coons::render
