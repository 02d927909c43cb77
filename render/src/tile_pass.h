#pragma once
// Private: the work of one tile of the main pass: rasterize the opaque triangles, shade the
// visible samples, blend the transparent triangles over them, resolve and write the pixels.

#include <tbb/enumerable_thread_specific.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "coons/kernel/image.h"
#include "coons/render/color.h"
#include "coons/render/render_options.h"
#include "raster_core.h"
#include "sample_shading.h"

namespace coons::render::detail {

/// Pixels per tile side (a tile holds kTilePixels * ssaa samples per side, plus its apron).
inline constexpr int kTilePixels = 64;

/// A thread's working memory for the samples of one tile.
struct TileScratch {
  std::vector<float> depth;
  std::vector<std::uint32_t> ids;
  std::vector<glm::vec4> color;
};

/// The per-tile work of a frame whose triangles are binned (f.opaque, f.transparent). Tiles
/// write disjoint pixels, so one pass serves all of them in parallel.
class TilePass {
 public:
  /// Writes into `linearOut` when not null, else into `srgbOut`; with lines to draw
  /// (wireframe or feature edges) also the depth of each pixel into `pixelDepth`, which must
  /// then hold width * height values.
  TilePass(const Frame& f, const BinParams& bp, LinearImage* linearOut, kernel::Image* srgbOut,
           std::vector<float>& pixelDepth);
  /// Renders tile t of the bins (TriangleBins::TileRect), with `sc` as working memory.
  void Run(int t, TileScratch& sc) const;

 private:
  // A tile's samples [x0, x1) x [y0, y1) (apron included, row stride w) and its own pixels
  // [px0, pxEnd) x [py0, pyEnd).
  struct Tile {
    int index, x0, y0, x1, y1, w;
    int px0, py0, pxEnd, pyEnd;
  };

  bool AnythingIn(int t) const;
  void WriteLinear(int px, int py, const glm::vec4& v) const;
  void FillBackground(const Tile& tile) const;
  // The nearest opaque primitive of each sample (in painter's mode, the last drawn).
  void RasterizeOpaque(const Tile& tile, float* depth, std::uint32_t* ids) const;
  // Multisampling: each primitive is shaded once per pixel, at the pixel centre.
  void ShadePerPixel(const Tile& tile, const std::uint32_t* ids, glm::vec4* color) const;
  void ShadePerSample(const Tile& tile, const std::uint32_t* ids, glm::vec4* color) const;
  // Transparent triangles, back to front, over the opaque result (no depth writes).
  void BlendTransparent(const Tile& tile, const float* depth, glm::vec4* color) const;
  // The filtered colour of pixel (px, py) from the tile's samples.
  glm::vec4 Filtered(const Tile& tile, const glm::vec4* color, int px, int py) const;
  // Resolves the tile's own pixels into the output, and their depth for the line overlay.
  void Resolve(const Tile& tile, const float* depth, const glm::vec4* color) const;

  const Frame& f_;
  const RenderOptions& o_;
  const int n_, apron_;
  const bool lines_;
  const glm::vec4 background_;
  const SrgbEncoder encode_;
  std::uint8_t backgroundBytes_[4];
  std::vector<float> w1_;
  LinearImage* linearOut_;
  kernel::Image* srgbOut_;
  std::vector<float>& pixelDepth_;
};

/// Runs `pass` over tiles 0..tiles-1 in parallel, reporting the fraction of tiles done to
/// o.progress (when set) in increasing order.
void RunTiles(const TilePass& pass, int tiles, const RenderOptions& o,
              tbb::enumerable_thread_specific<TileScratch>& scratch);

}  // namespace coons::render::detail
