#include "coons/render/color.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace coons::render {

double LinearToSrgb(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

double SrgbToLinear(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

namespace {

// Thresholds t[k] = the smallest linear value whose code is k + 1: the code of v is the
// number of thresholds <= v. This equals round(255 * LinearToSrgb(v)) without a pow per
// pixel. Built on first use (a function-local constant, not a mutable global).
const std::array<float, 255>& Thresholds() {
  static const std::array<float, 255> t = [] {
    std::array<float, 255> r{};
    for (int k = 0; k < 255; ++k) {
      // Bisect on the code function itself so that the table agrees with it exactly.
      float lo = 0.0f, hi = 1.0f;
      for (int it = 0; it < 60; ++it) {
        const float mid = 0.5f * (lo + hi);
        const long code = std::lround(255.0 * LinearToSrgb(mid));
        if (code >= k + 1)
          hi = mid;
        else
          lo = mid;
      }
      r[k] = hi;
    }
    return r;
  }();
  return t;
}

std::uint8_t Linear8(float v) {
  return static_cast<std::uint8_t>(
      std::lround(255.0 * std::clamp(static_cast<double>(v), 0.0, 1.0)));
}

}  // namespace

namespace {

// For each of 4096 equal bins of [0, 1], the code at the bin's lower end; a bin that holds a
// threshold needs one comparison with it (bins are narrower than the gap between thresholds
// except where several fall in one bin, handled by the fallback search).
struct SrgbBins {
  std::array<std::uint8_t, 4097> code{};
  std::array<std::uint8_t, 4097> ambiguous{};
};

const SrgbBins& Bins() {
  static const SrgbBins b = [] {
    SrgbBins r;
    const auto& t = Thresholds();
    for (int i = 0; i <= 4096; ++i) {
      const float lo = i / 4096.0f, hi = (i + 1) / 4096.0f;
      const auto c = std::upper_bound(t.begin(), t.end(), lo) - t.begin();
      const auto d = std::upper_bound(t.begin(), t.end(), hi) - t.begin();
      r.code[i] = static_cast<std::uint8_t>(c);
      r.ambiguous[i] = c != d;
    }
    return r;
  }();
  return b;
}

}  // namespace

std::uint8_t EncodeSrgb8(float v) {
  if (!(v > 0.0f)) return 0;
  if (v >= 1.0f) return 255;
  const SrgbBins& b = Bins();
  const int i = static_cast<int>(v * 4096.0f);
  if (!b.ambiguous[i] && i / 4096.0f <= v && v < (i + 1) / 4096.0f) return b.code[i];
  const auto& t = Thresholds();
  return static_cast<std::uint8_t>(std::upper_bound(t.begin(), t.end(), v) - t.begin());
}

SrgbEncoder::SrgbEncoder() {
  const auto& t = Thresholds();
  for (int i = 0; i <= 4096; ++i) {
    // Bin i holds the floats v with static_cast<int>(v * 4096) == i; its code is constant
    // unless a threshold lies inside it (then the slow search decides).
    float lo = i / 4096.0f;
    while (lo > 0.0f && static_cast<int>(std::nextafter(lo, 0.0f) * 4096.0f) == i)
      lo = std::nextafter(lo, 0.0f);
    const float hi = (i + 1) / 4096.0f;
    const auto c = std::upper_bound(t.begin(), t.end(), lo) - t.begin();
    const auto d = std::upper_bound(t.begin(), t.end(), hi) - t.begin();
    code_[i] = static_cast<std::uint8_t>(c);
    ambiguous_[i] = c != d;
  }
}

std::uint8_t SrgbEncoder::Slow(float v) const { return EncodeSrgb8(v); }

kernel::Image ToSrgb8(const LinearImage& in) {
  kernel::Image out(in.width, in.height, 4);
  const SrgbEncoder enc;
  const std::size_t n = static_cast<std::size_t>(in.width) * in.height;
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) out.pixels[i * 4 + c] = enc(in.rgba[i * 4 + c]);
    out.pixels[i * 4 + 3] = Linear8(in.rgba[i * 4 + 3]);
  }
  return out;
}

kernel::Image16 ToSrgb16(const LinearImage& in) {
  kernel::Image16 out(in.width, in.height, 4);
  const std::size_t n = static_cast<std::size_t>(in.width) * in.height;
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 4; ++c) {
      const double v = c < 3 ? LinearToSrgb(in.rgba[i * 4 + c])
                             : std::clamp(static_cast<double>(in.rgba[i * 4 + 3]), 0.0, 1.0);
      out.pixels[i * 4 + c] = static_cast<std::uint16_t>(std::lround(65535.0 * v));
    }
  }
  return out;
}

kernel::Image ToLinear8(const LinearImage& in) {
  kernel::Image out(in.width, in.height, 4);
  for (std::size_t i = 0; i < in.rgba.size(); ++i) out.pixels[i] = Linear8(in.rgba[i]);
  return out;
}

}  // namespace coons::render
