#include "tile_pass.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

namespace coons::render::detail {
namespace {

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

}  // namespace

TilePass::TilePass(const Frame& f, const BinParams& bp, LinearImage* linearOut,
                   kernel::Image* srgbOut, std::vector<float>& pixelDepth)
    : f_(f),
      o_(*f.o),
      n_(f.n),
      apron_(bp.apron),
      lines_(o_.wireframe || o_.featureEdges),
      background_(o_.background),
      linearOut_(linearOut),
      srgbOut_(srgbOut),
      pixelDepth_(pixelDepth) {
  // Filter weights by sample offset from the pixel's first sample, in [-apron, n + apron).
  const int span = n_ + 2 * apron_;
  w1_.resize(span);
  for (int i = 0; i < span; ++i) {
    const int off = i - apron_;
    w1_[i] = FilterWeight(o_.filter, (off + 0.5f) / n_ - 0.5f, n_, off);
  }
  backgroundBytes_[0] = encode_(background_.x);
  backgroundBytes_[1] = encode_(background_.y);
  backgroundBytes_[2] = encode_(background_.z);
  backgroundBytes_[3] =
      static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(o_.background.w, 0.0, 1.0)));
}

void TilePass::Run(int t, TileScratch& sc) const {
  Tile tile;
  f_.opaque->TileRect(t, tile.x0, tile.y0, tile.x1, tile.y1);
  tile.index = t;
  tile.w = tile.x1 - tile.x0;
  const int tx = t % f_.opaque->tilesX, ty = t / f_.opaque->tilesX;
  tile.px0 = tx * kTilePixels;
  tile.py0 = ty * kTilePixels;
  tile.pxEnd = std::min(o_.width, (tx + 1) * kTilePixels);
  tile.pyEnd = std::min(o_.height, (ty + 1) * kTilePixels);
  if (!AnythingIn(t)) {
    // Nothing reaches this tile (or its apron): background only.
    FillBackground(tile);
    return;
  }
  const std::size_t samples = static_cast<std::size_t>(tile.w) * (tile.y1 - tile.y0);
  sc.depth.assign(samples, -1.0f);
  sc.ids.assign(samples, kNoPrimitive);
  sc.color.resize(samples);
  RasterizeOpaque(tile, sc.depth.data(), sc.ids.data());
  if (o_.antiAliasing == AntiAliasing::kMultisample && n_ > 1) {
    ShadePerPixel(tile, sc.ids.data(), sc.color.data());
  } else {
    ShadePerSample(tile, sc.ids.data(), sc.color.data());
  }
  BlendTransparent(tile, sc.depth.data(), sc.color.data());
  Resolve(tile, sc.depth.data(), sc.color.data());
}

bool TilePass::AnythingIn(int t) const {
  bool anything = false;
  for (const auto& c : f_.opaque->chunks) anything = anything || !c.bins[t].empty();
  for (const auto& c : f_.transparent->chunks) anything = anything || !c.bins[t].empty();
  return anything;
}

void TilePass::WriteLinear(int px, int py, const glm::vec4& v) const {
  float* out = linearOut_->At(px, py);
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
  out[3] = v.w;
}

void TilePass::FillBackground(const Tile& tile) const {
  for (int py = tile.py0; py < tile.pyEnd; ++py) {
    for (int px = tile.px0; px < tile.pxEnd; ++px) {
      if (lines_) pixelDepth_[static_cast<std::size_t>(py) * o_.width + px] = -1.0f;
      if (linearOut_) {
        WriteLinear(px, py, background_);
      } else {
        std::copy_n(backgroundBytes_, 4,
                    &srgbOut_->pixels[(static_cast<std::size_t>(py) * o_.width + px) * 4]);
      }
    }
  }
}

void TilePass::RasterizeOpaque(const Tile& tile, float* depth, std::uint32_t* ids) const {
  if (o_.visibility == Visibility::kPainter) {
    ForEachFragment(*f_.opaque, tile.index, tile.x0, tile.y0, tile.x1, tile.y1,
                    [&](int i, int, int, float d, std::uint32_t id) {
                      depth[i] = d;
                      ids[i] = id;
                    });
  } else {
    ForEachFragment(*f_.opaque, tile.index, tile.x0, tile.y0, tile.x1, tile.y1,
                    [&](int i, int, int, float d, std::uint32_t id) {
                      if (d > depth[i]) {
                        depth[i] = d;
                        ids[i] = id;
                      }
                    });
  }
}

void TilePass::ShadePerPixel(const Tile& tile, const std::uint32_t* ids, glm::vec4* color) const {
  const int n = n_, x0 = tile.x0, y0 = tile.y0, x1 = tile.x1, y1 = tile.y1, w = tile.w;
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
          if (id == kNoPrimitive) {
            color[i] = background_;
            continue;
          }
          int k = 0;
          while (k < cached && cacheId[k] != id) ++k;
          if (k == cached) {
            cacheId[k] = id;
            cacheColor[k] = ShadeSample(f_, *f_.opaque, id, cx, cy);
            cacheColor[k].w = 1.0f;
            ++cached;
          }
          color[i] = cacheColor[k];
        }
      }
    }
  }
}

void TilePass::ShadePerSample(const Tile& tile, const std::uint32_t* ids, glm::vec4* color) const {
  for (int sy = tile.y0; sy < tile.y1; ++sy) {
    for (int sx = tile.x0; sx < tile.x1; ++sx) {
      const int i = (sy - tile.y0) * tile.w + (sx - tile.x0);
      const std::uint32_t id = ids[i];
      if (id == kNoPrimitive) {
        color[i] = background_;
      } else {
        color[i] = ShadeSample(f_, *f_.opaque, id, sx + 0.5f, sy + 0.5f);
        color[i].w = 1.0f;
      }
    }
  }
}

void TilePass::BlendTransparent(const Tile& tile, const float* depth, glm::vec4* color) const {
  if (f_.transparent->chunks.empty()) return;
  ForEachFragment(*f_.transparent, tile.index, tile.x0, tile.y0, tile.x1, tile.y1,
                  [&](int i, int sx, int sy, float d, std::uint32_t id) {
                    if (o_.visibility == Visibility::kZBuffer && !(d > depth[i])) return;
                    const glm::vec4 c = ShadeSample(f_, *f_.transparent, id, sx + 0.5f, sy + 0.5f);
                    const float a = c.w;
                    color[i] = glm::vec4(glm::vec3(c) * a + glm::vec3(color[i]) * (1.0f - a),
                                         a + color[i].w * (1.0f - a));
                  });
}

glm::vec4 TilePass::Filtered(const Tile& tile, const glm::vec4* color, int px, int py) const {
  const int n = n_, x0 = tile.x0, y0 = tile.y0, x1 = tile.x1, y1 = tile.y1, w = tile.w;
  if (n == 1 && apron_ == 0) return color[(py - y0) * w + (px - x0)];  // one sample
  if (apron_ == 0) {
    // Box filter: the pixel's own n x n samples, all inside the tile.
    const float invSamples = 1.0f / static_cast<float>(n * n);
    glm::vec4 sum(0.0f);
    for (int sy = py * n; sy < py * n + n; ++sy) {
      const glm::vec4* row = &color[(sy - y0) * w + (px * n - x0)];
      for (int k = 0; k < n; ++k) sum += row[k];
    }
    return sum * invSamples;
  }
  glm::vec4 sum(0.0f);
  float wsum = 0.0f;
  const int sy0 = std::max(y0, py * n - apron_), sy1 = std::min(y1, py * n + n + apron_);
  const int sx0 = std::max(x0, px * n - apron_), sx1 = std::min(x1, px * n + n + apron_);
  for (int sy = sy0; sy < sy1; ++sy) {
    const float wy = w1_[sy - (py * n - apron_)];
    if (wy == 0.0f) continue;
    for (int sx = sx0; sx < sx1; ++sx) {
      const float ww = wy * w1_[sx - (px * n - apron_)];
      sum += ww * color[(sy - y0) * w + (sx - x0)];
      wsum += ww;
    }
  }
  return wsum > 0.0f ? sum / wsum : background_;
}

void TilePass::Resolve(const Tile& tile, const float* depth, const glm::vec4* color) const {
  const int n = n_;
  for (int py = tile.py0; py < tile.pyEnd; ++py) {
    for (int px = tile.px0; px < tile.pxEnd; ++px) {
      const glm::vec4 v = Filtered(tile, color, px, py);
      if (lines_) {
        float dmax = -1.0f;
        for (int sy = py * n; sy < py * n + n; ++sy)
          for (int sx = px * n; sx < px * n + n; ++sx)
            dmax = std::max(dmax, depth[(sy - tile.y0) * tile.w + (sx - tile.x0)]);
        pixelDepth_[static_cast<std::size_t>(py) * o_.width + px] = dmax;
      }
      if (linearOut_) {
        WriteLinear(px, py, v);
      } else {
        std::uint8_t* out = &srgbOut_->pixels[(static_cast<std::size_t>(py) * o_.width + px) * 4];
        out[0] = encode_(v.x);
        out[1] = encode_(v.y);
        out[2] = encode_(v.z);
        out[3] = v.w >= 1.0f ? 255
                             : static_cast<std::uint8_t>(std::lround(
                                   255.0 * std::clamp(static_cast<double>(v.w), 0.0, 1.0)));
      }
    }
  }
}

void RunTiles(const TilePass& pass, int tiles, const RenderOptions& o,
              tbb::enumerable_thread_specific<TileScratch>& scratch) {
  std::atomic<int> done{0};
  std::mutex progressMutex;
  int reported = 0;
  tbb::parallel_for(0, tiles, [&](int t) {
    pass.Run(t, scratch.local());
    const int finished = ++done;
    if (o.progress) {
      std::lock_guard<std::mutex> lock(progressMutex);
      if (finished > reported) {
        reported = finished;
        o.progress(static_cast<double>(reported) / tiles);
      }
    }
  });
}

}  // namespace coons::render::detail
