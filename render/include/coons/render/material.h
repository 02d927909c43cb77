#pragma once
// Surface materials: Blinn-Phong coefficients, opacity, two-sidedness and textures.

#include <memory>
#include <optional>

#include "coons/kernel/math.h"
#include "coons/kernel/result.h"
#include "coons/render/texture.h"

namespace coons::render {

/// A Blinn-Phong material. Colours are linear RGB in [0, 1] (convert sRGB inputs with
/// SrgbToLinear). The reflected radiance is
///   emissive + ambient * baseColor * sceneAmbient
///   + sum over lights of  L * (diffuse * baseColor * max(N.L, 0) + specular * specularColor *
///     max(N.H, 0)^shininess)            (the specular term only where N.L > 0).
struct Material {
  kernel::Vec3 baseColor{0.8, 0.8, 0.8};
  kernel::Vec3 specularColor{1.0, 1.0, 1.0};
  kernel::Vec3 emissive{0.0, 0.0, 0.0};
  double ambient = 1.0;
  double diffuse = 1.0;
  double specular = 0.0;
  double shininess = 32.0;
  /// 1 = opaque; below 1 the surface is blended over what lies behind it.
  double opacity = 1.0;
  /// Two-sided surfaces are not back-face culled; their back faces are lit with the
  /// reversed normal.
  bool twoSided = false;
  /// Optional colour texture (multiplies baseColor) and height map for bump mapping.
  std::shared_ptr<const Texture> texture;
  std::shared_ptr<const Texture> bumpMap;
  /// Bump height scale in world units per unit of height-map value.
  double bumpScale = 0.05;
  /// How texture coordinates are obtained when a texture is used.
  UvMapping uvMapping;
};

/// Checks ranges (colours finite and >= 0, coefficients >= 0, shininess >= 1, opacity in
/// [0, 1]). Errors: kInvalidArgument naming the field and the value.
Status ValidateMaterial(const Material& material);

}  // namespace coons::render
