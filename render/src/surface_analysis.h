#pragma once
// Private: the continuity-check shadings, zebra stripes and the mean-curvature map.

#include <cmath>
#include <glm/glm.hpp>
#include <vector>

#include "coons/render/render_options.h"
#include "prepared.h"

namespace coons::render::detail {

/// Mean curvature at every prepared vertex: computed once per input vertex (split copies of a
/// vertex at creases and material seams share its value) on the world-space mesh.
std::vector<float> PreparedMeanCurvature(const PreparedData& s);

/// CurvatureOptions::range, or the 95th percentile of |H| when it is 0 (1 if all are 0).
float CurvatureRange(const std::vector<float>& h, const CurvatureOptions& o);

/// Linear RGB of the zebra stripe seen at a point with unit normal n (facing the viewer) and
/// unit direction toEye; `axis` is unit.
inline glm::vec3 ZebraColor(const glm::vec3& n, const glm::vec3& toEye, const glm::vec3& axis,
                            int stripes) {
  const glm::vec3 r = 2.0f * glm::dot(n, toEye) * n - toEye;
  const float c = glm::clamp(glm::dot(r, axis) / glm::max(glm::length(r), 1e-30f), -1.0f, 1.0f);
  const int band = static_cast<int>(std::acos(c) * (static_cast<float>(stripes) / 3.14159265f));
  return band % 2 == 0 ? glm::vec3(1.0f) : glm::vec3(0.0f);
}

/// Linear RGB of mean curvature h on the blue-white-red map of CurvatureOptions.
inline glm::vec3 CurvatureColor(float h, float range) {
  const float x = glm::clamp(h / range, -1.0f, 1.0f);
  const glm::vec3 white(1.0f), blue(0.1f, 0.2f, 0.9f), red(0.9f, 0.1f, 0.1f);
  return x < 0.0f ? glm::mix(white, blue, -x) : glm::mix(white, red, x);
}

}  // namespace coons::render::detail
