#include "lines.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "coons/render/clipping.h"

namespace coons::render::detail {
namespace {

struct EdgeRec {
  std::uint32_t a, b;    // Position ids, a < b.
  std::uint32_t va, vb;  // Prepared vertex indices.
  std::uint32_t tri;
};

// Clips the homogeneous segment c0-c1 against the six frustum planes; returns false when
// nothing remains.
bool ClipSegment4D(glm::dvec4& c0, glm::dvec4& c1) {
  double t0 = 0.0, t1 = 1.0;
  for (int p = 0; p < 6; ++p) {
    const double d0 = PlaneDistance(static_cast<ClipPlane>(p), c0);
    const double d1 = PlaneDistance(static_cast<ClipPlane>(p), c1);
    if (d0 < 0 && d1 < 0) return false;
    if (d0 < 0) t0 = std::max(t0, d0 / (d0 - d1));
    if (d1 < 0) t1 = std::min(t1, d0 / (d0 - d1));
  }
  if (t0 > t1) return false;
  const glm::dvec4 a = c0 + t0 * (c1 - c0), b = c0 + t1 * (c1 - c0);
  c0 = a;
  c1 = b;
  return true;
}

}  // namespace

void DrawLines(const PreparedData& s, const glm::dmat4& viewProj, const RenderOptions& o,
               const std::vector<float>& pixelDepth, LinearImage& image) {
  std::vector<EdgeRec> edges;
  edges.reserve(s.triangles.size() * 3);
  for (std::uint32_t t = 0; t < s.triangles.size(); ++t) {
    const auto& tri = s.triangles[t];
    for (int k = 0; k < 3; ++k) {
      std::uint32_t va = tri[k], vb = tri[(k + 1) % 3];
      std::uint32_t a = s.positionId[va], b = s.positionId[vb];
      if (a == b) continue;
      if (a > b) {
        std::swap(a, b);
        std::swap(va, vb);
      }
      edges.push_back({a, b, va, vb, t});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const EdgeRec& x, const EdgeRec& y) {
    return std::tie(x.a, x.b, x.tri) < std::tie(y.a, y.b, y.tri);
  });
  const Camera& cam = s.scene.camera;
  const glm::dvec3 eye = cam.eye;
  const glm::dvec3 viewDir = glm::normalize(cam.center - cam.eye);
  const bool ortho = cam.projection == Projection::kOrthographic;
  const double cosCrease = std::cos(s.creaseAngleDegrees * kernel::kPi / 180.0);
  auto front = [&](std::uint32_t t) {
    const glm::dvec3 n(s.faceNormals[t]);
    const glm::dvec3 p(s.positions[s.triangles[t][0]]);
    const glm::dvec3 toEye = ortho ? -viewDir : eye - p;
    return glm::dot(n, toEye) > 0.0;
  };
  const glm::vec3 lineColor(o.lineColor);
  const int W = image.width, H = image.height;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) ++j;
    bool draw = o.wireframe;
    if (!draw && o.featureEdges) {
      if (j - i != 2) {
        draw = true;  // Boundary or non-manifold edge.
      } else {
        const std::uint32_t t0 = edges[i].tri, t1 = edges[i + 1].tri;
        draw = glm::dot(s.faceNormals[t0], s.faceNormals[t1]) < cosCrease || front(t0) != front(t1);
      }
    }
    if (draw) {
      glm::dvec4 c0 = viewProj * glm::dvec4(glm::dvec3(s.positions[edges[i].va]), 1.0);
      glm::dvec4 c1 = viewProj * glm::dvec4(glm::dvec3(s.positions[edges[i].vb]), 1.0);
      if (ClipSegment4D(c0, c1)) {
        const glm::dvec2 p0((c0.x / c0.w * 0.5 + 0.5) * W, (0.5 - c0.y / c0.w * 0.5) * H);
        const glm::dvec2 p1((c1.x / c1.w * 0.5 + 0.5) * W, (0.5 - c1.y / c1.w * 0.5) * H);
        const double d0 = c0.z / c0.w, d1 = c1.z / c1.w;
        double ta, tb;
        if (ClipSegmentLiangBarsky(p0, p1, 0.0, 0.0, W, H, ta, tb)) {
          const glm::dvec2 a = p0 + ta * (p1 - p0), b = p0 + tb * (p1 - p0);
          const double da = d0 + ta * (d1 - d0), db = d0 + tb * (d1 - d0);
          WuLine(a, b, [&](int x, int y, double cov, double t) {
            if (x < 0 || y < 0 || x >= W || y >= H || cov <= 0.0) return;
            const double d = da + t * (db - da);
            const float pd = pixelDepth[static_cast<std::size_t>(y) * W + x];
            // Reversed depth: nearer is larger. A 1 % relative slack keeps edges on the
            // surfaces they bound.
            if (pd > 0.0f && d < pd * 0.99 - 1e-6) return;
            float* px = image.At(x, y);
            const float c = static_cast<float>(cov);
            for (int k = 0; k < 3; ++k) px[k] = px[k] * (1.0f - c) + lineColor[k] * c;
            px[3] = px[3] * (1.0f - c) + c;
          });
        }
      }
    }
    i = j;
  }
}

}  // namespace coons::render::detail
