#pragma once
// Private: triangle setup, binning into tiles and the per-tile fragment loop.

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "coons/render/rasterizer.h"

namespace coons::render::detail {

inline constexpr std::uint32_t kNoPrimitive = 0xFFFFFFFFu;
inline constexpr std::uint32_t kLocalVertexBit = 0x80000000u;
inline constexpr int kChunkTriangles = 16384;  // Input triangles per setup chunk.
inline constexpr int kLocalIdBits = 20;        // Setup triangles per chunk < 2^20.

/// A triangle after clipping, projection and orientation, with its interpolation planes
/// relative to vertex 0 (ox, oy in sample units).
struct SetupTri {
  std::array<std::int32_t, 3> x, y;  // Snapped, oriented (edge functions recomputed per tile).
  int minX, minY, maxX, maxY;
  float ox, oy;
  float d0, ddx, ddy;  // Reversed depth plane.
  float bias;          // Subtracted from depth when written (shadow maps).
  float q[3][3];       // Perspective-correct weights q_i = q[i][0] + q[i][1] dx + q[i][2] dy.
  std::array<std::uint32_t, 3> v;  // Vertex refs; kLocalVertexBit = chunk-local clipped vertex.
  std::uint32_t tri;               // Input triangle index.
  bool backFacing;
};

/// A vertex projected and snapped to fixed point.
struct ScreenVertex {
  std::int32_t x, y;  // Snapped sample-space position.
  float d, invW;
  std::uint32_t ref;
};

struct Chunk {
  std::vector<SetupTri> tris;
  std::vector<float> clippedAttrs;               // attrCount floats per clipped vertex.
  std::vector<std::vector<std::uint32_t>> bins;  // Per tile: local triangle indices in order.
};

/// Vertex data of one pass: clip-space positions and attributes.
struct VertexStream {
  std::size_t vertexCount = 0;
  const glm::vec4* clip = nullptr;
  const float* attrs = nullptr;
  int attrCount = 0;
};

enum class CullMode { kBack, kNone };

struct BinParams {
  int width = 0, height = 0;  // Samples.
  int tileSize = 64;          // Samples per tile side (core).
  int apron = 0;              // Extra samples around each tile that it also rasterizes.
  float slopeBias = 0.0f, constantBias = 0.0f;  // Shadow-map depth bias (0 for views).
};

/// Setup triangles binned into tiles, in input order within each tile.
struct TriangleBins {
  BinParams params;
  int tilesX = 0, tilesY = 0;
  std::vector<Chunk> chunks;
  std::vector<ScreenVertex> projected;  // Per input vertex (reused between frames).
  std::vector<std::uint8_t> outcodes;
  int attrCount = 0;
  const float* attrs = nullptr;

  const SetupTri& Tri(std::uint32_t id) const {
    return chunks[id >> kLocalIdBits].tris[id & ((1u << kLocalIdBits) - 1)];
  }
  const float* Attr(std::uint32_t id, std::uint32_t ref) const {
    if (ref & kLocalVertexBit) {
      return &chunks[id >> kLocalIdBits].clippedAttrs[(ref & ~kLocalVertexBit) * attrCount];
    }
    return attrs + static_cast<std::size_t>(ref) * attrCount;
  }
  /// The sample rectangle of tile t including its apron, clamped to the image: [x0,x1) x [y0,y1).
  void TileRect(int t, int& x0, int& y0, int& x1, int& y1) const;
};

/// Sets up and bins `order` (indices into `tris`) in that order. `twoSided[t]` (may be empty)
/// disables culling per triangle. Runs in parallel over fixed chunks; the result does not
/// depend on the thread count.
void BuildBins(const VertexStream& vs, const std::vector<std::array<std::uint32_t, 3>>& tris,
               const std::vector<std::uint32_t>& order, const std::vector<std::uint8_t>& twoSided,
               CullMode cull, const BinParams& params, TriangleBins& out);

/// Calls f(index, sx, sy, depth, id) for each sample of the tile rect [x0,x1)x[y0,y1) covered
/// by each binned triangle of tile t, triangle by triangle in bin order. `index` is
/// (sy - y0) * (x1 - x0) + (sx - x0); depth already has the triangle's bias subtracted.
template <typename F>
void ForEachFragment(const TriangleBins& bins, int t, int x0, int y0, int x1, int y1, F&& f) {
  const int stride = x1 - x0;
  for (std::size_t c = 0; c < bins.chunks.size(); ++c) {
    const Chunk& chunk = bins.chunks[c];
    for (std::uint32_t local : chunk.bins[t]) {
      const SetupTri& T = chunk.tris[local];
      const std::uint32_t id = (static_cast<std::uint32_t>(c) << kLocalIdBits) | local;
      const int bx0 = std::max(T.minX, x0), bx1 = std::min(T.maxX, x1 - 1);
      const int by0 = std::max(T.minY, y0), by1 = std::min(T.maxY, y1 - 1);
      if (bx0 > bx1 || by0 > by1) continue;
      const std::int64_t px0 = SampleCenterFixed(bx0);
      const std::array<EdgeFunction, 3> E = EdgeFunctions(T.x, T.y);
      const std::int64_t sa0 = E[0].a * kSubpixelOne, sa1 = E[1].a * kSubpixelOne,
                         sa2 = E[2].a * kSubpixelOne;
      const float fx0 = static_cast<float>(bx0) + 0.5f - T.ox;
      for (int sy = by0; sy <= by1; ++sy) {
        const std::int64_t py = SampleCenterFixed(sy);
        std::int64_t e0 = E[0].At(px0, py), e1 = E[1].At(px0, py), e2 = E[2].At(px0, py);
        const float fy = static_cast<float>(sy) + 0.5f - T.oy;
        float d = T.d0 + T.ddx * fx0 + T.ddy * fy - T.bias;
        int idx = (sy - y0) * stride + (bx0 - x0);
        bool entered = false;
        for (int sx = bx0; sx <= bx1; ++sx, ++idx) {
          if ((e0 | e1 | e2) >= 0) {
            entered = true;
            f(idx, sx, sy, d, id);
          } else if (entered) {
            break;  // Convex: once out after being in, the row is done.
          }
          e0 += sa0;
          e1 += sa1;
          e2 += sa2;
          d += T.ddx;
        }
      }
    }
  }
}

/// Perspective-correct barycentric weights of sample-space point (px, py) (absolute).
inline void Weights(const SetupTri& T, float px, float py, float w[3]) {
  const float dx = px - T.ox, dy = py - T.oy;
  float s = 0.0f;
  for (int i = 0; i < 3; ++i) {
    w[i] = T.q[i][0] + T.q[i][1] * dx + T.q[i][2] * dy;
    s += w[i];
  }
  const float inv = s != 0.0f ? 1.0f / s : 0.0f;
  for (int i = 0; i < 3; ++i) w[i] *= inv;
}

}  // namespace coons::render::detail
