#pragma once
// A plain interleaved pixel buffer, shared by the renderer (which fills it) and io (which
// encodes it), so that neither depends on the other.

#include <cstdint>
#include <vector>

namespace coons::kernel {

/// 8-bit-per-channel image, rows top to bottom, channels interleaved (1 = grey, 3 = RGB,
/// 4 = RGBA). Values are sRGB-encoded unless a producer documents otherwise.
struct Image {
  int width = 0;
  int height = 0;
  int channels = 4;
  std::vector<std::uint8_t> pixels;  ///< width * height * channels bytes.

  Image() = default;
  Image(int w, int h, int c)
      : width(w), height(h), channels(c), pixels(static_cast<std::size_t>(w) * h * c, 0) {}

  std::uint8_t& At(int x, int y, int c) {
    return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
  std::uint8_t At(int x, int y, int c) const {
    return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
};

/// 16-bit-per-channel image, same layout as Image (for 16-bit PNG and exact test dumps).
struct Image16 {
  int width = 0;
  int height = 0;
  int channels = 4;
  std::vector<std::uint16_t> pixels;

  Image16() = default;
  Image16(int w, int h, int c)
      : width(w), height(h), channels(c), pixels(static_cast<std::size_t>(w) * h * c, 0) {}
};

}  // namespace coons::kernel
