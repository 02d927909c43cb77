#pragma once
// Math vocabulary of the kernel: GLM double-precision vectors and degree-exact trigonometry.

#include <glm/glm.hpp>

namespace coons::kernel {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;
using Mat3 = glm::dmat3;
using Mat4 = glm::dmat4;

inline constexpr double kPi = 3.14159265358979323846;

/// sin of an angle in degrees, exact (0, ±0.5, ±√2/2, ±√3/2, ±1) at multiples of 30° and 45°,
/// as OpenSCAD computes it, so that rotate(90) and circle vertices match OpenSCAD bit for bit.
/// Returns NaN for non-finite input.
double SinDegrees(double degrees);

/// cos of an angle in degrees, exact at multiples of 30° and 45° (see SinDegrees).
double CosDegrees(double degrees);

}  // namespace coons::kernel
