#include "coons/render/texture.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "coons/render/color.h"

namespace coons::render {
namespace {

int WrapCoord(int i, int n, WrapMode mode) {
  switch (mode) {
    case WrapMode::kClamp:
      return std::clamp(i, 0, n - 1);
    case WrapMode::kMirror: {
      const int period = 2 * n;
      int m = i % period;
      if (m < 0) m += period;
      return m < n ? m : period - 1 - m;
    }
    case WrapMode::kRepeat:
    default: {
      int m = i % n;
      return m < 0 ? m + n : m;
    }
  }
}

std::uint32_t Hash(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
  std::uint32_t h = x * 374761393u + y * 668265263u + seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return h ^ (h >> 16);
}

}  // namespace

Texture Texture::FromLevel0(Level level0, WrapMode wrap, TextureFilter filter) {
  Texture t;
  t.wrap_ = wrap;
  t.filter_ = filter;
  t.levels_.push_back(std::move(level0));
  // Box-filtered mip chain; odd sizes take the clamped neighbour.
  while (t.levels_.back().width > 1 || t.levels_.back().height > 1) {
    const Level& p = t.levels_.back();
    Level l;
    l.width = std::max(1, p.width / 2);
    l.height = std::max(1, p.height / 2);
    l.rgba.resize(static_cast<std::size_t>(l.width) * l.height * 4);
    for (int y = 0; y < l.height; ++y) {
      for (int x = 0; x < l.width; ++x) {
        for (int c = 0; c < 4; ++c) {
          float s = 0.0f;
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
              const int sx = std::min(2 * x + dx, p.width - 1),
                        sy = std::min(2 * y + dy, p.height - 1);
              s += p.rgba[(static_cast<std::size_t>(sy) * p.width + sx) * 4 + c];
            }
          l.rgba[(static_cast<std::size_t>(y) * l.width + x) * 4 + c] = 0.25f * s;
        }
      }
    }
    t.levels_.push_back(std::move(l));
  }
  return t;
}

Result<Texture> Texture::FromImage(const kernel::Image& image, WrapMode wrap,
                                   TextureFilter filter) {
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
      image.pixels.size() !=
          static_cast<std::size_t>(image.width) * image.height * image.channels) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "texture image " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + "x" + std::to_string(image.channels) +
                         " is empty or its pixel buffer has the wrong size");
  }
  Level l;
  l.width = image.width;
  l.height = image.height;
  l.rgba.resize(static_cast<std::size_t>(l.width) * l.height * 4);
  const int ch = image.channels;
  for (int y = 0; y < l.height; ++y) {
    for (int x = 0; x < l.width; ++x) {
      float* d = &l.rgba[(static_cast<std::size_t>(y) * l.width + x) * 4];
      const int colourCh = ch <= 2 ? 1 : 3;
      for (int c = 0; c < 3; ++c) {
        d[c] = static_cast<float>(SrgbToLinear(image.At(x, y, colourCh == 1 ? 0 : c) / 255.0));
      }
      d[3] = (ch == 2 || ch == 4) ? image.At(x, y, ch - 1) / 255.0f : 1.0f;
    }
  }
  return FromLevel0(std::move(l), wrap, filter);
}

Result<Texture> Texture::Checker(int size, int cells, const kernel::Vec3& a,
                                 const kernel::Vec3& b) {
  if (size < 1 || cells < 1 || cells > size) {
    return MakeError(ErrorCode::kInvalidArgument, "checker texture: size (" + std::to_string(size) +
                                                      ") and cells (" + std::to_string(cells) +
                                                      ") must satisfy 1 <= cells <= size");
  }
  Level l;
  l.width = l.height = size;
  l.rgba.resize(static_cast<std::size_t>(size) * size * 4);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool odd = ((x * cells / size) + (y * cells / size)) % 2 == 1;
      const kernel::Vec3& c = odd ? b : a;
      float* d = &l.rgba[(static_cast<std::size_t>(y) * size + x) * 4];
      d[0] = static_cast<float>(c.x);
      d[1] = static_cast<float>(c.y);
      d[2] = static_cast<float>(c.z);
      d[3] = 1.0f;
    }
  return FromLevel0(std::move(l), WrapMode::kRepeat, TextureFilter::kTrilinear);
}

Result<Texture> Texture::Noise(int size, int baseCells, int octaves, std::uint32_t seed) {
  if (size < 2 || baseCells < 1 || octaves < 1 || octaves > 8) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "noise texture: size (" + std::to_string(size) +
                         ") must be >= 2, baseCells (" + std::to_string(baseCells) +
                         ") >= 1, octaves (" + std::to_string(octaves) + ") in [1, 8]");
  }
  Level l;
  l.width = l.height = size;
  l.rgba.resize(static_cast<std::size_t>(size) * size * 4);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      double v = 0.0, amp = 0.5, total = 0.0;
      int cells = baseCells;
      for (int o = 0; o < octaves; ++o, cells *= 2, amp *= 0.5) {
        const double fx = (x + 0.5) * cells / size, fy = (y + 0.5) * cells / size;
        const int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
        const double tx = fx - ix, ty = fy - iy;
        const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
        auto lattice = [&](int i, int j) {
          return (Hash(static_cast<std::uint32_t>(i % cells), static_cast<std::uint32_t>(j % cells),
                       seed + o) &
                  0xFFFF) /
                 65535.0;
        };
        const double a = lattice(ix, iy), b = lattice(ix + 1, iy), c = lattice(ix, iy + 1),
                     d = lattice(ix + 1, iy + 1);
        v += amp * ((a * (1 - sx) + b * sx) * (1 - sy) + (c * (1 - sx) + d * sx) * sy);
        total += amp;
      }
      float* d = &l.rgba[(static_cast<std::size_t>(y) * size + x) * 4];
      d[0] = d[1] = d[2] = static_cast<float>(v / total);
      d[3] = 1.0f;
    }
  return FromLevel0(std::move(l), WrapMode::kRepeat, TextureFilter::kTrilinear);
}

double Texture::MipLevel(const kernel::Vec2& dx, const kernel::Vec2& dy) const {
  const double w = Width(), h = Height();
  const double lx = std::hypot(dx.x * w, dx.y * h), ly = std::hypot(dy.x * w, dy.y * h);
  const double rho = std::max(lx, ly);
  if (!(rho > 1.0)) return 0.0;
  return std::min(std::log2(rho), static_cast<double>(LevelCount() - 1));
}

kernel::Vec4 Texture::Texel(int level, int x, int y) const {
  const Level& l = levels_[std::clamp(level, 0, LevelCount() - 1)];
  x = WrapCoord(x, l.width, wrap_);
  y = WrapCoord(y, l.height, wrap_);
  const float* d = &l.rgba[(static_cast<std::size_t>(y) * l.width + x) * 4];
  return {d[0], d[1], d[2], d[3]};
}

kernel::Vec4 Texture::Bilinear(int level, const kernel::Vec2& uv) const {
  const Level& l = levels_[level];
  const double fx = uv.x * l.width - 0.5, fy = uv.y * l.height - 0.5;
  const double x0 = std::floor(fx), y0 = std::floor(fy);
  const double tx = fx - x0, ty = fy - y0;
  const int ix = static_cast<int>(x0), iy = static_cast<int>(y0);
  return (Texel(level, ix, iy) * (1 - tx) + Texel(level, ix + 1, iy) * tx) * (1 - ty) +
         (Texel(level, ix, iy + 1) * (1 - tx) + Texel(level, ix + 1, iy + 1) * tx) * ty;
}

kernel::Vec4 Texture::Sample(const kernel::Vec2& uv, double level) const {
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return Texel(0, 0, 0);
  switch (filter_) {
    case TextureFilter::kNearest: {
      const Level& l = levels_[0];
      return Texel(0, static_cast<int>(std::floor(uv.x * l.width)),
                   static_cast<int>(std::floor(uv.y * l.height)));
    }
    case TextureFilter::kBilinear:
      return Bilinear(0, uv);
    case TextureFilter::kTrilinear:
    default: {
      level = std::clamp(level, 0.0, static_cast<double>(LevelCount() - 1));
      const int l0 = static_cast<int>(std::floor(level));
      const int l1 = std::min(l0 + 1, LevelCount() - 1);
      const double t = level - l0;
      const kernel::Vec4 a = Bilinear(l0, uv);
      return t > 0.0 ? a * (1 - t) + Bilinear(l1, uv) * t : a;
    }
  }
}

kernel::Vec2 MapUv(const UvMapping& m, const kernel::Vec3& point) {
  kernel::Vec3 p = point - m.origin;
  if (m.projection == UvProjection::kObjectCentroid) {
    const double len = glm::length(p);
    if (len > 0.0) p /= len;
  }
  const double axisLen = glm::length(m.axis);
  const kernel::Vec3 axis = axisLen > 0.0 ? m.axis / axisLen : kernel::Vec3(0, 0, 1);
  // An orthonormal frame (e1, e2, axis) for the cylinder and the sphere.
  kernel::Vec3 e1 =
      glm::cross(axis, std::abs(axis.x) < 0.9 ? kernel::Vec3(1, 0, 0) : kernel::Vec3(0, 1, 0));
  e1 = glm::normalize(e1);
  const kernel::Vec3 e2 = glm::cross(axis, e1);
  switch (m.surface) {
    case UvSurface::kPlanar: {
      const double uu = glm::dot(m.uAxis, m.uAxis), vv = glm::dot(m.vAxis, m.vAxis);
      return {uu > 0 ? glm::dot(p, m.uAxis) / uu : 0.0, vv > 0 ? glm::dot(p, m.vAxis) / vv : 0.0};
    }
    case UvSurface::kCylindrical: {
      const double a = std::atan2(glm::dot(p, e2), glm::dot(p, e1));
      return {a / (2 * kernel::kPi) + 0.5, glm::dot(p, axis) / (m.scale != 0 ? m.scale : 1.0)};
    }
    case UvSurface::kSpherical: {
      const double a = std::atan2(glm::dot(p, e2), glm::dot(p, e1));
      const double len = glm::length(p);
      const double lat = len > 0 ? std::asin(std::clamp(glm::dot(p, axis) / len, -1.0, 1.0)) : 0.0;
      return {a / (2 * kernel::kPi) + 0.5, lat / kernel::kPi + 0.5};
    }
    case UvSurface::kMesh:
    default:
      return {0.0, 0.0};
  }
}

}  // namespace coons::render
