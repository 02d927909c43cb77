#pragma once
// Per-span power-basis form of a tensor-product B-spline surface, built once per surface on the
// first pointwise evaluation (OCCT's BSplSLib_Cache keeps one span; this keeps all of them, so
// it needs no mutable state and concurrent const calls are safe).
//
// Span (a, b) stores c_kl = h_u^k h_v^l / (k! l!) * d^(k+l)H/du^k dv^l at the span centre
// (H the homogeneous surface), so H(u, v) = sum c_kl s^k r^l with s = (u - mid_u) / h_u and
// r = (v - mid_v) / h_v in [-1, 1]. Expanding at the centre keeps |s|, |r| <= 1, which is what
// makes the power form accurate (about 1e-15 relative for bicubics).

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces::detail {

/// Largest degree (in either direction) that gets a span table; higher degrees keep the
/// basis-function path, where the power form would lose digits.
inline constexpr int kMaxCachedDegree = 7;
/// Largest table (Vec4 coefficients) built; larger surfaces keep the basis-function path.
inline constexpr size_t kMaxCachedCoefficients = size_t{1} << 20;

/// Distinct breakpoints of one direction and a span lookup.
struct SpanAxis {
  std::vector<double> breaks;  // spans + 1 increasing values covering the domain
  std::vector<double> mid, invHalf;
  /// The same per span, packed so that a lookup touches one cache line.
  struct Span {
    double lo, hi, mid, invHalf;
  };
  std::vector<Span> packed;
  int n = 0;                   // number of spans
  double t0 = 0, invStep = 0;  // for the uniform first guess
  bool uniform = false;
  int Spans() const { return static_cast<int>(mid.size()); }
  /// The span containing t (right span at an interior breakpoint, last span at the end).
  /// Precondition: t inside [breaks.front(), breaks.back()].
  int Find(double t) const;
};

struct SpanTable {
  int p = 0, q = 0;
  bool rational = false;
  bool bicubicPolynomial = false;  // p == q == 3 and not rational
  SpanAxis u, v;
  std::vector<double> coef;  // per span (a * v.Spans() + b): (p+1)(q+1) x {x, y, z, w}
  // Bicubic polynomial only: per span 48 values [coordinate][l][k], so that the four
  // u-powers k of one v-power l are contiguous and Horner in r runs on all four rows at once.
  std::vector<double> bicubic;
};

/// A once-built table shared by copies of one surface.
struct SpanCache {
  std::once_flag once;
  std::unique_ptr<SpanTable> table;
  std::atomic<bool> ready{false};  // lets later calls skip call_once (one acquire load)
};

/// The table of the cache, building it with `build` on the first call.
template <typename Build>
[[gnu::noinline]] const SpanTable* BuildTableOnce(SpanCache* cache, const Build& build) {
  std::call_once(cache->once, [&] {
    cache->table = build();
    cache->ready.store(true, std::memory_order_release);
  });
  return cache->table.get();
}

template <typename Build>
[[gnu::always_inline]] inline const SpanTable* GetTable(SpanCache* cache, const Build& build) {
  if (!cache) return nullptr;
  if (cache->ready.load(std::memory_order_acquire)) [[likely]]
    return cache->table.get();
  return BuildTableOnce(cache, build);
}

/// The table of a surface, or nullptr where degrees or size exceed the limits above.
std::unique_ptr<SpanTable> BuildSpanTable(int p, int q, std::span<const double> knotsU,
                                          std::span<const double> knotsV, int numU, int numV,
                                          std::span<const Vec4> homog, bool rational);

[[gnu::always_inline]] inline int SpanAxis::Find(double t) const {
  if (uniform) {
    // The uniform guess is exact up to rounding; the two loops fix a neighbour off by one.
    int i = std::clamp(static_cast<int>((t - t0) * invStep), 0, n - 1);
    while (i > 0 && t < packed[i].lo) --i;
    while (i < n - 1 && t >= packed[i].hi) ++i;
    return i;
  }
  const auto it = std::upper_bound(breaks.begin() + 1, breaks.end() - 1, t);
  return static_cast<int>(it - breaks.begin()) - 1;
}

// Evaluation, inline so that Point/PointD1 compile to one lookup and one Horner evaluation.
// TablePoint: S(u, v); TablePointD1: S, S_u, S_v. Precondition: u, v inside the domain.
// Fixed degrees: sum_k s^k sum_l c_kl r^l with the powers computed first, which gives the
// processor independent products instead of Horner's dependency chain.
template <int P, int Q, int L>
[[gnu::always_inline]] inline void PowerD0(const double* c, double s, double r, double* acc) {
  double sp[P + 1], rp[Q + 1];
  sp[0] = rp[0] = 1.0;
  for (int k = 1; k <= P; ++k) sp[k] = sp[k - 1] * s;
  for (int l = 1; l <= Q; ++l) rp[l] = rp[l - 1] * r;
  for (int m = 0; m < L; ++m) acc[m] = 0.0;
  for (int k = 0; k <= P; ++k) {
    double row[L] = {};
    for (int l = 0; l <= Q; ++l)
      for (int m = 0; m < L; ++m) row[m] += c[(k * (Q + 1) + l) * 4 + m] * rp[l];
    for (int m = 0; m < L; ++m) acc[m] += row[m] * sp[k];
  }
}

// Horner in r then s over the span's coefficients; L = 3 lanes (polynomial) or 4 (rational).
template <int P, int Q, int L>
inline void HornerD0(const double* c, int pr, int qr, double s, double r, double* acc) {
  const int p = P ? P : pr, q = Q ? Q : qr;
  for (int m = 0; m < L; ++m) acc[m] = 0.0;
  for (int k = p; k >= 0; --k) {
    const double* ck = c + k * (q + 1) * 4;
    double row[L];
    for (int m = 0; m < L; ++m) row[m] = ck[q * 4 + m];
    for (int l = q - 1; l >= 0; --l)
      for (int m = 0; m < L; ++m) row[m] = row[m] * r + ck[l * 4 + m];
    for (int m = 0; m < L; ++m) acc[m] = acc[m] * s + row[m];
  }
}

template <int P, int Q, int L>
inline void HornerD1(const double* c, int pr, int qr, double s, double r, double* acc, double* ds,
                     double* dr) {
  const int p = P ? P : pr, q = Q ? Q : qr;
  for (int m = 0; m < L; ++m) acc[m] = ds[m] = dr[m] = 0.0;
  for (int k = p; k >= 0; --k) {
    const double* ck = c + k * (q + 1) * 4;
    double row[L], drow[L];
    for (int m = 0; m < L; ++m) row[m] = ck[q * 4 + m], drow[m] = 0.0;
    for (int l = q - 1; l >= 0; --l)
      for (int m = 0; m < L; ++m) {
        drow[m] = drow[m] * r + row[m];
        row[m] = row[m] * r + ck[l * 4 + m];
      }
    for (int m = 0; m < L; ++m) {
      ds[m] = ds[m] * s + acc[m];
      acc[m] = acc[m] * s + row[m];
      dr[m] = dr[m] * s + drow[m];
    }
  }
}

struct Local {
  const double* c;
  double s, r, iu, iv;
};

[[gnu::always_inline]] inline Local Locate(const SpanTable& t, double u, double v) {
  const int a = t.u.Find(u), b = t.v.Find(v);
  const size_t per = static_cast<size_t>(t.p + 1) * (t.q + 1) * 4;
  return {&t.coef[(static_cast<size_t>(a) * t.v.n + b) * per],
          (u - t.u.packed[a].mid) * t.u.packed[a].invHalf,
          (v - t.v.packed[b].mid) * t.v.packed[b].invHalf, t.u.packed[a].invHalf,
          t.v.packed[b].invHalf};
}

/// S(u, v), any cached degree. Precondition: u, v inside the domain.
Vec3 TablePoint(const SpanTable& t, double u, double v);
/// S, S_u, S_v. Precondition as TablePoint.
SurfacePoint TablePointD1(const SpanTable& t, double u, double v);

/// The span of (u, v) in the bicubic table and the local coordinates.
struct BicubicLocal {
  const double* c;
  double s, r, iu, iv;
};

[[gnu::always_inline]] inline BicubicLocal LocateBicubic(const SpanTable& t, double u, double v) {
  const int a = t.u.Find(u), b = t.v.Find(v);
  return {&t.bicubic[(static_cast<size_t>(a) * t.v.n + b) * 48],
          (u - t.u.packed[a].mid) * t.u.packed[a].invHalf,
          (v - t.v.packed[b].mid) * t.v.packed[b].invHalf, t.u.packed[a].invHalf,
          t.v.packed[b].invHalf};
}

// Two doubles (GCC/Clang vector extension: one SSE2 register on x86-64).
typedef double V2 __attribute__((vector_size(16)));

[[gnu::always_inline]] inline V2 Load2(const double* p) {
  V2 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

/// TablePoint for the common case (bicubic, polynomial), inline for the pointwise fast path.
/// Per coordinate, Horner in r runs on the rows k = (0, 1) and (2, 3) as two vectors; then
/// sum_k row_k s^k = (row_0 + row_2 s^2) + (row_1 + row_3 s^2) s.
/// Precondition: t.bicubicPolynomial, u and v inside the domain.
[[gnu::always_inline]] inline Vec3 TablePointBicubic(const SpanTable& t, double u, double v) {
  const BicubicLocal l = LocateBicubic(t, u, v);
  const V2 r = {l.r, l.r};
  const double s2 = l.s * l.s;
  const V2 s2v = {s2, s2};
  double out[3];
  for (int m = 0; m < 3; ++m) {
    const double* c = l.c + m * 16;
    V2 a = Load2(c + 12), b = Load2(c + 14);
    for (int j = 2; j >= 0; --j) {
      a = a * r + Load2(c + j * 4);
      b = b * r + Load2(c + j * 4 + 2);
    }
    const V2 e = a + b * s2v;
    out[m] = e[0] + e[1] * l.s;
  }
  return Vec3(out[0], out[1], out[2]);
}

/// TablePointD1 for the bicubic polynomial case. Precondition as TablePointBicubic.
[[gnu::always_inline]] inline SurfacePoint TablePointD1Bicubic(const SpanTable& t, double u,
                                                               double v) {
  const BicubicLocal l = LocateBicubic(t, u, v);
  const V2 r = {l.r, l.r};
  const double s = l.s, s2 = s * s;
  const V2 s2v = {s2, s2};
  double p[3], du[3], dv[3];
  for (int m = 0; m < 3; ++m) {
    const double* c = l.c + m * 16;
    V2 a = Load2(c + 12), b = Load2(c + 14), da = {0, 0}, db = {0, 0};
    for (int j = 2; j >= 0; --j) {
      da = da * r + a;
      db = db * r + b;
      a = a * r + Load2(c + j * 4);
      b = b * r + Load2(c + j * 4 + 2);
    }
    const V2 e = a + b * s2v, de = da + db * s2v;
    p[m] = e[0] + e[1] * s;
    dv[m] = de[0] + de[1] * s;
    du[m] = a[1] + (2.0 * b[0] + 3.0 * b[1] * s) * s;
  }
  SurfacePoint o;
  o.point = Vec3(p[0], p[1], p[2]);
  o.du = Vec3(du[0], du[1], du[2]) * l.iu;
  o.dv = Vec3(dv[0], dv[1], dv[2]) * l.iv;
  return o;
}

}  // namespace coons::surfaces::detail
