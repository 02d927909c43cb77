#include "coons/curves/curve_analysis.h"

#include <algorithm>
#include <cmath>

#include "coons/curves/bspline_ops.h"
#include "format.h"

namespace coons::curves {

using detail::FormatNumber;
using detail::FormatPoint;
using detail::Invalid;

namespace {

// 10-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGx[5] = {0.1488743389816312108848260, 0.4333953941292471907992659,
                           0.6794095682990244062343274, 0.8650633666889845107320967,
                           0.9739065285171717200779640};
constexpr double kGw[5] = {0.2955242247147528701738930, 0.2692667193099963550912269,
                           0.2190863625159820439955349, 0.1494513491505805931457763,
                           0.0666713443086881375935688};

double Speed(const BSplineCurve& c, double t, bool left) {
  Vec3 d[2];
  c.DerivativesAt(t, 1, d, left);
  return glm::length(d[1]);
}

double Gauss(const BSplineCurve& c, double a, double b) {
  const double m = 0.5 * (a + b), h = 0.5 * (b - a);
  double s = 0;
  for (int i = 0; i < 5; ++i) {
    // Nodes are interior to [a, b], so the span is unambiguous.
    s += kGw[i] * (Speed(c, m - h * kGx[i], false) + Speed(c, m + h * kGx[i], false));
  }
  return s * h;
}

void Adaptive(const BSplineCurve& c, double a, double b, double whole, double tol, int depth,
              ArcLength& acc) {
  const double m = 0.5 * (a + b);
  const double l = Gauss(c, a, m), r = Gauss(c, m, b);
  const double diff = std::abs(l + r - whole);
  if (diff <= tol || depth >= 30) {
    acc.length += l + r;
    acc.errorBound += diff;
    return;
  }
  Adaptive(c, a, m, l, tol * 0.5, depth + 1, acc);
  Adaptive(c, m, b, r, tol * 0.5, depth + 1, acc);
}

Status CheckT(const BSplineCurve& c, double t) {
  if (!std::isfinite(t)) return Invalid("parameter is " + FormatNumber(t));
  const Interval d = c.Domain();
  if (!d.Contains(t))
    return Invalid("parameter " + FormatNumber(t) + " outside the domain [" + FormatNumber(d.t0) +
                   ", " + FormatNumber(d.t1) + "]");
  return {};
}

}  // namespace

Result<ArcLength> ArcLengthOf(const BSplineCurve& curve, double t0, double t1,
                              double relativeTolerance) {
  COONS_RETURN_IF_ERROR(CheckT(curve, t0));
  COONS_RETURN_IF_ERROR(CheckT(curve, t1));
  if (t0 > t1) return Invalid("t0 (" + FormatNumber(t0) + ") > t1 (" + FormatNumber(t1) + ")");
  if (!(relativeTolerance > 0) || !std::isfinite(relativeTolerance))
    return Invalid("tolerance (" + FormatNumber(relativeTolerance) + ") is not > 0");
  std::vector<double> cuts{t0};
  for (double u : InteriorBreakpoints(curve.Degree(), curve.Knots(), curve.NumControlPoints()))
    if (u > t0 && u < t1) cuts.push_back(u);
  cuts.push_back(t1);
  // Absolute tolerance from the control polygon length (an upper bound of the arc length).
  double poly = 0;
  const auto& P = curve.ControlPoints();
  for (size_t i = 1; i < P.size(); ++i) poly += glm::length(P[i] - P[i - 1]);
  const double tol = relativeTolerance * std::max(poly, 1e-300);
  ArcLength acc;
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    if (!(b > a)) continue;
    Adaptive(curve, a, b, Gauss(curve, a, b), tol * (b - a) / std::max(t1 - t0, 1e-300), 0, acc);
  }
  return acc;
}

Result<ArcLength> ArcLengthOf(const BSplineCurve& curve, double relativeTolerance) {
  return ArcLengthOf(curve, curve.Domain().t0, curve.Domain().t1, relativeTolerance);
}

Result<double> ParameterAtLength(const BSplineCurve& curve, double s, double relativeTolerance) {
  COONS_ASSIGN_OR_RETURN(ArcLength total, ArcLengthOf(curve, 1e-14));
  if (!std::isfinite(s) || s < 0 || s > total.length * (1 + 1e-14))
    return Invalid("length " + FormatNumber(s) + " outside [0, " + FormatNumber(total.length) +
                   "]");
  if (!(relativeTolerance > 0))
    return Invalid("tolerance (" + FormatNumber(relativeTolerance) + ") is not > 0");
  const Interval d = curve.Domain();
  double lo = d.t0, hi = d.t1;
  double t = d.t0 + d.Length() * (s / std::max(total.length, 1e-300));
  for (int it = 0; it < 100; ++it) {
    COONS_ASSIGN_OR_RETURN(ArcLength l, ArcLengthOf(curve, d.t0, t, 1e-14));
    const double f = l.length - s;
    if (std::abs(f) <= relativeTolerance * total.length) return t;
    if (f > 0)
      hi = t;
    else
      lo = t;
    const double v = Speed(curve, t, false);
    double next = v > 0 ? t - f / v : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo <= 1e-16 * std::max(1.0, std::abs(hi))) return next;
    t = next;
  }
  return t;
}

namespace {

double BoxDistance(const kernel::AABB& b, const Vec3& q) {
  const Vec3 c = glm::clamp(q, b.min, b.max);
  return glm::length(q - c);
}

// Newton on f(t) = C'(t).(C(t) - q) inside [lo, hi]; returns the refined parameter.
double NewtonFoot(const BSplineCurve& curve, const Vec3& q, double t, double lo, double hi) {
  for (int it = 0; it < 50; ++it) {
    Vec3 D[3];
    curve.DerivativesAt(t, 2, D);
    const Vec3 r = D[0] - q;
    const double f = glm::dot(D[1], r);
    const double fp = glm::dot(D[2], r) + glm::dot(D[1], D[1]);
    if (!(fp > 0)) break;
    const double next = std::clamp(t - f / fp, lo, hi);
    if (std::abs(next - t) <= 1e-16 * std::max(1.0, std::abs(t))) return next;
    t = next;
  }
  return t;
}

}  // namespace

Result<ClosestPoint> ClosestPointOn(const BSplineCurve& curve, const Vec3& q) {
  if (!detail::Finite(q)) return Invalid("query point is " + FormatPoint(q));
  const double size = std::max(curve.ControlBox().Diagonal(), 1e-300);
  ClosestPoint best;
  best.distance = INFINITY;
  auto consider = [&](double t) {
    const Vec3 p = curve.PointAt(t);
    const double d = glm::length(p - q);
    if (d < best.distance) best = {t, p, d};
  };
  // Branch and bound over Bezier pieces: a piece whose control box (which contains it) is
  // farther than the best distance so far cannot hold the answer, so the search is global.
  struct Item {
    double lower;  // distance from q to the control box: a lower bound on the piece
    BezierCurve b;
    double t0, t1;
  };
  auto farther = [](const Item& a, const Item& b) { return a.lower > b.lower; };
  std::vector<Item> heap;
  for (auto& piece : DecomposeToBezier(curve)) {
    consider(piece.t0);
    consider(piece.t1);
    const double lb = BoxDistance(piece.curve.ControlBox(), q);
    heap.push_back({lb, std::move(piece.curve), piece.t0, piece.t1});
  }
  std::make_heap(heap.begin(), heap.end(), farther);
  // Best-first: the most promising piece is refined first, so the bound tightens fast.
  int budget = 4000;
  while (!heap.empty() && --budget > 0) {
    std::pop_heap(heap.begin(), heap.end(), farther);
    Item it = std::move(heap.back());
    heap.pop_back();
    if (it.lower >= best.distance - 1e-13 * size) continue;
    const double mid = 0.5 * (it.t0 + it.t1);
    consider(mid);
    consider(NewtonFoot(curve, q, mid, it.t0, it.t1));
    if (it.b.ControlBox().Diagonal() <= 1e-7 * size) continue;
    auto halves = it.b.Split(0.5).value();
    for (auto* h : {&halves.first, &halves.second}) {
      const double lb = BoxDistance(h->ControlBox(), q);
      if (lb >= best.distance - 1e-13 * size) continue;
      const bool first = h == &halves.first;
      heap.push_back({lb, std::move(*h), first ? it.t0 : mid, first ? mid : it.t1});
      std::push_heap(heap.begin(), heap.end(), farther);
    }
  }
  consider(NewtonFoot(curve, q, best.t, curve.Domain().t0, curve.Domain().t1));
  return best;
}

namespace {
Result<std::array<Vec3, 4>> Ders3(const BSplineCurve& c, double t) {
  COONS_RETURN_IF_ERROR(CheckT(c, t));
  std::array<Vec3, 4> d;
  c.DerivativesAt(t, 3, d);
  if (glm::length(d[1]) == 0)
    return Error(ErrorCode::kGeometry,
                 "curve is singular at t = " + FormatNumber(t) + ": zero first derivative");
  return d;
}
}  // namespace

Result<double> Curvature(const BSplineCurve& curve, double t) {
  COONS_ASSIGN_OR_RETURN(auto d, Ders3(curve, t));
  const double v = glm::length(d[1]);
  return glm::length(glm::cross(d[1], d[2])) / (v * v * v);
}

Result<double> Torsion(const BSplineCurve& curve, double t) {
  COONS_ASSIGN_OR_RETURN(auto d, Ders3(curve, t));
  const Vec3 b = glm::cross(d[1], d[2]);
  const double bb = glm::dot(b, b);
  if (bb <= 1e-30 * std::pow(glm::dot(d[1], d[1]), 3))
    return Error(ErrorCode::kGeometry,
                 "torsion undefined at t = " + FormatNumber(t) + ": zero curvature");
  return glm::dot(b, d[3]) / bb;
}

Result<Frame> FrenetFrame(const BSplineCurve& curve, double t) {
  COONS_ASSIGN_OR_RETURN(auto d, Ders3(curve, t));
  const Vec3 b = glm::cross(d[1], d[2]);
  if (glm::dot(b, b) <= 1e-30 * std::pow(glm::dot(d[1], d[1]), 3))
    return Error(ErrorCode::kGeometry,
                 "Frenet frame undefined at t = " + FormatNumber(t) + ": zero curvature");
  Frame f;
  f.origin = d[0];
  f.tangent = glm::normalize(d[1]);
  f.binormal = glm::normalize(b);
  f.normal = glm::cross(f.binormal, f.tangent);
  return f;
}

Result<std::vector<Frame>> RotationMinimizingFrames(const BSplineCurve& curve,
                                                    std::span<const double> ts,
                                                    const Vec3& initialNormal) {
  if (ts.empty()) return Invalid("no parameters for rotation-minimizing frames");
  if (!detail::Finite(initialNormal))
    return Invalid("initial normal is " + FormatPoint(initialNormal));
  std::vector<Frame> out;
  for (size_t i = 0; i < ts.size(); ++i) {
    COONS_RETURN_IF_ERROR(CheckT(curve, ts[i]));
    if (i > 0 && !(ts[i] > ts[i - 1]))
      return Invalid("parameters not increasing: ts[" + std::to_string(i) + "] (" +
                     FormatNumber(ts[i]) + ") <= ts[" + std::to_string(i - 1) + "] (" +
                     FormatNumber(ts[i - 1]) + ")");
    Vec3 d[2];
    curve.DerivativesAt(ts[i], 1, d);
    if (glm::length(d[1]) == 0)
      return Error(ErrorCode::kGeometry, "zero tangent at t = " + FormatNumber(ts[i]));
    Frame f;
    f.origin = d[0];
    f.tangent = glm::normalize(d[1]);
    if (i == 0) {
      Vec3 r = initialNormal - glm::dot(initialNormal, f.tangent) * f.tangent;
      if (glm::length(initialNormal) == 0) {
        const Vec3 h = std::abs(f.tangent.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
        r = h - glm::dot(h, f.tangent) * f.tangent;
      } else if (glm::length(r) <= 1e-12 * glm::length(initialNormal)) {
        return Invalid("initial normal " + FormatPoint(initialNormal) +
                       " is parallel to the tangent");
      }
      f.normal = glm::normalize(r);
    } else {
      const Frame& p = out.back();
      const Vec3 v1 = f.origin - p.origin;
      const double c1 = glm::dot(v1, v1);
      Vec3 rL = p.normal, tL = p.tangent;
      if (c1 > 0) {
        rL = p.normal - (2.0 / c1) * glm::dot(v1, p.normal) * v1;
        tL = p.tangent - (2.0 / c1) * glm::dot(v1, p.tangent) * v1;
      }
      const Vec3 v2 = f.tangent - tL;
      const double c2 = glm::dot(v2, v2);
      Vec3 r = c2 > 0 ? rL - (2.0 / c2) * glm::dot(v2, rL) * v2 : rL;
      // Re-orthogonalize against round-off drift over long runs.
      r -= glm::dot(r, f.tangent) * f.tangent;
      f.normal = glm::normalize(r);
    }
    f.binormal = glm::cross(f.tangent, f.normal);
    out.push_back(f);
  }
  return out;
}

Result<kernel::AABB> TightBoundingBox(const BSplineCurve& curve, double relativeTolerance) {
  if (!(relativeTolerance > 0) || !std::isfinite(relativeTolerance))
    return Invalid("tolerance (" + FormatNumber(relativeTolerance) + ") is not > 0");
  const double tol = relativeTolerance * std::max(curve.ControlBox().Diagonal(), 1e-300);
  kernel::AABB inner;
  std::vector<BezierCurve> work;
  for (auto& piece : DecomposeToBezier(curve)) {
    inner.Extend(piece.curve.ControlPoints().front());
    inner.Extend(piece.curve.ControlPoints().back());
    work.push_back(std::move(piece.curve));
  }
  kernel::AABB outer = inner;
  int budget = 200000;
  while (!work.empty()) {
    BezierCurve b = std::move(work.back());
    work.pop_back();
    const kernel::AABB cb = b.ControlBox();
    const bool inside = glm::all(glm::greaterThanEqual(cb.min, inner.min - tol)) &&
                        glm::all(glm::lessThanEqual(cb.max, inner.max + tol));
    if (inside) {
      outer.Extend(cb);
      continue;
    }
    if (--budget <= 0) {
      outer.Extend(cb);
      continue;
    }
    auto halves = b.Split(0.5).value();
    inner.Extend(halves.first.ControlPoints().back());
    work.push_back(std::move(halves.first));
    work.push_back(std::move(halves.second));
  }
  return outer;
}

}  // namespace coons::curves
