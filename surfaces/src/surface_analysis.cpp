#include "coons/surfaces/surface_analysis.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "coons/curves/bspline_ops.h"
#include "coons/kernel/format.h"
#include "coons/surfaces/bspline_surface_ops.h"

namespace coons::surfaces {

namespace {

using kernel::FormatNumber;
Error Invalid(std::string m) { return Error(ErrorCode::kInvalidArgument, std::move(m)); }

}  // namespace

Result<SurfaceCurvature> Curvature(const BSplineSurface& s, double u, double v,
                                   DomainPolicy policy) {
  COONS_ASSIGN_OR_RETURN(std::vector<Vec3> d, s.Derivatives(u, v, 2, policy));
  // Layout [k * 3 + l] for d^(k+l) S / du^k dv^l.
  const Vec3 Su = d[3], Sv = d[1], Suu = d[6], Suv = d[4], Svv = d[2];
  const Vec3 cr = glm::cross(Su, Sv);
  const double len = glm::length(cr);
  if (!(len > 0))
    return Error(ErrorCode::kGeometry, "curvature undefined at (" + FormatNumber(u) + ", " +
                                           FormatNumber(v) + "): the surface is singular");
  SurfaceCurvature c;
  c.point = d[0];
  c.normal = cr / len;
  const double E = glm::dot(Su, Su), F = glm::dot(Su, Sv), G = glm::dot(Sv, Sv);
  const double L = glm::dot(Suu, c.normal), M = glm::dot(Suv, c.normal),
               N = glm::dot(Svv, c.normal);
  const double det = E * G - F * F;
  c.gaussian = (L * N - M * M) / det;
  c.mean = (E * N - 2 * F * M + G * L) / (2 * det);
  // The discriminant from the shape operator W = I^-1 II, not as H^2 - K: near an umbilic that
  // difference cancels to rounding noise whose square root is ~1e-8 relative, while
  // ((W11 - W22) / 2)^2 + W12 W21 keeps its products of small terms small.
  const double W11 = (G * L - F * M) / det, W12 = (G * M - F * N) / det,
               W21 = (E * M - F * L) / det, W22 = (E * N - F * M) / det;
  const double half = 0.5 * (W11 - W22);
  const double disc = std::sqrt(std::max(0.0, half * half + W12 * W21));
  c.k1 = c.mean + disc;
  c.k2 = c.mean - disc;
  const double scale = std::max({std::abs(c.k1), std::abs(c.k2), 1e-300});
  const Vec3 e1 = glm::normalize(Su);
  if (disc <= 1e-12 * scale) {
    c.dir1 = e1;
    c.dir2 = glm::cross(c.normal, e1);
    return c;
  }
  // (L - k E) a + (M - k F) b = 0 and (M - k F) a + (N - k G) b = 0: take the better row.
  auto direction = [&](double k) {
    const double a1 = L - k * E, b1 = M - k * F, a2 = M - k * F, b2 = N - k * G;
    const Vec3 t1 = -b1 * Su + a1 * Sv, t2 = -b2 * Su + a2 * Sv;
    const Vec3 t = glm::length(t1) >= glm::length(t2) ? t1 : t2;
    return glm::normalize(t);
  };
  c.dir1 = direction(c.k1);
  // dir2 orthogonal to dir1 in the tangent plane (principal directions are orthogonal).
  c.dir2 = glm::cross(c.normal, c.dir1);
  return c;
}

namespace {

// Parameters at `per` samples per span, at most kMax in total (then uniform over the domain).
std::vector<double> Samples(const std::vector<double>& knots, int degree, int num, int per) {
  constexpr int kMax = 512;
  const std::vector<double> interior = curves::InteriorBreakpoints(degree, knots, num);
  std::vector<double> b = {knots[degree]};
  b.insert(b.end(), interior.begin(), interior.end());
  b.push_back(knots[num]);
  std::vector<double> out;
  const int spans = static_cast<int>(b.size()) - 1;
  if (static_cast<long>(spans) * per + 1 > kMax) {
    for (int i = 0; i < kMax; ++i)
      out.push_back(b.front() + (b.back() - b.front()) * i / (kMax - 1));
    return out;
  }
  for (int i = 0; i < spans; ++i)
    for (int k = 0; k < per; ++k) out.push_back(b[i] + (b[i + 1] - b[i]) * k / per);
  out.push_back(b.back());
  return out;
}

// Newton on the gradient of |S - q|^2 / 2, clamped into the domain.
SurfaceClosestPoint Newton(const BSplineSurface& s, const Vec3& q, double u, double v) {
  const Interval du = s.DomainU(), dv = s.DomainV();
  for (int it = 0; it < 50; ++it) {
    const std::vector<Vec3> d = s.Derivatives(u, v, 2, DomainPolicy::kClamp).value();
    const Vec3 r = d[0] - q, Su = d[3], Sv = d[1];
    const double f = glm::dot(r, Su), g = glm::dot(r, Sv);
    const double a = glm::dot(Su, Su) + glm::dot(r, d[6]), b = glm::dot(Su, Sv) + glm::dot(r, d[4]),
                 c = glm::dot(Sv, Sv) + glm::dot(r, d[2]);
    const double det = a * c - b * b;
    double stepU, stepV;
    if (det > 1e-300 && a > 0) {
      stepU = (c * f - b * g) / det;
      stepV = (a * g - b * f) / det;
    } else {
      // Not a local minimum model: a gradient step scaled by the metric.
      const double e = std::max(glm::dot(Su, Su) + glm::dot(Sv, Sv), 1e-300);
      stepU = f / e;
      stepV = g / e;
    }
    const double nu = std::clamp(u - stepU, du.t0, du.t1), nv = std::clamp(v - stepV, dv.t0, dv.t1);
    const double moved = glm::length((nu - u) * Su) + glm::length((nv - v) * Sv);
    u = nu;
    v = nv;
    if (moved <= 1e-15 * (1.0 + glm::length(d[0]))) break;
  }
  const Vec3 p = s.Point(u, v, DomainPolicy::kClamp).value();
  return {u, v, p, glm::length(p - q)};
}

}  // namespace

Result<SurfaceClosestPoint> ClosestPointOn(const BSplineSurface& s, const Vec3& q,
                                           const ClosestPointOptions& options) {
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
    return Invalid("closest point query " + kernel::FormatPoint(q) + " is not finite");
  if (options.samplesPerSpan < 1 || options.samplesPerSpan > 64)
    return Invalid("samplesPerSpan (" + std::to_string(options.samplesPerSpan) +
                   ") outside [1, 64]");
  if (options.starts < 1) return Invalid("starts (" + std::to_string(options.starts) + ") < 1");
  const std::vector<double> us = Samples(s.KnotsU(), s.DegreeU(), s.NumU(), options.samplesPerSpan);
  const std::vector<double> vs = Samples(s.KnotsV(), s.DegreeV(), s.NumV(), options.samplesPerSpan);
  std::vector<Vec3> grid(us.size() * vs.size());
  COONS_RETURN_IF_ERROR(s.EvaluateGrid(us, vs, grid, DomainPolicy::kClamp));
  std::vector<std::pair<double, size_t>> order(grid.size());
  for (size_t i = 0; i < grid.size(); ++i) order[i] = {glm::length(grid[i] - q), i};
  const size_t k = std::min<size_t>(options.starts, order.size());
  std::partial_sort(order.begin(), order.begin() + k, order.end());
  SurfaceClosestPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < k; ++i) {
    const size_t g = order[i].second;
    const double u0 = us[g / vs.size()], v0 = vs[g % vs.size()];
    SurfaceClosestPoint r = Newton(s, q, u0, v0);
    if (order[i].first < r.distance) r = {u0, v0, grid[g], order[i].first};
    if (r.distance < best.distance) best = r;
  }
  return best;
}

namespace {

// A Bezier patch in homogeneous coordinates, (p+1) x (q+1), u outer.
struct HPatch {
  std::vector<Vec4> h;
  int depth = 0;
};

// Calls `strip` with the Bezier patches of each u-piece in turn (one strip at a time, so that
// a large surface never holds all of its patches at once).
template <typename Strip>
void ForEachBezierStrip(const BSplineSurface& s, const Strip& strip) {
  const int p = s.DegreeU(), q = s.DegreeV(), nu = s.NumU(), nv = s.NumV();
  const std::vector<Vec4> H = HomogeneousControlPoints(s);
  // cols[j][a]: the u-piece a of column j, p + 1 homogeneous points.
  std::vector<std::vector<std::vector<Vec4>>> cols(nv);
  std::vector<Vec4> column(nu);
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) column[i] = H[i * nv + j];
    const auto c = curves::BSplineCurve::FromHomogeneous(p, s.KnotsU(), column, true).value();
    for (const auto& piece : curves::DecomposeToBezier(c)) {
      std::vector<Vec4> h(p + 1);
      for (int k = 0; k <= p; ++k)
        h[k] = Vec4(piece.curve.ControlPoints()[k] * piece.curve.Weight(k), piece.curve.Weight(k));
      cols[j].push_back(std::move(h));
    }
  }
  const size_t A = cols[0].size();
  std::vector<Vec4> row(nv);
  for (size_t a = 0; a < A; ++a) {
    std::vector<std::vector<std::vector<Vec4>>> rows(p + 1);  // rows[i][b] = q + 1 points
    for (int i = 0; i <= p; ++i) {
      for (int j = 0; j < nv; ++j) row[j] = cols[j][a][i];
      const auto c = curves::BSplineCurve::FromHomogeneous(q, s.KnotsV(), row, true).value();
      for (const auto& piece : curves::DecomposeToBezier(c)) {
        std::vector<Vec4> h(q + 1);
        for (int k = 0; k <= q; ++k)
          h[k] =
              Vec4(piece.curve.ControlPoints()[k] * piece.curve.Weight(k), piece.curve.Weight(k));
        rows[i].push_back(std::move(h));
      }
    }
    std::vector<HPatch> out;
    for (size_t b = 0; b < rows[0].size(); ++b) {
      HPatch patch;
      patch.h.resize((p + 1) * (q + 1));
      for (int i = 0; i <= p; ++i)
        for (int l = 0; l <= q; ++l) patch.h[i * (q + 1) + l] = rows[i][b][l];
      out.push_back(std::move(patch));
    }
    strip(std::move(out));
  }
}

// de Casteljau halving of n + 1 points with stride `stride`, into lo and hi (same stride).
void Halve(const Vec4* in, int n, int stride, Vec4* lo, Vec4* hi) {
  Vec4 tmp[curves::kMaxDegree + 1];
  for (int k = 0; k <= n; ++k) tmp[k] = in[k * stride];
  for (int r = 0; r <= n; ++r) {
    lo[r * stride] = tmp[0];
    hi[(n - r) * stride] = tmp[n - r];
    for (int k = 0; k < n - r; ++k) tmp[k] = 0.5 * (tmp[k] + tmp[k + 1]);
  }
}

void Subdivide(const HPatch& P, int p, int q, HPatch out[4]) {
  const int w = q + 1;
  HPatch lo, hi;
  lo.h.resize(P.h.size());
  hi.h.resize(P.h.size());
  for (int j = 0; j <= q; ++j) Halve(&P.h[j], p, w, &lo.h[j], &hi.h[j]);
  const HPatch* halves[2] = {&lo, &hi};
  for (int k = 0; k < 2; ++k) {
    HPatch& a = out[2 * k];
    HPatch& b = out[2 * k + 1];
    a.h.resize(P.h.size());
    b.h.resize(P.h.size());
    for (int i = 0; i <= p; ++i) Halve(&halves[k]->h[i * w], q, 1, &a.h[i * w], &b.h[i * w]);
    a.depth = b.depth = P.depth + 1;
  }
}

kernel::AABB ControlBox(const HPatch& P) {
  kernel::AABB b;
  for (const Vec4& h : P.h) b.Extend(Vec3(h) / h.w);
  return b;
}

void ExtendCorners(const HPatch& P, int p, int q, kernel::AABB& box) {
  const int w = q + 1;
  for (int idx : {0, q, p * w, p * w + q}) box.Extend(Vec3(P.h[idx]) / P.h[idx].w);
}

bool Within(const kernel::AABB& b, const kernel::AABB& inner, double tol) {
  for (int a = 0; a < 3; ++a)
    if (b.min[a] < inner.min[a] - tol || b.max[a] > inner.max[a] + tol) return false;
  return true;
}

}  // namespace

Result<kernel::AABB> TightBoundingBox(const BSplineSurface& s, double relativeTolerance) {
  if (!std::isfinite(relativeTolerance) || !(relativeTolerance > 0))
    return Invalid("bounding box tolerance (" + FormatNumber(relativeTolerance) + ") is not > 0");
  const int p = s.DegreeU(), q = s.DegreeV();
  const double tol = relativeTolerance * s.ControlBox().Diagonal();
  // The box of known surface points starts from the corners of every patch (one pass), so that
  // the refinement below rarely subdivides a patch whose extremes lie elsewhere.
  kernel::AABB inner, outer;
  ForEachBezierStrip(s, [&](std::vector<HPatch> strip) {
    for (const auto& P : strip) ExtendCorners(P, p, q, inner);
  });
  // Bounded work: past the budget or the depth, a patch contributes its whole control box
  // (still a box that contains the surface).
  constexpr int kMaxDepth = 40;
  long budget = 1 << 18;
  ForEachBezierStrip(s, [&](std::vector<HPatch> stack) {
    while (!stack.empty()) {
      HPatch P = std::move(stack.back());
      stack.pop_back();
      const kernel::AABB cb = ControlBox(P);
      if (Within(cb, inner, tol) || P.depth >= kMaxDepth || --budget < 0) {
        outer.Extend(cb);
        continue;
      }
      HPatch kids[4];
      Subdivide(P, p, q, kids);
      for (auto& k : kids) {
        ExtendCorners(k, p, q, inner);
        stack.push_back(std::move(k));
      }
    }
  });
  // The leaves' control boxes contain the surface; they can only be tighter than `outer`.
  return outer;
}

}  // namespace coons::surfaces
