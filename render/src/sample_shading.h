#pragma once
// Private: the per-frame state of the main pass and the colour of one surface sample.

#include <glm/glm.hpp>
#include <vector>

#include "coons/render/render_options.h"
#include "prepared.h"
#include "raster_core.h"
#include "shading.h"

namespace coons::render::detail {

// Attribute layout of the main pass (floats per vertex).
struct Layout {
  int pos = 0, normal = 3, gouraud = -1, shadowBase = -1, uv = -1, curvature = -1, count = 6;
};

struct Frame {
  const PreparedData* s;
  const RenderOptions* o;
  Layout layout;
  int n = 1;  // Samples per pixel axis.
  glm::vec3 eye, viewDir;
  bool ortho = false;
  std::vector<FastLight> lights;
  std::vector<ShadowMap> shadows;
  TriangleBins* opaque = nullptr;
  TriangleBins* transparent = nullptr;
  // Shading::kCurvature: mean curvature per prepared vertex and the |H| shown at full colour.
  std::vector<float> curvature;
  float curvatureRange = 1.0f;
  // Shading::kZebra: the unit stripe axis.
  glm::vec3 zebraAxis{0.0f, 0.0f, 1.0f};
};

// Linear RGBA of the surface of primitive `id` of `b` at sample-space point (px, py): the
// material's albedo (textured, mipmapped by the sample's uv footprint), lit by the frame's
// lights with their shadows, Gouraud colours interpolated where the frame uses them.
glm::vec4 ShadeSample(const Frame& f, const TriangleBins& b, std::uint32_t id, float px, float py);

}  // namespace coons::render::detail
