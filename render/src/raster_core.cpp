#include "raster_core.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#include "coons/render/clipping.h"

namespace coons::render::detail {

void TriangleBins::TileRect(int t, int& x0, int& y0, int& x1, int& y1) const {
  const int tx = t % tilesX, ty = t / tilesX;
  x0 = std::max(0, tx * params.tileSize - params.apron);
  y0 = std::max(0, ty * params.tileSize - params.apron);
  x1 = std::min(params.width, (tx + 1) * params.tileSize + params.apron);
  y1 = std::min(params.height, (ty + 1) * params.tileSize + params.apron);
}

namespace {

// Builds one setup triangle from three projected vertices; returns false when culled or
// empty. `frontIsNegative`: a front face has negative screen area (y down) for CCW input.
bool Setup(const ScreenVertex in[3], CullMode cull, bool twoSided, const BinParams& p,
           std::uint32_t triIndex, SetupTri& T) {
  TriangleEdges e;
  const std::array<std::int32_t, 3> x = {in[0].x, in[1].x, in[2].x};
  const std::array<std::int32_t, 3> y = {in[0].y, in[1].y, in[2].y};
  if (!SetupTriangleEdges(x, y, p.width, p.height, e)) return false;
  // CCW seen from outside becomes clockwise on a y-down screen, i.e. negative area, which
  // SetupTriangleEdges reorients and reports as `swapped`.
  const bool back = !e.swapped;
  if (back && cull == CullMode::kBack && !twoSided) return false;
  if (e.minX > e.maxX || e.minY > e.maxY) return false;
  ScreenVertex v[3] = {in[0], in[1], in[2]};
  if (e.swapped) std::swap(v[1], v[2]);
  T.x = e.x;
  T.y = e.y;
  T.minX = e.minX;
  T.minY = e.minY;
  T.maxX = e.maxX;
  T.maxY = e.maxY;
  const double ox = e.x[0] / static_cast<double>(kSubpixelOne);
  const double oy = e.y[0] / static_cast<double>(kSubpixelOne);
  T.ox = static_cast<float>(ox);
  T.oy = static_cast<float>(oy);
  const double scale = static_cast<double>(kSubpixelOne) / static_cast<double>(e.area2);
  double ddx = 0.0, ddy = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double ai = e.edges[i].a * scale, bi = e.edges[i].b * scale;
    ddx += ai * v[i].d;
    ddy += bi * v[i].d;
    T.q[i][0] = static_cast<float>(i == 0 ? v[i].invW : 0.0);
    T.q[i][1] = static_cast<float>(ai * v[i].invW);
    T.q[i][2] = static_cast<float>(bi * v[i].invW);
    T.v[i] = v[i].ref;
  }
  T.d0 = static_cast<float>(v[0].d);
  T.ddx = static_cast<float>(ddx);
  T.ddy = static_cast<float>(ddy);
  T.bias =
      static_cast<float>(p.constantBias + p.slopeBias * std::max(std::abs(ddx), std::abs(ddy)));
  T.tri = triIndex;
  T.backFacing = back;
  return true;
}

ScreenVertex Project(const glm::dvec4& c, std::uint32_t ref, const BinParams& p) {
  const double invW = 1.0 / c.w;
  ScreenVertex s;
  s.x = SnapToFixed((c.x * invW * 0.5 + 0.5) * p.width);
  s.y = SnapToFixed((0.5 - c.y * invW * 0.5) * p.height);
  s.d = static_cast<float>(c.z * invW);
  s.invW = static_cast<float>(invW);
  s.ref = ref;
  return s;
}

void Bin(Chunk& chunk, std::uint32_t local, const SetupTri& T, const TriangleBins& b) {
  const int ts = b.params.tileSize, ap = b.params.apron;
  const int tx0 = std::max(0, (T.minX - ap) / ts), tx1 = std::min(b.tilesX - 1, (T.maxX + ap) / ts);
  const int ty0 = std::max(0, (T.minY - ap) / ts), ty1 = std::min(b.tilesY - 1, (T.maxY + ap) / ts);
  for (int ty = ty0; ty <= ty1; ++ty)
    for (int tx = tx0; tx <= tx1; ++tx) chunk.bins[ty * b.tilesX + tx].push_back(local);
}

}  // namespace

void BuildBins(const VertexStream& vs, const std::vector<std::array<std::uint32_t, 3>>& tris,
               const std::vector<std::uint32_t>& order, const std::vector<std::uint8_t>& twoSided,
               CullMode cull, const BinParams& params, TriangleBins& out) {
  out.params = params;
  out.tilesX = (params.width + params.tileSize - 1) / params.tileSize;
  out.tilesY = (params.height + params.tileSize - 1) / params.tileSize;
  out.attrCount = vs.attrCount;
  out.attrs = vs.attrs;
  const std::size_t n = order.size();
  const std::size_t nChunks = (n + kChunkTriangles - 1) / kChunkTriangles;
  // Reuse the previous frame's allocations (a Renderer keeps its bins between frames).
  out.chunks.resize(nChunks);
  const int tiles = out.tilesX * out.tilesY;
  const int K = vs.attrCount;
  // Project every vertex once (triangles share them); the projection of a vertex outside
  // the frustum is never used, its triangles go through the clipper.
  std::vector<ScreenVertex>& screen = out.projected;
  std::vector<std::uint8_t>& outcode = out.outcodes;
  screen.resize(vs.vertexCount);
  outcode.resize(vs.vertexCount);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vs.vertexCount, 4096), [&](const auto& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      // The codes of the float position, taken in doubles: a sum of two floats has the same
      // sign in either precision.
      const glm::dvec4 c(vs.clip[v]);
      outcode[v] = static_cast<std::uint8_t>(OutCode(c));
      if (outcode[v] == 0) screen[v] = Project(c, static_cast<std::uint32_t>(v), params);
    }
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nChunks, 1), [&](const auto& r) {
    for (std::size_t c = r.begin(); c != r.end(); ++c) {
      Chunk& chunk = out.chunks[c];
      chunk.tris.clear();
      chunk.clippedAttrs.clear();
      chunk.bins.resize(tiles);
      for (auto& bin : chunk.bins) bin.clear();
      const std::size_t b = c * kChunkTriangles, e = std::min(n, b + kChunkTriangles);
      chunk.tris.reserve(e - b);
      std::vector<ClipVertex> poly(3);
      for (std::size_t i = b; i < e; ++i) {
        const std::uint32_t t = order[i];
        const auto& tri = tris[t];
        const bool two = !twoSided.empty() && twoSided[t] != 0;
        const unsigned o0 = outcode[tri[0]], o1 = outcode[tri[1]], o2 = outcode[tri[2]];
        if (o0 & o1 & o2) continue;  // Entirely outside one plane.
        SetupTri T;
        if ((o0 | o1 | o2) == 0) {
          const ScreenVertex sv[3] = {screen[tri[0]], screen[tri[1]], screen[tri[2]]};
          if (Setup(sv, cull, two, params, t, T)) {
            chunk.tris.push_back(T);
            Bin(chunk, static_cast<std::uint32_t>(chunk.tris.size() - 1), T, out);
          }
          continue;
        }
        // Crosses a frustum plane: clip in homogeneous space, then fan-triangulate.
        for (int k = 0; k < 3; ++k) {
          poly[k].position = glm::dvec4(vs.clip[tri[k]]);
          const float* a = vs.attrs + static_cast<std::size_t>(tri[k]) * K;
          for (int j = 0; j < K; ++j) poly[k].attributes[j] = a[j];
        }
        std::vector<ClipVertex> clipped = ClipPolygonToFrustum(poly, K);
        if (clipped.size() < 3) continue;
        std::vector<ScreenVertex> sv(clipped.size());
        for (std::size_t k = 0; k < clipped.size(); ++k) {
          const std::uint32_t ref =
              static_cast<std::uint32_t>(chunk.clippedAttrs.size() / std::max(K, 1)) |
              kLocalVertexBit;
          if (K > 0) {
            for (int j = 0; j < K; ++j)
              chunk.clippedAttrs.push_back(static_cast<float>(clipped[k].attributes[j]));
          } else {
            chunk.clippedAttrs.push_back(0.0f);
          }
          sv[k] = Project(clipped[k].position, ref, params);
        }
        for (std::size_t k = 1; k + 1 < sv.size(); ++k) {
          const ScreenVertex f[3] = {sv[0], sv[k], sv[k + 1]};
          if (Setup(f, cull, two, params, t, T)) {
            chunk.tris.push_back(T);
            Bin(chunk, static_cast<std::uint32_t>(chunk.tris.size() - 1), T, out);
          }
        }
      }
    }
  });
}

}  // namespace coons::render::detail
