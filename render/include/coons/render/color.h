#pragma once
// Linear-light images and sRGB encoding.

#include <cstdint>
#include <vector>

#include "coons/kernel/image.h"

namespace coons::render {

/// A float RGBA image in linear light, rows top to bottom (the renderer's raw output, for
/// tests and exact dumps).
struct LinearImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  ///< width * height * 4 values.

  LinearImage() = default;
  LinearImage(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4) {}
  float* At(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const float* At(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

/// sRGB transfer function and its inverse on [0, 1] (inputs are clamped).
double LinearToSrgb(double linear);
double SrgbToLinear(double encoded);

/// The 8-bit sRGB code of a linear value: round(255 * LinearToSrgb(clamp(v))) exactly.
std::uint8_t EncodeSrgb8(float linear);

/// A table-driven encoder that returns exactly EncodeSrgb8(v), for inner loops.
class SrgbEncoder {
 public:
  SrgbEncoder();
  std::uint8_t operator()(float v) const {
    if (!(v > 0.0f)) return 0;
    if (v >= 1.0f) return 255;
    const int i = static_cast<int>(v * 4096.0f);
    return ambiguous_[i] ? Slow(v) : code_[i];
  }

 private:
  std::uint8_t Slow(float v) const;
  std::uint8_t code_[4097];
  bool ambiguous_[4097];
};

/// 8-bit sRGB RGBA image (alpha is linear, as PNG expects).
kernel::Image ToSrgb8(const LinearImage& image);
/// 16-bit sRGB RGBA image.
kernel::Image16 ToSrgb16(const LinearImage& image);
/// 8-bit image of the values without the transfer function (round(255 * clamp(v))), for
/// tests that check lighting values directly.
kernel::Image ToLinear8(const LinearImage& image);

}  // namespace coons::render
