#include "shading.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "coons/render/camera.h"
#include "raster_core.h"

namespace coons::render::detail {

std::vector<FastLight> MakeFastLights(const std::vector<Light>& lights, bool shadows) {
  std::vector<FastLight> out;
  int shadowCount = 0;
  for (const Light& l : lights) {
    FastLight f;
    f.type = l.type;
    f.radiance = glm::vec3(l.color * l.intensity);
    f.toLight =
        l.type == LightType::kPoint ? glm::vec3(0.0f) : glm::vec3(-glm::normalize(l.direction));
    f.axis = -f.toLight;
    f.position = glm::vec3(l.position);
    f.cosInner = static_cast<float>(std::cos(l.spotInnerDegrees * kernel::kPi / 180.0));
    f.cosOuter = static_cast<float>(std::cos(l.spotOuterDegrees * kernel::kPi / 180.0));
    f.attenuation = glm::vec3(l.attenuation);
    f.shadowIndex = (shadows && l.castsShadows) ? shadowCount++ : -1;
    out.push_back(f);
  }
  return out;
}

void LightAt(const FastLight& l, const glm::vec3& p, glm::vec3& toLight, glm::vec3& radiance) {
  if (l.type == LightType::kDirectional) {
    toLight = l.toLight;
    radiance = l.radiance;
    return;
  }
  glm::vec3 d = l.position - p;
  const float dist = glm::length(d);
  toLight = dist > 0.0f ? d / dist : glm::vec3(0.0f, 0.0f, 1.0f);
  float k = 1.0f / (l.attenuation.x + l.attenuation.y * dist + l.attenuation.z * dist * dist);
  if (l.type == LightType::kSpot) {
    const float c = glm::dot(-toLight, l.axis);
    if (c <= l.cosOuter) {
      k = 0.0f;
    } else if (c < l.cosInner) {
      const float t = (c - l.cosOuter) / (l.cosInner - l.cosOuter);
      k *= t * t * (3.0f - 2.0f * t);
    }
  }
  radiance = l.radiance * k;
}

namespace {

// Renders one depth view of the scene into `view` with `camera`.
void RenderDepthView(const PreparedData& s, const Camera& camera, const RenderOptions& o,
                     ShadowView& view) {
  const glm::dmat4 vp = ProjectionMatrix(camera, 1.0) * ViewMatrix(camera);
  view.viewProj = glm::mat4(vp);
  view.size = o.shadowMapSize;
  std::vector<glm::vec4> clip(s.positions.size());
  tbb::parallel_for(std::size_t{0}, clip.size(), std::size_t{4096}, [&](std::size_t b) {
    const std::size_t e = std::min(clip.size(), b + 4096);
    for (std::size_t i = b; i < e; ++i)
      clip[i] = glm::vec4(vp * glm::dvec4(glm::dvec3(s.positions[i]), 1.0));
  });
  std::vector<std::uint32_t> order;
  order.reserve(s.triangles.size());
  for (std::uint32_t t = 0; t < s.triangles.size(); ++t) {
    if (s.materials[s.triMaterial[t]].opacity >= 1.0) order.push_back(t);
  }
  BinParams p;
  p.width = p.height = o.shadowMapSize;
  p.tileSize = 64;
  p.slopeBias = static_cast<float>(o.shadowSlopeBias);
  p.constantBias = static_cast<float>(o.shadowConstantBias);
  VertexStream vs{clip.size(), clip.data(), nullptr, 0};
  TriangleBins bins;
  BuildBins(vs, s.triangles, order, {}, CullMode::kNone, p, bins);
  view.depth.assign(static_cast<std::size_t>(p.width) * p.height, -1.0f);
  tbb::parallel_for(0, bins.tilesX * bins.tilesY, [&](int t) {
    int x0, y0, x1, y1;
    bins.TileRect(t, x0, y0, x1, y1);
    const int w = x1 - x0;
    std::vector<float> local(static_cast<std::size_t>(w) * (y1 - y0), -1.0f);
    ForEachFragment(bins, t, x0, y0, x1, y1, [&](int idx, int, int, float d, std::uint32_t) {
      if (d > local[idx]) local[idx] = d;
    });
    for (int y = y0; y < y1; ++y)
      std::copy_n(&local[static_cast<std::size_t>(y - y0) * w], w,
                  &view.depth[static_cast<std::size_t>(y) * p.width + x0]);
  });
}

Camera LightCamera(const kernel::Vec3& eye, const kernel::Vec3& dir, double fov, double nearP,
                   double farP) {
  Camera c;
  c.projection = Projection::kPerspective;
  c.eye = eye;
  c.center = eye + dir;
  c.up = std::abs(dir.z) > 0.9 ? kernel::Vec3(0, 1, 0) : kernel::Vec3(0, 0, 1);
  c.fovYDegrees = fov;
  c.nearPlane = nearP;
  c.farPlane = farP;
  return c;
}

}  // namespace

std::vector<ShadowMap> BuildShadowMaps(const PreparedData& s, const std::vector<Light>& lights,
                                       const std::vector<FastLight>& fast, const RenderOptions& o) {
  std::vector<ShadowMap> maps;
  const kernel::Vec3 center = s.bounds.Center();
  const double r = std::max(0.5 * s.bounds.Diagonal(), 1e-6);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    if (fast[i].shadowIndex < 0) continue;
    const Light& l = lights[i];
    ShadowMap m;
    m.position = glm::vec3(l.position);
    if (l.type == LightType::kDirectional) {
      Camera c;
      c.projection = Projection::kOrthographic;
      const kernel::Vec3 dir = glm::normalize(l.direction);
      c.eye = center - dir * (2.0 * r);
      c.center = center;
      c.up = std::abs(dir.z) > 0.9 ? kernel::Vec3(0, 1, 0) : kernel::Vec3(0, 0, 1);
      c.orthoHeight = 2.0 * r * 1.02;
      c.nearPlane = 0.98 * r;
      c.farPlane = 3.02 * r;
      m.views.resize(1);
      RenderDepthView(s, c, o, m.views[0]);
    } else {
      const double dc = glm::length(l.position - center);
      const double nearP = std::max({dc - r, 1e-3 * r, 1e-6});
      const double farP = dc + r * 1.01 + nearP;
      if (l.type == LightType::kSpot) {
        m.views.resize(1);
        const double fov = std::min(170.0, 2.0 * l.spotOuterDegrees + 2.0);
        RenderDepthView(s, LightCamera(l.position, glm::normalize(l.direction), fov, nearP, farP),
                        o, m.views[0]);
      } else {
        m.cube = true;
        m.views.resize(6);
        const kernel::Vec3 axes[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                      {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
        for (int f = 0; f < 6; ++f) {
          RenderDepthView(s, LightCamera(l.position, axes[f], 90.0, nearP, farP), o, m.views[f]);
        }
      }
    }
    maps.push_back(std::move(m));
  }
  return maps;
}

float ShadowVisibility(const ShadowMap& map, const glm::vec3& p, int pcf) {
  int face = 0;
  if (map.cube) {
    const glm::vec3 d = p - map.position;
    const glm::vec3 a = glm::abs(d);
    if (a.x >= a.y && a.x >= a.z)
      face = d.x >= 0 ? 0 : 1;
    else if (a.y >= a.z)
      face = d.y >= 0 ? 2 : 3;
    else
      face = d.z >= 0 ? 4 : 5;
  }
  const ShadowView& v = map.views[face];
  const glm::vec4 c = v.viewProj * glm::vec4(p, 1.0f);
  if (c.w <= 0.0f) return 1.0f;
  const float x = c.x / c.w, y = c.y / c.w, d = c.z / c.w;
  if (x < -1.0f || x > 1.0f || y < -1.0f || y > 1.0f || d > 1.0f) return 1.0f;
  const int n = v.size;
  const float u = (x * 0.5f + 0.5f) * n - 0.5f, w = (0.5f - y * 0.5f) * n - 0.5f;
  const int iu = static_cast<int>(std::floor(u)), iw = static_cast<int>(std::floor(w));
  const float fu = u - iu, fw = w - iw;
  auto lit = [&](int tx, int ty) {
    tx = std::clamp(tx, 0, n - 1);
    ty = std::clamp(ty, 0, n - 1);
    return d >= v.depth[static_cast<std::size_t>(ty) * n + tx] ? 1.0f : 0.0f;
  };
  // Bilinear-weighted comparisons over a (2r+1)^2 grid of taps: soft edges that move
  // smoothly with the receiver.
  float sum = 0.0f;
  for (int j = -pcf; j <= pcf; ++j) {
    for (int i = -pcf; i <= pcf; ++i) {
      const int a = iu + i, b = iw + j;
      sum += (lit(a, b) * (1 - fu) + lit(a + 1, b) * fu) * (1 - fw) +
             (lit(a, b + 1) * (1 - fu) + lit(a + 1, b + 1) * fu) * fw;
    }
  }
  return sum / static_cast<float>((2 * pcf + 1) * (2 * pcf + 1));
}

}  // namespace coons::render::detail
