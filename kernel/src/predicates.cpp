// The exact stages of the predicates (the filters are inline in predicates.h): expansion
// arithmetic where it cannot underflow or overflow, big integers elsewhere.
#include "coons/kernel/predicates.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>

#include "big_integer.h"
#include "expansion.h"

namespace coons::kernel {
namespace {

using internal::BigInteger;
using internal::Expansion;

// Non-zero inputs within [kLow, kHigh] in magnitude are multiples of 2^-352 below 2^300, so
// every product of up to three of their differences is a multiple of 2^-1056 below 2^910:
// expansion arithmetic neither underflows nor overflows.
constexpr double kLow = 0x1p-300;
constexpr double kHigh = 0x1p300;

Sign ToSign(int s) { return static_cast<Sign>(s); }

template <std::size_t N>
bool ExpansionSafe(const double (&v)[N]) {
  return std::all_of(v, v + N, [](double x) {
    const double a = std::fabs(x);
    return a == 0.0 || (a >= kLow && a <= kHigh);
  });
}

// The inputs as integers: v[i] == out[i] * 2^base for a common base, the least exponent of
// the inputs' last mantissa bits.
template <std::size_t N>
void ToIntegers(const double (&v)[N], BigInteger (&out)[N]) {
  std::int64_t mantissa[N];
  int exponent[N];
  int base = INT_MAX;
  for (std::size_t i = 0; i < N; ++i) {
    int e = 0;
    const double f = std::frexp(v[i], &e);  // v = f 2^e, 0.5 <= |f| < 1
    mantissa[i] = static_cast<std::int64_t>(std::ldexp(f, 53));
    exponent[i] = e - 53;
    if (mantissa[i] != 0) base = std::min(base, exponent[i]);
  }
  for (std::size_t i = 0; i < N; ++i)
    out[i] = mantissa[i] == 0 ? BigInteger() : BigInteger(mantissa[i], exponent[i] - base);
}

// --- Orient2d: det[b - a, c - a] with v = {ax, ay, bx, by, cx, cy}.

Sign Orient2dExpansion(const double (&v)[6]) {
  const auto ux = internal::Difference(v[2], v[0]), uy = internal::Difference(v[3], v[1]);
  const auto vx = internal::Difference(v[4], v[0]), vy = internal::Difference(v[5], v[1]);
  return ToSign(
      internal::Sum(internal::Product(ux, vy), internal::Negated(internal::Product(uy, vx)))
          .Sign());
}

Sign Orient2dInteger(const double (&v)[6]) {
  BigInteger n[6];
  ToIntegers(v, n);
  return ToSign(((n[2] - n[0]) * (n[5] - n[1]) - (n[3] - n[1]) * (n[4] - n[0])).Sign());
}

// --- Orient3d: det[b - a, c - a, d - a] with v = {a, b, c, d} as 12 coordinates.

Sign Orient3dExpansion(const double (&v)[12]) {
  Expansion<2> u[3], w[3], t[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = internal::Difference(v[3 + k], v[k]);
    w[k] = internal::Difference(v[6 + k], v[k]);
    t[k] = internal::Difference(v[9 + k], v[k]);
  }
  auto minor = [&](int i, int j) {  // w_i t_j - w_j t_i
    return internal::Sum(internal::Product(w[i], t[j]),
                         internal::Negated(internal::Product(w[j], t[i])));
  };
  const auto x = internal::Product(minor(1, 2), u[0]);
  const auto y = internal::Product(minor(2, 0), u[1]);
  const auto z = internal::Product(minor(0, 1), u[2]);
  return ToSign(internal::Sum(internal::Sum(x, y), z).Sign());
}

Sign Orient3dInteger(const double (&v)[12]) {
  BigInteger n[12];
  ToIntegers(v, n);
  BigInteger u[3], w[3], t[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = n[3 + k] - n[k];
    w[k] = n[6 + k] - n[k];
    t[k] = n[9 + k] - n[k];
  }
  const BigInteger det = u[0] * (w[1] * t[2] - w[2] * t[1]) + u[1] * (w[2] * t[0] - w[0] * t[2]) +
                         u[2] * (w[0] * t[1] - w[1] * t[0]);
  return ToSign(det.Sign());
}

// --- InCircle: v = {ax, ay, bx, by, cx, cy, dx, dy}. Products of four differences: the inputs
// must lie in [2^-200, 2^200] for expansions (see kLow) -- a narrower range than orient's.
constexpr double kInCircleLow = 0x1p-200;
constexpr double kInCircleHigh = 0x1p200;

Sign InCircleExpansion(const double (&v)[8]) {
  using internal::Difference;
  using internal::Negated;
  using internal::Product;
  using internal::Sum;
  Expansion<2> x[3], y[3];
  for (int k = 0; k < 3; ++k) {
    x[k] = Difference(v[2 * k], v[6]);
    y[k] = Difference(v[2 * k + 1], v[7]);
  }
  // lift_k * (x_i y_j - x_j y_i), the lift |p_k - d|^2 multiplied in one factor at a time.
  auto term = [&](int k, int i, int j) {
    const auto minor = Sum(Product(x[i], y[j]), Negated(Product(x[j], y[i])));
    return Sum(Product(Product(minor, x[k]), x[k]), Product(Product(minor, y[k]), y[k]));
  };
  return ToSign(Sum(Sum(term(0, 1, 2), term(1, 2, 0)), term(2, 0, 1)).Sign());
}

Sign InCircleInteger(const double (&v)[8]) {
  BigInteger n[8];
  ToIntegers(v, n);
  BigInteger x[3], y[3], lift[3];
  for (int k = 0; k < 3; ++k) {
    x[k] = n[2 * k] - n[6];
    y[k] = n[2 * k + 1] - n[7];
    lift[k] = x[k] * x[k] + y[k] * y[k];
  }
  const BigInteger det = lift[0] * (x[1] * y[2] - x[2] * y[1]) +
                         lift[1] * (x[2] * y[0] - x[0] * y[2]) +
                         lift[2] * (x[0] * y[1] - x[1] * y[0]);
  return ToSign(det.Sign());
}

}  // namespace

namespace {

// InCircle when the six differences to d are exact doubles that are small integers times one
// power of two (grids, quantized data, points on a lattice at any scale; exactly where the
// determinant is often zero and the filter always fails): in 26-bit integers the lifts and
// minors are exact in 64 bits and their products in 128. False when they are not.
bool InCircleLattice(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, Sign& sign) {
  const Vec2 p[3] = {a, b, c};
  double diff[6];
  for (int k = 0; k < 3; ++k) {
    for (int axis = 0; axis < 2; ++axis) {
      double x, y;
      internal::TwoSum(p[k][axis], -d[axis], x, y);
      if (y != 0.0) return false;
      diff[2 * k + axis] = x;
    }
  }
  int low = INT_MAX, high = INT_MIN;
  for (double v : diff) {
    if (v == 0.0) continue;
    int e = 0;
    const double f = std::frexp(v, &e);  // |v| = |f| 2^e, 0.5 <= |f| < 1
    const auto m = static_cast<std::uint64_t>(std::ldexp(std::fabs(f), 53));
    low = std::min(low, e - 53 + __builtin_ctzll(m));
    high = std::max(high, e);
  }
  if (low == INT_MAX) {
    sign = Sign::kZero;
    return true;
  }
  if (high - low > 26) return false;
  std::int64_t n[6];
  for (int i = 0; i < 6; ++i) n[i] = static_cast<std::int64_t>(std::ldexp(diff[i], -low));
  __int128 det = 0;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const std::int64_t lift = n[2 * k] * n[2 * k] + n[2 * k + 1] * n[2 * k + 1];
    const std::int64_t minor = n[2 * i] * n[2 * j + 1] - n[2 * j] * n[2 * i + 1];
    det += static_cast<__int128>(lift) * minor;
  }
  sign = det > 0 ? Sign::kPositive : (det < 0 ? Sign::kNegative : Sign::kZero);
  return true;
}

}  // namespace

Sign internal::InCircleExact(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  Sign lattice;
  if (InCircleLattice(a, b, c, d, lattice)) return lattice;
  const double v[8] = {a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y};
  const bool inRange = std::all_of(v, v + 8, [](double x) {
    const double m = std::fabs(x);
    return m == 0.0 || (m >= kInCircleLow && m <= kInCircleHigh);
  });
  return inRange ? InCircleExpansion(v) : InCircleInteger(v);
}

Sign internal::Orient2dExact(double ax, double ay, double bx, double by, double cx, double cy) {
  const double ux = bx - ax, uy = by - ay, wx = cx - ax, wy = cy - ay;
  if ((ux == 0.0 || wy == 0.0) && (uy == 0.0 || wx == 0.0)) return Sign::kZero;
  const double v[6] = {ax, ay, bx, by, cx, cy};
  return ExpansionSafe(v) ? Orient2dExpansion(v) : Orient2dInteger(v);
}

Sign internal::Orient3dExact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = b - a, w = c - a, t = d - a;
  auto zero = [](double f, double p1, double p2, double q1, double q2) {
    return f == 0.0 || ((p1 == 0.0 || p2 == 0.0) && (q1 == 0.0 || q2 == 0.0));
  };
  if (zero(u.x, w.y, t.z, w.z, t.y) && zero(u.y, w.z, t.x, w.x, t.z) &&
      zero(u.z, w.x, t.y, w.y, t.x))
    return Sign::kZero;
  const double v[12] = {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z};
  return ExpansionSafe(v) ? Orient3dExpansion(v) : Orient3dInteger(v);
}

bool Collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  return OrientProjected(a, b, c, 0) == Sign::kZero && OrientProjected(a, b, c, 1) == Sign::kZero &&
         OrientProjected(a, b, c, 2) == Sign::kZero;
}

}  // namespace coons::kernel
