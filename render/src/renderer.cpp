// The render driver: vertex stage, binning, per-tile rasterization, shading and resolve.
#include "coons/render/renderer.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <numeric>
#include <string>

#include "coons/render/clipping.h"
#include "lines.h"
#include "painter.h"
#include "prepared.h"
#include "raster_core.h"
#include "shading.h"

namespace coons::render {
namespace {

using detail::TriangleBins;

constexpr int kTilePixels = 64;

// Attribute layout of the main pass (floats per vertex).
struct Layout {
  int pos = 0, normal = 3, gouraud = -1, shadowBase = -1, uv = -1, count = 6;
};

struct Frame {
  const detail::PreparedData* s;
  const RenderOptions* o;
  Layout layout;
  int n = 1;  // Samples per pixel axis.
  glm::vec3 eye, viewDir;
  bool ortho = false;
  std::vector<detail::FastLight> lights;
  std::vector<detail::ShadowMap> shadows;
  TriangleBins* opaque = nullptr;
  TriangleBins* transparent = nullptr;
};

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
inline void Interp(const TriangleBins& b, std::uint32_t id, const detail::SetupTri& T,
                   const float w[3], int offset, int count, float* out) {
  const float* a0 = b.Attr(id, T.v[0]) + offset;
  const float* a1 = b.Attr(id, T.v[1]) + offset;
  const float* a2 = b.Attr(id, T.v[2]) + offset;
  for (int k = 0; k < count; ++k) out[k] = w[0] * a0[k] + w[1] * a1[k] + w[2] * a2[k];
}

// Perturbs n by the height map (Blinn): P'u ~ Pu + Bu N, P'v ~ Pv + Bv N.
glm::vec3 Bump(const Material& m, const detail::PreparedData& s, std::uint32_t tri,
               const glm::vec3& n, const float* uv) {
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

// Linear RGBA of the surface of primitive `id` at sample-space point (px, py).
glm::vec4 ShadeSample(const Frame& f, const TriangleBins& b, std::uint32_t id, float px, float py) {
  const detail::SetupTri& T = b.Tri(id);
  const detail::PreparedData& s = *f.s;
  const Material& m = s.materials[s.triMaterial[T.tri]];
  float w[3];
  detail::Weights(T, px, py, w);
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
    detail::Weights(T, px + 1.0f, py, wx);
    detail::Weights(T, px, py + 1.0f, wy);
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
  auto visibility = [&](const detail::FastLight& l) {
    return l.shadowIndex >= 0
               ? detail::ShadowVisibility(f.shadows[l.shadowIndex], p, f.o->pcfRadius)
               : 1.0f;
  };
  if (f.o->shading == Shading::kGouraud && !T.backFacing) {
    glm::vec3 c(a[f.layout.gouraud], a[f.layout.gouraud + 1], a[f.layout.gouraud + 2]);
    for (const detail::FastLight& l : f.lights) {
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
  glm::vec3 c = glm::vec3(m.emissive) +
                static_cast<float>(m.ambient) * albedo * glm::vec3(s.scene.ambientLight);
  for (const detail::FastLight& l : f.lights) {
    glm::vec3 toLight, radiance;
    detail::LightAt(l, p, toLight, radiance);
    if (radiance == glm::vec3(0.0f) || glm::dot(n, toLight) <= 0.0f) continue;
    c += visibility(l) * detail::Reflect(m, albedo, n, toEye, toLight, radiance);
  }
  return glm::vec4(c, alpha);
}

// Per-vertex stage: clip position and attributes (Gouraud lighting included).
void VertexStage(Frame& f, const glm::dmat4& viewProj, std::vector<glm::vec4>& clip,
                 std::vector<float>& attrs) {
  const detail::PreparedData& s = *f.s;
  const std::size_t nv = s.positions.size();
  const int K = f.layout.count;
  clip.resize(nv);
  attrs.resize(nv * K);
  // The material of each vertex (vertices are split at material seams in Prepare).
  std::vector<std::uint32_t> vmat;
  if (f.layout.gouraud >= 0) {
    vmat.assign(nv, 0);
    for (std::size_t t = 0; t < s.triangles.size(); ++t)
      for (auto v : s.triangles[t]) vmat[v] = s.triMaterial[t];
  }
  const glm::mat4 vp(viewProj);
  tbb::parallel_for(std::size_t{0}, (nv + 4095) / 4096, [&](std::size_t blk) {
    const std::size_t e = std::min(nv, (blk + 1) * 4096);
    for (std::size_t i = blk * 4096; i < e; ++i) {
      const glm::vec3 p = s.positions[i], n = s.normals[i];
      clip[i] = vp * glm::vec4(p, 1.0f);
      float* a = &attrs[i * K];
      a[0] = p.x;
      a[1] = p.y;
      a[2] = p.z;
      a[3] = n.x;
      a[4] = n.y;
      a[5] = n.z;
      if (f.layout.uv >= 0) {
        a[f.layout.uv] = s.uvs[i].x;
        a[f.layout.uv + 1] = s.uvs[i].y;
      }
      if (f.layout.gouraud >= 0) {
        const Material& m = s.materials[vmat[i]];
        const glm::vec3 albedo(m.baseColor);
        const glm::vec3 toEye = f.ortho ? -f.viewDir : glm::normalize(f.eye - p);
        glm::vec3 c = glm::vec3(m.emissive) +
                      static_cast<float>(m.ambient) * albedo * glm::vec3(s.scene.ambientLight);
        for (const detail::FastLight& l : f.lights) {
          glm::vec3 toLight, radiance;
          detail::LightAt(l, p, toLight, radiance);
          const glm::vec3 r = detail::Reflect(m, albedo, n, toEye, toLight, radiance);
          if (l.shadowIndex >= 0) {
            float* sc = a + f.layout.shadowBase + 3 * l.shadowIndex;
            sc[0] = r.x;
            sc[1] = r.y;
            sc[2] = r.z;
          } else {
            c += r;
          }
        }
        a[f.layout.gouraud] = c.x;
        a[f.layout.gouraud + 1] = c.y;
        a[f.layout.gouraud + 2] = c.z;
      }
    }
  });
}

// Separable 1D filter weight of a sample at offset dx (pixels) from the pixel centre.
float FilterWeight(ResolveFilter filter, float dx, int n, int offset) {
  switch (filter) {
    case ResolveFilter::kBox:
      return (offset >= 0 && offset < n) ? 1.0f : 0.0f;
    case ResolveFilter::kTent:
      return std::max(0.0f, 1.0f - std::abs(dx));
    case ResolveFilter::kGaussian: {
      const float s2 = 2.0f * 0.5f * 0.5f;
      return std::max(0.0f, std::exp(-dx * dx / s2) - std::exp(-1.5f * 1.5f / s2));
    }
  }
  return 0.0f;
}

struct TileScratch {
  std::vector<float> depth;
  std::vector<std::uint32_t> ids;
  std::vector<glm::vec4> color;
};

}  // namespace

// Working memory kept between frames by a Renderer.
struct Renderer::Scratch {
  std::vector<glm::vec4> clip;
  std::vector<float> attrs;
  TriangleBins opaque, transparent;
  std::vector<std::uint8_t> twoSided;
  std::vector<std::uint32_t> opaqueOrder, transparentOrder;
  tbb::enumerable_thread_specific<TileScratch> tiles;
};

Renderer::Renderer() : scratch_(std::make_unique<Scratch>()) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

Status ValidateOptions(const RenderOptions& o) {
  auto bad = [](const std::string& m) { return MakeError(ErrorCode::kInvalidArgument, m); };
  if (o.width < 1 || o.width > 16384 || o.height < 1 || o.height > 16384) {
    return bad("image size (" + std::to_string(o.width) + "x" + std::to_string(o.height) +
               ") must be in [1, 16384] on each side");
  }
  if (o.ssaa < 1 || o.ssaa > 4)
    return bad("ssaa (" + std::to_string(o.ssaa) + ") must be in [1, 4]");
  if (o.threads < 0) return bad("threads (" + std::to_string(o.threads) + ") must be >= 0");
  if (o.shadowMapSize < 16 || o.shadowMapSize > 16384) {
    return bad("shadowMapSize (" + std::to_string(o.shadowMapSize) + ") must be in [16, 16384]");
  }
  if (o.pcfRadius < 0 || o.pcfRadius > 4) {
    return bad("pcfRadius (" + std::to_string(o.pcfRadius) + ") must be in [0, 4]");
  }
  if (!(o.creaseAngleDegrees >= 0 && o.creaseAngleDegrees <= 180)) {
    return bad("creaseAngleDegrees (" + std::to_string(o.creaseAngleDegrees) +
               ") must be in [0, 180]");
  }
  if (!std::isfinite(o.shadowSlopeBias) || !std::isfinite(o.shadowConstantBias)) {
    return bad("shadow biases must be finite");
  }
  for (int c = 0; c < 4; ++c) {
    if (!std::isfinite(o.background[c])) return bad("background colour is not finite");
  }
  return {};
}

namespace {

// Renders into `linear` (when not null) or straight into the 8-bit sRGB `srgb`.
Status RenderInto(const PreparedScene& prepared, const RenderOptions& o, LinearImage* linearOut,
                  kernel::Image* srgbOut, Renderer::Scratch& scratchMem) {
  COONS_RETURN_IF_ERROR(ValidateOptions(o));
  std::shared_ptr<const detail::PreparedData> painterData;
  if (o.visibility == Visibility::kPainter) {
    COONS_ASSIGN_OR_RETURN(painterData, detail::PainterData(*prepared.data()));
  }
  // In painter's mode the triangles are already in back-to-front order.
  const detail::PreparedData& s = painterData ? *painterData : *prepared.data();
  COONS_RETURN_IF_ERROR(ValidateCamera(s.scene.camera));
  if (s.triangles.size() >= (std::size_t{4095} * detail::kChunkTriangles)) {
    return MakeError(ErrorCode::kUnsupported,
                     "scene has " + std::to_string(s.triangles.size()) +
                         " triangles; the renderer supports fewer than " +
                         std::to_string(std::size_t{4095} * detail::kChunkTriangles));
  }
  Frame f;
  f.s = &s;
  f.o = &o;
  f.n = o.ssaa;
  const Camera& cam = s.scene.camera;
  f.eye = glm::vec3(cam.eye);
  f.viewDir = glm::vec3(glm::normalize(cam.center - cam.eye));
  f.ortho = cam.projection == Projection::kOrthographic;
  f.lights = detail::MakeFastLights(s.scene.lights, o.shadows);
  int shadowCount = 0;
  for (const auto& l : f.lights) shadowCount += l.shadowIndex >= 0;
  int K = 6;
  if (o.shading == Shading::kGouraud) {
    f.layout.gouraud = K;
    K += 3;
    f.layout.shadowBase = K;
    K += 3 * shadowCount;
  }
  if (s.anyTexture) {
    f.layout.uv = K;
    K += 2;
  }
  if (K > kMaxClipAttributes) {
    return MakeError(ErrorCode::kUnsupported,
                     "Gouraud shading supports at most 5 shadowing lights (got " +
                         std::to_string(shadowCount) + "); use Phong shading");
  }
  f.layout.count = K;

  const int threads = o.threads > 0 ? o.threads : tbb::info::default_concurrency();
  tbb::task_arena arena(threads);
  // Every pixel is written below, so a buffer of the right size is reused as is.
  if (linearOut && (linearOut->width != o.width || linearOut->height != o.height ||
                    linearOut->rgba.size() != static_cast<std::size_t>(o.width) * o.height * 4)) {
    *linearOut = LinearImage(o.width, o.height);
  }
  if (srgbOut &&
      (srgbOut->width != o.width || srgbOut->height != o.height || srgbOut->channels != 4 ||
       srgbOut->pixels.size() != static_cast<std::size_t>(o.width) * o.height * 4)) {
    *srgbOut = kernel::Image(o.width, o.height, 4);
  }
  f.opaque = &scratchMem.opaque;
  f.transparent = &scratchMem.transparent;
  std::vector<float> pixelDepth;
  arena.execute([&] {
    if (shadowCount > 0) f.shadows = detail::BuildShadowMaps(s, s.scene.lights, f.lights, o);
    const double aspect = static_cast<double>(o.width) / o.height;
    const glm::dmat4 viewProj = ProjectionMatrix(cam, aspect) * ViewMatrix(cam);
    std::vector<glm::vec4>& clip = scratchMem.clip;
    std::vector<float>& attrs = scratchMem.attrs;
    VertexStage(f, viewProj, clip, attrs);

    const std::size_t nt = s.triangles.size();
    std::vector<std::uint8_t>& twoSided = scratchMem.twoSided;
    std::vector<std::uint32_t>& opaque = scratchMem.opaqueOrder;
    std::vector<std::uint32_t>& transparent = scratchMem.transparentOrder;
    twoSided.resize(nt);
    opaque.clear();
    transparent.clear();
    for (std::uint32_t t = 0; t < nt; ++t) {
      const Material& m = s.materials[s.triMaterial[t]];
      twoSided[t] = (m.twoSided || !o.cullBackFaces) ? 1 : 0;
      (m.opacity < 1.0 ? transparent : opaque).push_back(t);
    }
    // Transparent triangles back to front by centroid reversed depth z/w (smaller is
    // farther); ties keep the triangle order.
    auto depthOf = [&](std::uint32_t v) {
      const glm::vec4& c = clip[v];
      return c.w != 0.0f ? c.z / c.w : 0.0f;
    };
    if (!transparent.empty()) {
      std::vector<float> key(nt);
      for (std::uint32_t t : transparent) {
        const auto& tri = s.triangles[t];
        key[t] = depthOf(tri[0]) + depthOf(tri[1]) + depthOf(tri[2]);
      }
      std::stable_sort(transparent.begin(), transparent.end(),
                       [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
    }
    const int n = f.n;
    const int apronPx =
        o.filter == ResolveFilter::kBox ? 0 : (o.filter == ResolveFilter::kTent ? 1 : 2);
    detail::BinParams bp;
    bp.width = o.width * n;
    bp.height = o.height * n;
    bp.tileSize = kTilePixels * n;
    bp.apron = apronPx * n;
    detail::VertexStream vs{clip.size(), clip.data(), attrs.data(), K};
    detail::BuildBins(vs, s.triangles, opaque, twoSided, detail::CullMode::kBack, bp, *f.opaque);
    detail::BuildBins(vs, s.triangles, transparent, twoSided, detail::CullMode::kBack, bp,
                      *f.transparent);

    // Filter weights by sample offset from the pixel's first sample, in [-apron, n + apron).
    const int span = n + 2 * bp.apron;
    std::vector<float> w1(span);
    for (int i = 0; i < span; ++i) {
      const int off = i - bp.apron;
      w1[i] = FilterWeight(o.filter, (off + 0.5f) / n - 0.5f, n, off);
    }
    const bool lines = o.wireframe || o.featureEdges;
    if (lines) pixelDepth.assign(static_cast<std::size_t>(o.width) * o.height, -1.0f);
    const glm::vec4 background(o.background);
    const SrgbEncoder encode;
    const int tiles = f.opaque->tilesX * f.opaque->tilesY;
    std::atomic<int> done{0};
    std::mutex progressMutex;
    int reported = 0;
    tbb::enumerable_thread_specific<TileScratch>& scratch = scratchMem.tiles;
    std::uint8_t backgroundBytes[4] = {
        encode(background.x), encode(background.y), encode(background.z),
        static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(o.background.w, 0.0, 1.0)))};
    auto ReportProgress = [&] {
      const int finished = ++done;
      if (o.progress) {
        std::lock_guard<std::mutex> lock(progressMutex);
        if (finished > reported) {
          reported = finished;
          o.progress(static_cast<double>(reported) / tiles);
        }
      }
    };
    tbb::parallel_for(0, tiles, [&](int t) {
      int x0, y0, x1, y1;
      f.opaque->TileRect(t, x0, y0, x1, y1);
      const int w = x1 - x0, h = y1 - y0;
      const int tx = t % f.opaque->tilesX, ty = t / f.opaque->tilesX;
      const int pxEnd = std::min(o.width, (tx + 1) * kTilePixels);
      const int pyEnd = std::min(o.height, (ty + 1) * kTilePixels);
      bool anything = false;
      for (const auto& c : f.opaque->chunks) anything = anything || !c.bins[t].empty();
      for (const auto& c : f.transparent->chunks) anything = anything || !c.bins[t].empty();
      if (!anything) {
        // Nothing reaches this tile (or its apron): background only.
        for (int py = ty * kTilePixels; py < pyEnd; ++py) {
          for (int px = tx * kTilePixels; px < pxEnd; ++px) {
            if (lines) pixelDepth[static_cast<std::size_t>(py) * o.width + px] = -1.0f;
            if (linearOut) {
              float* out = linearOut->At(px, py);
              out[0] = background.x;
              out[1] = background.y;
              out[2] = background.z;
              out[3] = background.w;
            } else {
              std::copy_n(backgroundBytes, 4,
                          &srgbOut->pixels[(static_cast<std::size_t>(py) * o.width + px) * 4]);
            }
          }
        }
        ReportProgress();
        return;
      }
      TileScratch& sc = scratch.local();
      sc.depth.assign(static_cast<std::size_t>(w) * h, -1.0f);
      sc.ids.assign(static_cast<std::size_t>(w) * h, detail::kNoPrimitive);
      sc.color.resize(static_cast<std::size_t>(w) * h);
      float* depth = sc.depth.data();
      std::uint32_t* ids = sc.ids.data();
      if (o.visibility == Visibility::kPainter) {
        detail::ForEachFragment(*f.opaque, t, x0, y0, x1, y1,
                                [&](int i, int, int, float d, std::uint32_t id) {
                                  depth[i] = d;
                                  ids[i] = id;
                                });
      } else {
        detail::ForEachFragment(*f.opaque, t, x0, y0, x1, y1,
                                [&](int i, int, int, float d, std::uint32_t id) {
                                  if (d > depth[i]) {
                                    depth[i] = d;
                                    ids[i] = id;
                                  }
                                });
      }
      // Shade the visible samples.
      glm::vec4* color = sc.color.data();
      if (o.antiAliasing == AntiAliasing::kMultisample && n > 1) {
        // Once per pixel per primitive, at the pixel centre.
        for (int py = y0 / n * n; py < y1; py += n) {
          for (int px = x0 / n * n; px < x1; px += n) {
            std::uint32_t cacheId[16];
            glm::vec4 cacheColor[16];
            int cached = 0;
            const float cx = px + 0.5f * n, cy = py + 0.5f * n;
            for (int sy = std::max(py, y0); sy < std::min(py + n, y1); ++sy) {
              for (int sx = std::max(px, x0); sx < std::min(px + n, x1); ++sx) {
                const int i = (sy - y0) * w + (sx - x0);
                const std::uint32_t id = ids[i];
                if (id == detail::kNoPrimitive) {
                  color[i] = background;
                  continue;
                }
                int k = 0;
                while (k < cached && cacheId[k] != id) ++k;
                if (k == cached) {
                  cacheId[k] = id;
                  cacheColor[k] = ShadeSample(f, *f.opaque, id, cx, cy);
                  cacheColor[k].w = 1.0f;
                  ++cached;
                }
                color[i] = cacheColor[k];
              }
            }
          }
        }
      } else {
        for (int sy = y0; sy < y1; ++sy) {
          for (int sx = x0; sx < x1; ++sx) {
            const int i = (sy - y0) * w + (sx - x0);
            const std::uint32_t id = ids[i];
            if (id == detail::kNoPrimitive) {
              color[i] = background;
            } else {
              color[i] = ShadeSample(f, *f.opaque, id, sx + 0.5f, sy + 0.5f);
              color[i].w = 1.0f;
            }
          }
        }
      }
      // Transparent triangles, back to front, over the opaque result (no depth writes).
      if (!f.transparent->chunks.empty()) {
        detail::ForEachFragment(
            *f.transparent, t, x0, y0, x1, y1,
            [&](int i, int sx, int sy, float d, std::uint32_t id) {
              if (o.visibility == Visibility::kZBuffer && !(d > depth[i])) return;
              const glm::vec4 c = ShadeSample(f, *f.transparent, id, sx + 0.5f, sy + 0.5f);
              const float a = c.w;
              color[i] = glm::vec4(glm::vec3(c) * a + glm::vec3(color[i]) * (1.0f - a),
                                   a + color[i].w * (1.0f - a));
            });
      }
      // Resolve the tile's own pixels.
      const bool direct = n == 1 && bp.apron == 0;  // One sample per pixel: no filtering.
      const float invSamples = 1.0f / static_cast<float>(n * n);
      for (int py = ty * kTilePixels; py < pyEnd; ++py) {
        for (int px = tx * kTilePixels; px < pxEnd; ++px) {
          glm::vec4 v;
          if (direct) {
            v = color[(py - y0) * w + (px - x0)];
          } else if (bp.apron == 0) {
            // Box filter: the pixel's own n x n samples, all inside the tile.
            glm::vec4 sum(0.0f);
            for (int sy = py * n; sy < py * n + n; ++sy) {
              const glm::vec4* row = &color[(sy - y0) * w + (px * n - x0)];
              for (int k = 0; k < n; ++k) sum += row[k];
            }
            v = sum * invSamples;
          } else {
            glm::vec4 sum(0.0f);
            float wsum = 0.0f;
            const int sy0 = std::max(y0, py * n - bp.apron),
                      sy1 = std::min(y1, py * n + n + bp.apron);
            const int sx0 = std::max(x0, px * n - bp.apron),
                      sx1 = std::min(x1, px * n + n + bp.apron);
            for (int sy = sy0; sy < sy1; ++sy) {
              const float wy = w1[sy - (py * n - bp.apron)];
              if (wy == 0.0f) continue;
              for (int sx = sx0; sx < sx1; ++sx) {
                const float ww = wy * w1[sx - (px * n - bp.apron)];
                sum += ww * color[(sy - y0) * w + (sx - x0)];
                wsum += ww;
              }
            }
            v = wsum > 0.0f ? sum / wsum : background;
          }
          if (lines) {
            float dmax = -1.0f;
            for (int sy = py * n; sy < py * n + n; ++sy)
              for (int sx = px * n; sx < px * n + n; ++sx)
                dmax = std::max(dmax, depth[(sy - y0) * w + (sx - x0)]);
            pixelDepth[static_cast<std::size_t>(py) * o.width + px] = dmax;
          }
          if (linearOut) {
            float* out = linearOut->At(px, py);
            out[0] = v.x;
            out[1] = v.y;
            out[2] = v.z;
            out[3] = v.w;
          } else {
            std::uint8_t* out = &srgbOut->pixels[(static_cast<std::size_t>(py) * o.width + px) * 4];
            out[0] = encode(v.x);
            out[1] = encode(v.y);
            out[2] = encode(v.z);
            out[3] = v.w >= 1.0f ? 255
                                 : static_cast<std::uint8_t>(std::lround(
                                       255.0 * std::clamp(static_cast<double>(v.w), 0.0, 1.0)));
          }
        }
      }
      ReportProgress();
    });
    if (lines) detail::DrawLines(s, viewProj, o, pixelDepth, *linearOut);
  });
  return {};
}

}  // namespace

Status Renderer::RenderTo(const PreparedScene& scene, const RenderOptions& options,
                          kernel::Image& out) {
  if (options.wireframe || options.featureEdges) {
    // Lines are blended in linear light after the resolve.
    LinearImage img;
    COONS_RETURN_IF_ERROR(RenderInto(scene, options, &img, nullptr, *scratch_));
    out = ToSrgb8(img);
    return {};
  }
  return RenderInto(scene, options, nullptr, &out, *scratch_);
}

Status Renderer::RenderLinearTo(const PreparedScene& scene, const RenderOptions& options,
                                LinearImage& out) {
  return RenderInto(scene, options, &out, nullptr, *scratch_);
}

Result<LinearImage> RenderLinear(const PreparedScene& prepared, const RenderOptions& o) {
  LinearImage image;
  Renderer r;
  COONS_RETURN_IF_ERROR(r.RenderLinearTo(prepared, o, image));
  return image;
}

Result<LinearImage> RenderLinear(const Scene& scene, const RenderOptions& options) {
  COONS_RETURN_IF_ERROR(ValidateOptions(options));
  COONS_ASSIGN_OR_RETURN(PreparedScene p, Prepare(scene, options.creaseAngleDegrees));
  return RenderLinear(p, options);
}

Result<kernel::Image> Render(const PreparedScene& scene, const RenderOptions& options) {
  kernel::Image out;
  Renderer r;
  COONS_RETURN_IF_ERROR(r.RenderTo(scene, options, out));
  return out;
}

Result<kernel::Image> Render(const Scene& scene, const RenderOptions& options) {
  COONS_RETURN_IF_ERROR(ValidateOptions(options));
  COONS_ASSIGN_OR_RETURN(PreparedScene p, Prepare(scene, options.creaseAngleDegrees));
  return Render(p, options);
}

}  // namespace coons::render
