#pragma once
// Light sources: directional, point and spot, each with a colour and optional shadows.

#include "coons/kernel/math.h"
#include "coons/kernel/result.h"

namespace coons::render {

enum class LightType { kDirectional, kPoint, kSpot };

/// A light. Colours are linear RGB. The radiance reaching a point is
/// color * intensity * attenuation * spot factor.
struct Light {
  LightType type = LightType::kDirectional;
  kernel::Vec3 color{1.0, 1.0, 1.0};
  double intensity = 1.0;
  /// Point and spot lights: position in world space.
  kernel::Vec3 position{0.0, 0.0, 10.0};
  /// Directional and spot lights: the direction the light travels (any non-zero length).
  kernel::Vec3 direction{0.0, 0.0, -1.0};
  /// Spot lights: full intensity inside `spotInnerDegrees` of the axis, smooth fall-off to
  /// zero at `spotOuterDegrees` (0 < inner <= outer < 90).
  double spotInnerDegrees = 20.0;
  double spotOuterDegrees = 30.0;
  /// Point and spot lights: attenuation 1 / (c + l d + q d^2) with (c, l, q) here.
  kernel::Vec3 attenuation{1.0, 0.0, 0.0};
  /// Whether the light casts shadows (when RenderOptions::shadows is on).
  bool castsShadows = true;
};

/// A directional light travelling along `direction`.
inline Light DirectionalLight(const kernel::Vec3& direction, const kernel::Vec3& color = {1, 1, 1},
                              double intensity = 1.0) {
  Light l;
  l.type = LightType::kDirectional;
  l.direction = direction;
  l.color = color;
  l.intensity = intensity;
  return l;
}

/// Checks finiteness, non-zero direction, spot angles and attenuation (c, l, q >= 0, not all
/// zero). Errors: kInvalidArgument naming the field and the value.
Status ValidateLight(const Light& light);

}  // namespace coons::render
