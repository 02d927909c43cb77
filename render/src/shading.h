#pragma once
// Private: Blinn-Phong lighting and shadow z-buffers.

#include <glm/glm.hpp>
#include <vector>

#include "coons/render/light.h"
#include "coons/render/material.h"
#include "coons/render/render_options.h"
#include "prepared.h"

namespace coons::render::detail {

/// A light in the form the shading loops use.
struct FastLight {
  LightType type;
  glm::vec3 radiance;  // color * intensity
  glm::vec3 toLight;   // Directional: unit vector toward the light.
  glm::vec3 position;
  glm::vec3 axis;  // Spot: unit travel direction.
  float cosInner, cosOuter;
  glm::vec3 attenuation;
  int shadowIndex = -1;  // Index into the shadow maps, or -1.
};

/// One depth view of a shadow map (a point light has six).
struct ShadowView {
  glm::mat4 viewProj;
  int size = 0;
  std::vector<float> depth;  // Reversed depth, biased; -1 where nothing was drawn.
};

struct ShadowMap {
  std::vector<ShadowView> views;  // 1, or 6 for a point light (+X, -X, +Y, -Y, +Z, -Z).
  glm::vec3 position;
  bool cube = false;
};

std::vector<FastLight> MakeFastLights(const std::vector<Light>& lights, bool shadows);

/// Renders the shadow maps of the lights that cast shadows (FastLight::shadowIndex order).
std::vector<ShadowMap> BuildShadowMaps(const PreparedData& scene, const std::vector<Light>& lights,
                                       const std::vector<FastLight>& fast,
                                       const RenderOptions& options);

/// Fraction of light reaching world point p, in [0, 1], with PCF over (2r+1)^2 taps.
float ShadowVisibility(const ShadowMap& map, const glm::vec3& p, int pcfRadius);

/// Direction to the light (unit) and the radiance arriving at p (zero outside a spot cone).
void LightAt(const FastLight& l, const glm::vec3& p, glm::vec3& toLight, glm::vec3& radiance);

/// Blinn-Phong reflection of one light: diffuse + specular (no ambient).
inline glm::vec3 Reflect(const Material& m, const glm::vec3& albedo, const glm::vec3& n,
                         const glm::vec3& toEye, const glm::vec3& toLight,
                         const glm::vec3& radiance) {
  const float ndl = glm::dot(n, toLight);
  if (ndl <= 0.0f) return glm::vec3(0.0f);
  glm::vec3 c = static_cast<float>(m.diffuse) * ndl * albedo;
  if (m.specular > 0.0) {
    const glm::vec3 h = glm::normalize(toLight + toEye);
    const float ndh = std::max(glm::dot(n, h), 0.0f);
    c += static_cast<float>(m.specular) * glm::vec3(m.specularColor) *
         std::pow(ndh, static_cast<float>(m.shininess));
  }
  return c * radiance;
}

}  // namespace coons::render::detail
