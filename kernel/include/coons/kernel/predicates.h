#pragma once
// Exact geometric predicates on double coordinates.
//
// Each predicate returns the exact sign of a polynomial in its (finite double) inputs, as if
// evaluated in real arithmetic: never a rounding artefact. Evaluation is adaptive:
//  1. a floating-point evaluation with a semi-static error bound (the permanent of the
//     determinant times a constant, plus a term for underflow); if |value| exceeds the bound,
//     its sign is the exact sign (nearly every call ends here, at the cost of a few flops);
//  2. otherwise an exact evaluation by floating-point expansion arithmetic (error-free
//     TwoSum / TwoProduct with FMA or Dekker's product, zero-eliminating expansion sums), exact
//     whenever no intermediate can underflow or overflow, which holds when every non-zero input
//     lies in [2^-300, 2^300] in magnitude;
//  3. inputs outside that range are evaluated with arbitrary-precision integers (every double
//     is an integer times a power of two), so the answer is exact for all finite doubles.
// Preconditions: inputs are finite (NaN or infinity gives an unspecified sign). Thread-safe,
// no allocation on paths 1 and 2.

#include <cmath>

#include "coons/kernel/math.h"

namespace coons::kernel {

/// The sign of a predicate: -1, 0 or +1.
enum class Sign : int { kNegative = -1, kZero = 0, kPositive = 1 };

/// The opposite sign.
constexpr Sign operator-(Sign s) { return static_cast<Sign>(-static_cast<int>(s)); }

/// Orientation of the 2D points (ax, ay), (bx, by), (cx, cy): the sign of det[b - a, c - a],
/// positive when a, b, c turn counter-clockwise (c left of the directed line a->b), zero when
/// collinear.
inline Sign Orient2d(double ax, double ay, double bx, double by, double cx, double cy);
/// Orient2d on points.
inline Sign Orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return Orient2d(a.x, a.y, b.x, b.y, c.x, c.y);
}

/// Orientation of the 3D points a, b, c, d: the sign of det[b - a, c - a, d - a], positive when
/// d lies on the side of the plane through a, b, c that the normal (b - a) x (c - a) points
/// to, zero when the four points are coplanar. Swapping any two arguments negates the sign.
inline Sign Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// The floating-point stage of Orient3d alone, for callers that can decide from whichever of
/// several predicates is cheap before paying for an exact one: returns true and sets `sign`
/// (to the exact sign) when the filter certifies it, false (sign untouched) otherwise.
inline bool TryOrient3dFast(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, Sign& sign);

/// The sides of many points of the plane through a, b, c: side(d) is Orient3d(a, b, c, d),
/// with the products of the plane's edge vectors computed once.
class PlaneSide {
 public:
  PlaneSide(const Vec3& a, const Vec3& b, const Vec3& c);
  /// Orient3d(a, b, c, d).
  Sign operator()(const Vec3& d) const;
  /// TryOrient3dFast(a, b, c, d, sign).
  bool TryFast(const Vec3& d, Sign& sign) const;

 private:
  Vec3 a_, b_, c_, w_, t_;   // w = b - a, t = c - a
  Vec3 p_, q_;               // w x t = p - q, componentwise products
  Vec3 normal_, magnitude_;  // p - q and |p| + |q|
};

/// Orientation of a, b, c projected onto the coordinate plane that drops `axis` (0, 1 or 2):
/// the exact sign of component `axis` of (b - a) x (c - a). Axis 2 is Orient2d on (x, y),
/// axis 0 on (y, z), axis 1 on (z, x).
inline Sign OrientProjected(const Vec3& a, const Vec3& b, const Vec3& c, int axis) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  return Orient2d(a[i], a[j], b[i], b[j], c[i], c[j]);
}

/// True if a, b, c lie on one line (exactly; two or three equal points are collinear).
bool Collinear(const Vec3& a, const Vec3& b, const Vec3& c);

/// Whether d lies inside the circle through a, b, c: the sign of the lifted determinant
/// det[a - d, |a - d|^2; b - d, |b - d|^2; c - d, |c - d|^2], positive when d is inside the
/// circle and a, b, c turn counter-clockwise (the sign flips for clockwise a, b, c), zero when
/// the four points are cocircular (or a, b, c collinear and d on their line).
inline Sign InCircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// --- Implementation: the filters inline, the exact stages out of line.
namespace internal {

inline constexpr double kPredicateEpsilon = 0x1p-53;  // relative rounding error bound
inline constexpr double kPredicateTiny = 0x1p-1074;   // absolute underflow error bound
// Relative error bounds of the filters; Shewchuk's analysis gives (3 + 16e)e and (7 + 56e)e.
inline constexpr double kOrient2dBound = 4.0 * kPredicateEpsilon;
inline constexpr double kOrient3dBound = 8.0 * kPredicateEpsilon;
// Shewchuk's incircle bound is (10 + 96e)e.
inline constexpr double kInCircleBound = 11.0 * kPredicateEpsilon;

/// The exact stages of Orient2d and Orient3d: a test for determinants that are zero
/// structurally (each term has a zero factor: differences of doubles are zero exactly when
/// the doubles are equal, e.g. points in an axis-parallel plane, as box faces and the flat
/// caps of tessellated primitives are), then expansions, then big integers.
Sign Orient2dExact(double ax, double ay, double bx, double by, double cx, double cy);
Sign Orient3dExact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
Sign InCircleExact(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

inline Sign SignOf(double v) {
  return v > 0.0 ? Sign::kPositive : (v < 0.0 ? Sign::kNegative : Sign::kZero);
}

}  // namespace internal

inline Sign Orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
  const double left = (bx - ax) * (cy - ay);
  const double right = (by - ay) * (cx - ax);
  const double det = left - right;
  // Products that underflow err by an absolute amount (at most half the smallest subnormal).
  const double bound = internal::kOrient2dBound * (std::fabs(left) + std::fabs(right)) +
                       16.0 * internal::kPredicateTiny;
  // Non-finite values (overflow) fail both comparisons and go to the exact stage.
  if (det > bound || -det > bound) return internal::SignOf(det);
  return internal::Orient2dExact(ax, ay, bx, by, cx, cy);
}

inline PlaneSide::PlaneSide(const Vec3& a, const Vec3& b, const Vec3& c)
    : a_(a), b_(b), c_(c), w_(b - a), t_(c - a) {
  p_ = Vec3(w_.y * t_.z, w_.z * t_.x, w_.x * t_.y);
  q_ = Vec3(w_.z * t_.y, w_.x * t_.z, w_.y * t_.x);
  normal_ = p_ - q_;
  magnitude_ = glm::abs(p_) + glm::abs(q_);
}

inline bool PlaneSide::TryFast(const Vec3& d, Sign& sign) const {
  // det[d - a, b - a, c - a] = (d - a) . ((b - a) x (c - a)), the sign of Orient3d(a, b, c, d).
  const Vec3 u = d - a_;
  const double det = u.x * normal_.x + u.y * normal_.y + u.z * normal_.z;
  const Vec3 au = glm::abs(u);
  const double permanent = au.x * magnitude_.x + au.y * magnitude_.y + au.z * magnitude_.z;
  // Underflowing products err by an absolute amount, which the u factors then scale.
  const double bound = internal::kOrient3dBound * permanent +
                       64.0 * internal::kPredicateTiny * (au.x + au.y + au.z + 1.0);
  if (!(det > bound || -det > bound)) return false;
  sign = internal::SignOf(det);
  return true;
}

inline Sign PlaneSide::operator()(const Vec3& d) const {
  Sign s;
  return TryFast(d, s) ? s : internal::Orient3dExact(a_, b_, c_, d);
}

inline bool TryOrient3dFast(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                            Sign& sign) {
  // det[b - a, c - a, d - a] = (b - a) . ((c - a) x (d - a)); the bound as in PlaneSide.
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double wx = c.x - a.x, wy = c.y - a.y, wz = c.z - a.z;
  const double tx = d.x - a.x, ty = d.y - a.y, tz = d.z - a.z;
  const double p0 = wy * tz, q0 = wz * ty, p1 = wz * tx, q1 = wx * tz, p2 = wx * ty, q2 = wy * tx;
  const double det = ux * (p0 - q0) + uy * (p1 - q1) + uz * (p2 - q2);
  const double au = std::fabs(ux), av = std::fabs(uy), aw = std::fabs(uz);
  const double permanent = au * (std::fabs(p0) + std::fabs(q0)) +
                           av * (std::fabs(p1) + std::fabs(q1)) +
                           aw * (std::fabs(p2) + std::fabs(q2));
  const double bound =
      internal::kOrient3dBound * permanent + 64.0 * internal::kPredicateTiny * (au + av + aw + 1.0);
  if (!(det > bound || -det > bound)) return false;
  sign = internal::SignOf(det);
  return true;
}

inline Sign Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Sign s;
  return TryOrient3dFast(a, b, c, d, s) ? s : internal::Orient3dExact(a, b, c, d);
}

inline Sign InCircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det =
      alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  // Underflow in the squares and products errs by an absolute amount the lifts then scale.
  const double bound = internal::kInCircleBound * permanent +
                       64.0 * internal::kPredicateTiny * (alift + blift + clift + 1.0);
  if (det > bound || -det > bound) return internal::SignOf(det);
  return internal::InCircleExact(a, b, c, d);
}

}  // namespace coons::kernel
