// The colour of one surface sample: albedo, bump mapping, lights and shadows.
#include "sample_shading.h"

#include <cmath>

#include "coons/render/clipping.h"
#include "surface_analysis.h"

namespace coons::render::detail {
namespace {

glm::vec3 Albedo(const Frame& f, const Material& m, const float* uv, const float* uvDx,
                 const float* uvDy, float& alpha) {
  glm::vec3 a(m.baseColor);
  alpha = static_cast<float>(m.opacity);
  if (m.texture && uv) {
    const kernel::Vec2 u(uv[0], uv[1]);
    const double level = m.texture->MipLevel(kernel::Vec2(uvDx[0], uvDx[1]) / double(f.n),
                                             kernel::Vec2(uvDy[0], uvDy[1]) / double(f.n));
    const kernel::Vec4 t = m.texture->Sample(u, level);
    a *= glm::vec3(t);
    alpha *= static_cast<float>(t.w);
  }
  return a;
}

// Interpolates `count` attributes starting at `offset` with weights w.
inline void Interp(const TriangleBins& b, std::uint32_t id, const SetupTri& T, const float w[3],
                   int offset, int count, float* out) {
  const float* a0 = b.Attr(id, T.v[0]) + offset;
  const float* a1 = b.Attr(id, T.v[1]) + offset;
  const float* a2 = b.Attr(id, T.v[2]) + offset;
  for (int k = 0; k < count; ++k) out[k] = w[0] * a0[k] + w[1] * a1[k] + w[2] * a2[k];
}

// Perturbs n by the height map (Blinn): P'u ~ Pu + Bu N, P'v ~ Pv + Bv N.
glm::vec3 Bump(const Material& m, const PreparedData& s, std::uint32_t tri, const glm::vec3& n,
               const float* uv) {
  const auto& t = s.triangles[tri];
  const glm::vec3 p0 = s.positions[t[0]], p1 = s.positions[t[1]], p2 = s.positions[t[2]];
  const glm::vec2 u0 = s.uvs[t[0]], u1 = s.uvs[t[1]], u2 = s.uvs[t[2]];
  const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::vec2 d1 = u1 - u0, d2 = u2 - u0;
  const float det = d1.x * d2.y - d2.x * d1.y;
  if (std::abs(det) < 1e-12f) return n;
  const glm::vec3 pu = (e1 * d2.y - e2 * d1.y) / det, pv = (e2 * d1.x - e1 * d2.x) / det;
  const double hu = 1.0 / m.bumpMap->Width(), hv = 1.0 / m.bumpMap->Height();
  const kernel::Vec2 c(uv[0], uv[1]);
  auto h = [&](double du, double dv) { return m.bumpMap->Sample(c + kernel::Vec2(du, dv), 0.0).x; };
  const float bu = static_cast<float>(m.bumpScale * (h(hu, 0) - h(-hu, 0)) / (2 * hu));
  const float bv = static_cast<float>(m.bumpScale * (h(0, hv) - h(0, -hv)) / (2 * hv));
  const glm::vec3 nn = glm::cross(pu + bu * n, pv + bv * n);
  const float len = glm::length(nn);
  if (len == 0.0f) return n;
  const glm::vec3 r = nn / len;
  return glm::dot(r, n) < 0.0f ? -r : r;
}

}  // namespace

glm::vec4 ShadeSample(const Frame& f, const TriangleBins& b, std::uint32_t id, float px, float py) {
  const SetupTri& T = b.Tri(id);
  const PreparedData& s = *f.s;
  const Material& m = s.materials[s.triMaterial[T.tri]];
  float w[3];
  Weights(T, px, py, w);
  float a[kMaxClipAttributes];
  if (f.o->shading == Shading::kGouraud && !T.backFacing && !m.texture && f.shadows.empty()) {
    // Plain Gouraud: only the vertex colours are needed.
    Interp(b, id, T, w, f.layout.gouraud, 3, a);
    return glm::vec4(a[0], a[1], a[2], static_cast<float>(m.opacity));
  }
  Interp(b, id, T, w, 0, f.layout.count, a);
  const glm::vec3 p(a[0], a[1], a[2]);
  float uvDx[2] = {0, 0}, uvDy[2] = {0, 0};
  const float* uv = nullptr;
  if (f.layout.uv >= 0) {
    uv = a + f.layout.uv;
    float wx[3], wy[3], ux[2], uy[2];
    Weights(T, px + 1.0f, py, wx);
    Weights(T, px, py + 1.0f, wy);
    Interp(b, id, T, wx, f.layout.uv, 2, ux);
    Interp(b, id, T, wy, f.layout.uv, 2, uy);
    // Derivatives per sample, scaled to per pixel in Albedo.
    uvDx[0] = (ux[0] - uv[0]) * f.n;
    uvDx[1] = (ux[1] - uv[1]) * f.n;
    uvDy[0] = (uy[0] - uv[0]) * f.n;
    uvDy[1] = (uy[1] - uv[1]) * f.n;
  }
  float alpha;
  const glm::vec3 albedo = Albedo(f, m, uv, uvDx, uvDy, alpha);
  const glm::vec3 toEye = f.ortho ? -f.viewDir : glm::normalize(f.eye - p);
  auto visibility = [&](const FastLight& l) {
    return l.shadowIndex >= 0 ? ShadowVisibility(f.shadows[l.shadowIndex], p, f.o->pcfRadius)
                              : 1.0f;
  };
  if (f.o->shading == Shading::kGouraud && !T.backFacing) {
    glm::vec3 c(a[f.layout.gouraud], a[f.layout.gouraud + 1], a[f.layout.gouraud + 2]);
    for (const FastLight& l : f.lights) {
      if (l.shadowIndex < 0) continue;
      const float* sc = a + f.layout.shadowBase + 3 * l.shadowIndex;
      c += visibility(l) * glm::vec3(sc[0], sc[1], sc[2]);
    }
    if (m.texture) c *= albedo / glm::max(glm::vec3(m.baseColor), glm::vec3(1e-6f));
    return glm::vec4(c, alpha);
  }
  glm::vec3 n;
  if (f.o->shading == Shading::kFlat) {
    n = s.faceNormals[T.tri];
  } else {
    n = glm::vec3(a[3], a[4], a[5]);
    const float len = glm::length(n);
    n = len > 0.0f ? n / len : s.faceNormals[T.tri];
  }
  if (T.backFacing) n = -n;
  if (m.bumpMap && uv) n = Bump(m, s, T.tri, n, uv);
  if (f.o->shading == Shading::kZebra)
    return glm::vec4(ZebraColor(n, toEye, f.zebraAxis, f.o->zebra.stripes), alpha);
  if (f.o->shading == Shading::kCurvature) {
    const float shade = 0.55f + 0.45f * std::abs(glm::dot(n, toEye));
    return glm::vec4(shade * CurvatureColor(a[f.layout.curvature], f.curvatureRange), alpha);
  }
  glm::vec3 c = glm::vec3(m.emissive) +
                static_cast<float>(m.ambient) * albedo * glm::vec3(s.scene.ambientLight);
  for (const FastLight& l : f.lights) {
    glm::vec3 toLight, radiance;
    LightAt(l, p, toLight, radiance);
    if (radiance == glm::vec3(0.0f) || glm::dot(n, toLight) <= 0.0f) continue;
    c += visibility(l) * Reflect(m, albedo, n, toEye, toLight, radiance);
  }
  return glm::vec4(c, alpha);
}

}  // namespace coons::render::detail
