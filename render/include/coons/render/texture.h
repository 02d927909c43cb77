#pragma once
// 2D textures with mipmaps, wrap modes and bilinear / trilinear filtering, procedural
// checker and noise textures, and the two-part (S and O) mapping that generates UVs.

#include <cstdint>
#include <vector>

#include "coons/kernel/image.h"
#include "coons/kernel/math.h"
#include "coons/kernel/result.h"

namespace coons::render {

enum class WrapMode { kRepeat, kClamp, kMirror };
enum class TextureFilter { kNearest, kBilinear, kTrilinear };

/// An RGBA texture in linear colour with its full mip chain (each level half the previous,
/// box-filtered, down to 1x1). Immutable once built; share as shared_ptr<const Texture>.
class Texture {
 public:
  /// Builds from an 8-bit image (1-4 channels, sRGB-encoded; grey is replicated, missing
  /// alpha is 1). Errors: kInvalidArgument for an empty image or a buffer of the wrong size.
  static Result<Texture> FromImage(const kernel::Image& image, WrapMode wrap = WrapMode::kRepeat,
                                   TextureFilter filter = TextureFilter::kTrilinear);
  /// A `size` x `size` checkerboard of `cells` x `cells` squares alternating a and b (linear).
  /// Errors: kInvalidArgument when size < 1 or cells < 1 or cells > size.
  static Result<Texture> Checker(int size, int cells, const kernel::Vec3& a, const kernel::Vec3& b);
  /// Tileable value noise (grey, in [0, 1]) of `size` x `size` texels with `octaves`
  /// octaves starting at a `baseCells`-cell lattice, from a deterministic `seed`.
  /// Errors: kInvalidArgument when size < 2, baseCells < 1 or octaves outside [1, 8].
  static Result<Texture> Noise(int size, int baseCells, int octaves, std::uint32_t seed);

  int Width() const { return levels_.front().width; }
  int Height() const { return levels_.front().height; }
  int LevelCount() const { return static_cast<int>(levels_.size()); }
  WrapMode Wrap() const { return wrap_; }
  TextureFilter Filter() const { return filter_; }

  /// The mip level (fractional, >= 0, clamped to the last level) for screen-space UV
  /// derivatives (in UV units per pixel): log2 of the larger footprint side in texels.
  double MipLevel(const kernel::Vec2& dUVdx, const kernel::Vec2& dUVdy) const;
  /// Filtered RGBA at `uv` (texel centres at (i + 0.5) / width), using the texture's filter;
  /// `level` is used only by trilinear filtering.
  kernel::Vec4 Sample(const kernel::Vec2& uv, double level = 0.0) const;
  /// Nearest-texel fetch at integer coordinates of a level, wrap applied.
  kernel::Vec4 Texel(int level, int x, int y) const;

 private:
  struct Level {
    int width = 0, height = 0;
    std::vector<float> rgba;
  };
  kernel::Vec4 Bilinear(int level, const kernel::Vec2& uv) const;
  static Texture FromLevel0(Level level0, WrapMode wrap, TextureFilter filter);
  std::vector<Level> levels_;
  WrapMode wrap_ = WrapMode::kRepeat;
  TextureFilter filter_ = TextureFilter::kTrilinear;
};

/// The S-mapping's intermediate surface.
enum class UvSurface {
  kMesh,         ///< Per-vertex UVs given with the object (SceneObject::uvs).
  kPlanar,       ///< u, v = coordinates in the plane spanned by `uAxis` and `vAxis`.
  kCylindrical,  ///< u = angle about `axis` / 2pi, v = height along axis / scale.
  kSpherical,    ///< u = longitude / 2pi, v = latitude / pi + 0.5 about `axis`.
};
/// The O-mapping: how an object point finds its point on the intermediate surface.
enum class UvProjection {
  kSurfaceNormal,   ///< Along the intermediate surface's normal (orthogonal projection).
  kObjectCentroid,  ///< Along the ray from `origin` through the point.
};

/// Two-part texture mapping in object space (before the object transform).
struct UvMapping {
  UvSurface surface = UvSurface::kPlanar;
  UvProjection projection = UvProjection::kSurfaceNormal;
  kernel::Vec3 origin{0.0, 0.0, 0.0};
  kernel::Vec3 axis{0.0, 0.0, 1.0};   ///< Cylinder/sphere axis (unit length not required).
  kernel::Vec3 uAxis{1.0, 0.0, 0.0};  ///< Planar: world vector that maps to u = 1.
  kernel::Vec3 vAxis{0.0, 1.0, 0.0};  ///< Planar: world vector that maps to v = 1.
  double scale = 1.0;                 ///< Cylindrical: world length per unit of v.
};

/// UV of object-space point `p` under `mapping` (not defined for kMesh: returns (0, 0)).
/// kObjectCentroid first moves `p` to the unit sphere about the origin (for planar, it
/// divides by the distance to the origin), so that the texture follows rays from the origin.
kernel::Vec2 MapUv(const UvMapping& mapping, const kernel::Vec3& p);

}  // namespace coons::render
