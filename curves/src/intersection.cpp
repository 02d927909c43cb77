#include "coons/curves/intersection.h"

#include <algorithm>
#include <cmath>

#include "coons/curves/bspline_ops.h"
#include "format.h"

namespace coons::curves {

using detail::FormatNumber;
using detail::FormatPoint;
using detail::Invalid;

namespace {

struct Piece {
  BezierCurve b;
  double t0, t1;
};

int SignChanges(const std::vector<double>& d) {
  int changes = 0;
  int prev = 0;
  for (double v : d) {
    const int s = v > 0 ? 1 : v < 0 ? -1 : 0;
    if (s == 0) continue;
    if (prev != 0 && s != prev) ++changes;
    prev = s;
  }
  return changes;
}

}  // namespace

Result<std::vector<PlaneHit>> IntersectPlane(const BSplineCurve& curve, const Vec3& origin,
                                             const Vec3& normal) {
  if (!detail::Finite(origin) || !detail::Finite(normal) || glm::length(normal) == 0)
    return Invalid("plane origin " + FormatPoint(origin) + " / normal " + FormatPoint(normal) +
                   " invalid");
  const Vec3 n = glm::normalize(normal);
  const double size = std::max(curve.ControlBox().Diagonal(), 1e-300);
  const double flat = 1e-14 * size;
  auto f = [&](double t) { return glm::dot(n, curve.PointAt(t) - origin); };
  std::vector<double> roots;
  std::vector<Piece> work;
  for (auto& p : DecomposeToBezier(curve)) work.push_back({std::move(p.curve), p.t0, p.t1});
  while (!work.empty()) {
    Piece pc = std::move(work.back());
    work.pop_back();
    std::vector<double> d;
    for (const auto& q : pc.b.ControlPoints()) d.push_back(glm::dot(n, q - origin));
    double dmax = 0;
    for (double v : d) dmax = std::max(dmax, std::abs(v));
    if (dmax <= flat) {
      return Error(ErrorCode::kGeometry, "curve lies in the plane on [" + FormatNumber(pc.t0) +
                                             ", " + FormatNumber(pc.t1) + "]");
    }
    const int changes = SignChanges(d);
    const bool endZero = std::abs(d.front()) <= flat || std::abs(d.back()) <= flat;
    if (changes == 0 && !endZero) continue;
    if (changes <= 1 || pc.t1 - pc.t0 < 1e-15 * std::max(1.0, std::abs(pc.t0))) {
      if (std::abs(d.front()) <= flat) roots.push_back(pc.t0);
      if (std::abs(d.back()) <= flat) roots.push_back(pc.t1);
      double a = pc.t0, b = pc.t1, fa = f(a), fb = f(b);
      if (fa * fb < 0) {
        double t = a - fa * (b - a) / (fb - fa);
        for (int it = 0; it < 100; ++it) {
          const double ft = f(t);
          if (ft == 0) break;
          if ((ft < 0) == (fa < 0)) {
            a = t;
            fa = ft;
          } else {
            b = t;
            fb = ft;
          }
          Vec3 D[2];
          curve.DerivativesAt(t, 1, D);
          const double fp = glm::dot(n, D[1]);
          double next = fp != 0 ? t - ft / fp : 0.5 * (a + b);
          if (!(next > a && next < b)) next = 0.5 * (a + b);
          if (std::abs(next - t) <= 1e-16 * std::max(1.0, std::abs(t)) || b - a <= 1e-16) {
            t = next;
            break;
          }
          t = next;
        }
        roots.push_back(t);
      }
      continue;
    }
    auto halves = pc.b.Split(0.5).value();
    const double m = 0.5 * (pc.t0 + pc.t1);
    work.push_back({std::move(halves.second), m, pc.t1});
    work.push_back({std::move(halves.first), pc.t0, m});
  }
  std::sort(roots.begin(), roots.end());
  std::vector<PlaneHit> hits;
  for (double t : roots) {
    if (!hits.empty() && std::abs(t - hits.back().t) <= 1e-12 * std::max(1.0, std::abs(t)))
      continue;
    hits.push_back({t, curve.PointAt(t)});
  }
  return hits;
}

Result<std::vector<CurveHit>> IntersectCurves(const BSplineCurve& a, const BSplineCurve& b,
                                              double relativeTolerance) {
  if (!(relativeTolerance > 0) || !std::isfinite(relativeTolerance))
    return Invalid("tolerance (" + FormatNumber(relativeTolerance) + ") is not > 0");
  kernel::AABB all = a.ControlBox();
  all.Extend(b.ControlBox());
  const double size = std::max(all.Diagonal(), 1e-300);
  const double tol = relativeTolerance * size;
  struct Pair {
    Piece p, q;
    int depth;
  };
  std::vector<Pair> work;
  const auto pa = DecomposeToBezier(a), pb = DecomposeToBezier(b);
  for (const auto& x : pa)
    for (const auto& y : pb) work.push_back({{x.curve, x.t0, x.t1}, {y.curve, y.t0, y.t1}, 0});
  std::vector<CurveHit> hits;
  int leaves = 0;
  auto grown = [&](const BezierCurve& c) {
    kernel::AABB box = c.ControlBox();
    box.min -= Vec3(tol);
    box.max += Vec3(tol);
    return box;
  };
  while (!work.empty()) {
    Pair w = std::move(work.back());
    work.pop_back();
    const kernel::AABB ba = grown(w.p.b), bb = grown(w.q.b);
    if (!ba.Overlaps(bb)) continue;
    const bool small = std::max(ba.Diagonal(), bb.Diagonal()) < 1e-3 * size;
    if (!small && w.depth < 40) {
      auto ha = w.p.b.Split(0.5).value();
      auto hb = w.q.b.Split(0.5).value();
      const double ma = 0.5 * (w.p.t0 + w.p.t1), mb = 0.5 * (w.q.t0 + w.q.t1);
      const Piece A[2] = {{ha.first, w.p.t0, ma}, {ha.second, ma, w.p.t1}};
      const Piece B[2] = {{hb.first, w.q.t0, mb}, {hb.second, mb, w.q.t1}};
      for (const auto& x : A)
        for (const auto& y : B) work.push_back({x, y, w.depth + 1});
      continue;
    }
    if (++leaves > 20000)
      return Error(ErrorCode::kGeometry, "curves overlap or are tangent along a stretch");
    // Gauss-Newton on a(s) - b(t) = 0 from the piece midpoints.
    double s = 0.5 * (w.p.t0 + w.p.t1), t = 0.5 * (w.q.t0 + w.q.t1);
    for (int it = 0; it < 50; ++it) {
      Vec3 A[2], B[2];
      a.DerivativesAt(s, 1, A);
      b.DerivativesAt(t, 1, B);
      const Vec3 r = A[0] - B[0];
      const double j11 = glm::dot(A[1], A[1]), j12 = -glm::dot(A[1], B[1]),
                   j22 = glm::dot(B[1], B[1]);
      const double g1 = glm::dot(A[1], r), g2 = -glm::dot(B[1], r);
      const double det = j11 * j22 - j12 * j12;
      if (!(std::abs(det) > 1e-300)) break;
      const double ds = -(j22 * g1 - j12 * g2) / det, dt = -(-j12 * g1 + j11 * g2) / det;
      s = std::clamp(s + ds, a.Domain().t0, a.Domain().t1);
      t = std::clamp(t + dt, b.Domain().t0, b.Domain().t1);
      if (std::abs(ds) + std::abs(dt) < 1e-16) break;
    }
    const Vec3 pa2 = a.PointAt(s), pb2 = b.PointAt(t);
    const double dist = glm::length(pa2 - pb2);
    if (dist > tol) continue;
    bool dup = false;
    for (const auto& h : hits)
      if (glm::length(h.point - pa2) <= std::max(10 * tol, 1e-12 * size)) dup = true;
    if (!dup) hits.push_back({s, t, 0.5 * (pa2 + pb2), dist});
  }
  std::sort(hits.begin(), hits.end(),
            [](const CurveHit& x, const CurveHit& y) { return x.s < y.s; });
  return hits;
}

}  // namespace coons::curves
