// The render driver: vertex stage, binning, per-tile rasterization, shading and resolve.
#include "coons/render/renderer.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "coons/kernel/format.h"
#include "coons/render/clipping.h"
#include "lines.h"
#include "painter.h"
#include "prepared.h"
#include "raster_core.h"
#include "sample_shading.h"
#include "shading.h"
#include "surface_analysis.h"
#include "tile_pass.h"

namespace coons::render {
namespace {

using detail::TriangleBins;

// Per-vertex stage: clip position and attributes (Gouraud lighting included).
void VertexStage(detail::Frame& f, const glm::dmat4& viewProj, std::vector<glm::vec4>& clip,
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
      if (f.layout.curvature >= 0) a[f.layout.curvature] = f.curvature[i];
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

}  // namespace

// Working memory kept between frames by a Renderer.
struct Renderer::Scratch {
  std::vector<glm::vec4> clip;
  std::vector<float> attrs;
  TriangleBins opaque, transparent;
  std::vector<std::uint8_t> twoSided;
  std::vector<std::uint32_t> opaqueOrder, transparentOrder;
  tbb::enumerable_thread_specific<detail::TileScratch> tiles;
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
    return bad("creaseAngleDegrees (" + kernel::FormatNumber(o.creaseAngleDegrees) +
               ") must be in [0, 180]");
  }
  if (!std::isfinite(o.shadowSlopeBias) || !std::isfinite(o.shadowConstantBias)) {
    return bad("shadow biases must be finite");
  }
  for (int c = 0; c < 4; ++c) {
    if (!std::isfinite(o.background[c])) return bad("background colour is not finite");
  }
  if (o.zebra.stripes < 1 || o.zebra.stripes > 1000)
    return bad("zebra stripes (" + std::to_string(o.zebra.stripes) + ") must be in [1, 1000]");
  if (!std::isfinite(o.zebra.axis.x) || !std::isfinite(o.zebra.axis.y) ||
      !std::isfinite(o.zebra.axis.z))
    return bad("zebra axis is not finite");
  if (!(o.curvature.range >= 0.0 && std::isfinite(o.curvature.range)))
    return bad("curvature range (" + kernel::FormatNumber(o.curvature.range) +
               ") must be finite and >= 0");
  return {};
}

namespace {

using detail::Frame;

int ShadowCount(const std::vector<detail::FastLight>& lights) {
  int count = 0;
  for (const auto& l : lights) count += l.shadowIndex >= 0;
  return count;
}

// The frame's camera, lights and the attribute layout of the main pass. Errors: more
// shadowing lights than the Gouraud layout has attributes for.
Status SetUpFrame(const detail::PreparedData& s, const RenderOptions& o, Frame& f) {
  f.s = &s;
  f.o = &o;
  f.n = o.ssaa;
  const Camera& cam = s.scene.camera;
  f.eye = glm::vec3(cam.eye);
  f.viewDir = glm::vec3(glm::normalize(cam.center - cam.eye));
  f.ortho = cam.projection == Projection::kOrthographic;
  f.lights = detail::MakeFastLights(s.scene.lights, o.shadows);
  const int shadowCount = ShadowCount(f.lights);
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
  if (o.shading == Shading::kCurvature) {
    f.curvature = detail::PreparedMeanCurvature(s);
    f.curvatureRange = detail::CurvatureRange(f.curvature, o.curvature);
    f.layout.curvature = K;
    K += 1;
  }
  if (o.shading == Shading::kZebra) {
    const kernel::Vec3 axis =
        o.zebra.axis == kernel::Vec3(0.0)
            ? cam.up - glm::dot(cam.up, glm::normalize(cam.center - cam.eye)) *
                           glm::normalize(cam.center - cam.eye)
            : o.zebra.axis;
    f.zebraAxis = glm::vec3(glm::normalize(axis));
  }
  if (K > kMaxClipAttributes) {
    return MakeError(ErrorCode::kUnsupported,
                     "Gouraud shading supports at most 5 shadowing lights (got " +
                         std::to_string(shadowCount) + "); use Phong shading");
  }
  f.layout.count = K;
  return {};
}

// Every pixel is written, so a buffer of the right size is reused as is.
void SizeOutputs(const RenderOptions& o, LinearImage* linearOut, kernel::Image* srgbOut) {
  if (linearOut && (linearOut->width != o.width || linearOut->height != o.height ||
                    linearOut->rgba.size() != static_cast<std::size_t>(o.width) * o.height * 4)) {
    *linearOut = LinearImage(o.width, o.height);
  }
  if (srgbOut &&
      (srgbOut->width != o.width || srgbOut->height != o.height || srgbOut->channels != 4 ||
       srgbOut->pixels.size() != static_cast<std::size_t>(o.width) * o.height * 4)) {
    *srgbOut = kernel::Image(o.width, o.height, 4);
  }
}

// Splits the triangles into the opaque ones, in order, and the transparent ones, back to
// front by centroid reversed depth z/w (smaller is farther; ties keep the triangle order),
// and marks the two-sided ones.
void OrderTriangles(const detail::PreparedData& s, const RenderOptions& o,
                    const std::vector<glm::vec4>& clip, Renderer::Scratch& scratch) {
  const std::size_t nt = s.triangles.size();
  std::vector<std::uint8_t>& twoSided = scratch.twoSided;
  std::vector<std::uint32_t>& opaque = scratch.opaqueOrder;
  std::vector<std::uint32_t>& transparent = scratch.transparentOrder;
  twoSided.resize(nt);
  opaque.clear();
  transparent.clear();
  for (std::uint32_t t = 0; t < nt; ++t) {
    const Material& m = s.materials[s.triMaterial[t]];
    twoSided[t] = (m.twoSided || !o.cullBackFaces) ? 1 : 0;
    (m.opacity < 1.0 ? transparent : opaque).push_back(t);
  }
  if (transparent.empty()) return;
  auto depthOf = [&](std::uint32_t v) {
    const glm::vec4& c = clip[v];
    return c.w != 0.0f ? c.z / c.w : 0.0f;
  };
  std::vector<float> key(nt);
  for (std::uint32_t t : transparent) {
    const auto& tri = s.triangles[t];
    key[t] = depthOf(tri[0]) + depthOf(tri[1]) + depthOf(tri[2]);
  }
  std::stable_sort(transparent.begin(), transparent.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
}

// Sample-space tiles of kTilePixels pixels, with an apron as wide as the filter reaches.
detail::BinParams MakeBinParams(const RenderOptions& o) {
  const int n = o.ssaa;
  const int apronPx =
      o.filter == ResolveFilter::kBox ? 0 : (o.filter == ResolveFilter::kTent ? 1 : 2);
  detail::BinParams bp;
  bp.width = o.width * n;
  bp.height = o.height * n;
  bp.tileSize = detail::kTilePixels * n;
  bp.apron = apronPx * n;
  return bp;
}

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
  COONS_RETURN_IF_ERROR(SetUpFrame(s, o, f));
  const int threads = o.threads > 0 ? o.threads : tbb::info::default_concurrency();
  tbb::task_arena arena(threads);
  SizeOutputs(o, linearOut, srgbOut);
  f.opaque = &scratchMem.opaque;
  f.transparent = &scratchMem.transparent;
  std::vector<float> pixelDepth;
  arena.execute([&] {
    if (ShadowCount(f.lights) > 0)
      f.shadows = detail::BuildShadowMaps(s, s.scene.lights, f.lights, o);
    const Camera& cam = s.scene.camera;
    const double aspect = static_cast<double>(o.width) / o.height;
    const glm::dmat4 viewProj = ProjectionMatrix(cam, aspect) * ViewMatrix(cam);
    VertexStage(f, viewProj, scratchMem.clip, scratchMem.attrs);
    OrderTriangles(s, o, scratchMem.clip, scratchMem);
    const detail::BinParams bp = MakeBinParams(o);
    const detail::VertexStream vs{scratchMem.clip.size(), scratchMem.clip.data(),
                                  scratchMem.attrs.data(), f.layout.count};
    detail::BuildBins(vs, s.triangles, scratchMem.opaqueOrder, scratchMem.twoSided,
                      detail::CullMode::kBack, bp, *f.opaque);
    detail::BuildBins(vs, s.triangles, scratchMem.transparentOrder, scratchMem.twoSided,
                      detail::CullMode::kBack, bp, *f.transparent);
    const bool lines = o.wireframe || o.featureEdges;
    if (lines) pixelDepth.assign(static_cast<std::size_t>(o.width) * o.height, -1.0f);
    const detail::TilePass pass(f, bp, linearOut, srgbOut, pixelDepth);
    detail::RunTiles(pass, f.opaque->tilesX * f.opaque->tilesY, o, scratchMem.tiles);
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
