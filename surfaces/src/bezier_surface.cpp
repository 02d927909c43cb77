#include "coons/surfaces/bezier_surface.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "coons/kernel/format.h"
#include "span_cache.h"

namespace coons::surfaces {

namespace {

using kernel::FormatNumber;
Error Invalid(std::string m) { return Error(ErrorCode::kInvalidArgument, std::move(m)); }

// All Bernstein polynomials of degree n at t (NURBS Book A1.3).
void AllBernstein(int n, double t, double* B) {
  B[0] = 1.0;
  const double t1 = 1.0 - t;
  for (int j = 1; j <= n; ++j) {
    double saved = 0.0;
    for (int k = 0; k < j; ++k) {
      const double temp = B[k];
      B[k] = saved + t1 * temp;
      saved = t * temp;
    }
    B[j] = saved;
  }
}

Result<double> CheckUnit(double t, const char* name, DomainPolicy policy) {
  if (!std::isfinite(t)) return Invalid(std::string(name) + " is " + FormatNumber(t));
  if (t >= 0 && t <= 1) return t;
  if (policy == DomainPolicy::kError)
    return Invalid(std::string(name) + " " + FormatNumber(t) + " outside the domain [0, 1]");
  return std::clamp(t, 0.0, 1.0);
}

}  // namespace

namespace {

[[gnu::noinline]] Result<Vec3> PointSlow(const BezierSurface& s, const detail::SpanTable* t,
                                         double u, double v, DomainPolicy policy) {
  COONS_ASSIGN_OR_RETURN(double uu, CheckUnit(u, "u", policy));
  COONS_ASSIGN_OR_RETURN(double vv, CheckUnit(v, "v", policy));
  if (t) return detail::TablePoint(*t, uu, vv);
  return s.PointByDeCasteljau(uu, vv, policy);
}

}  // namespace

Result<BezierSurface> BezierSurface::Create(int degreeU, int degreeV,
                                            std::vector<Vec3> controlPoints,
                                            std::vector<double> weights) {
  if (degreeU < 1 || degreeU > curves::kMaxDegree || degreeV < 1 || degreeV > curves::kMaxDegree) {
    return Invalid("Bezier patch degrees (" + std::to_string(degreeU) + ", " +
                   std::to_string(degreeV) + ") outside [1, " + std::to_string(curves::kMaxDegree) +
                   "]");
  }
  const size_t count = static_cast<size_t>(degreeU + 1) * (degreeV + 1);
  if (controlPoints.size() != count) {
    return Invalid("control point count (" + std::to_string(controlPoints.size()) + ") != (" +
                   std::to_string(degreeU) + "+1) * (" + std::to_string(degreeV) + "+1)");
  }
  // The B-spline factory checks points and weights with the same rules and messages.
  std::vector<double> ku(2 * (degreeU + 1), 0.0), kv(2 * (degreeV + 1), 0.0);
  std::fill(ku.begin() + degreeU + 1, ku.end(), 1.0);
  std::fill(kv.begin() + degreeV + 1, kv.end(), 1.0);
  COONS_ASSIGN_OR_RETURN(BSplineSurface check,
                         BSplineSurface::Create(degreeU, degreeV, ku, kv, degreeU + 1, degreeV + 1,
                                                controlPoints, weights));
  (void)check;
  BezierSurface s;
  s.degreeU_ = degreeU;
  s.degreeV_ = degreeV;
  s.points_ = std::move(controlPoints);
  s.weights_ = std::move(weights);
  s.cache_ = std::make_shared<detail::SpanCache>();
  return s;
}

kernel::AABB BezierSurface::ControlBox() const {
  kernel::AABB b;
  for (const auto& p : points_) b.Extend(p);
  return b;
}

[[gnu::always_inline]] inline const detail::SpanTable* BezierSurface::Table() const {
  return detail::GetTable(cache_.get(), [this] {
    const int p = degreeU_, q = degreeV_;
    std::vector<double> ku(2 * (p + 1), 0.0), kv(2 * (q + 1), 0.0);
    std::fill(ku.begin() + p + 1, ku.end(), 1.0);
    std::fill(kv.begin() + q + 1, kv.end(), 1.0);
    std::vector<Vec4> h(points_.size());
    for (size_t i = 0; i < h.size(); ++i) {
      const double w = weights_.empty() ? 1.0 : weights_[i];
      h[i] = Vec4(points_[i] * w, w);
    }
    return detail::BuildSpanTable(p, q, ku, kv, p + 1, q + 1, h, IsRational());
  });
}

Result<Vec3> BezierSurface::Point(double u, double v, DomainPolicy policy) const {
  // In-domain parameters skip the Result-returning checks (false for NaN); the rest of the
  // work is out of line so that the fast path stays small.
  const detail::SpanTable* t = Table();
  if (t && u >= 0 && u <= 1 && v >= 0 && v <= 1) {
    if (t->bicubicPolynomial) return detail::TablePointBicubic(*t, u, v);
    return detail::TablePoint(*t, u, v);
  }
  return PointSlow(*this, t, u, v, policy);
}

Result<Vec3> BezierSurface::PointByDeCasteljau(double u, double v, DomainPolicy policy) const {
  COONS_ASSIGN_OR_RETURN(double uu, CheckUnit(u, "u", policy));
  COONS_ASSIGN_OR_RETURN(double vv, CheckUnit(v, "v", policy));
  const int p = degreeU_, q = degreeV_;
  Vec4 rows[curves::kMaxDegree + 1], col[curves::kMaxDegree + 1];
  for (int i = 0; i <= p; ++i) {
    for (int j = 0; j <= q; ++j) {
      const double w = weights_.empty() ? 1.0 : weights_[i * (q + 1) + j];
      col[j] = Vec4(points_[i * (q + 1) + j] * w, w);
    }
    for (int k = 1; k <= q; ++k)
      for (int j = 0; j <= q - k; ++j) col[j] = (1.0 - vv) * col[j] + vv * col[j + 1];
    rows[i] = col[0];
  }
  for (int k = 1; k <= p; ++k)
    for (int i = 0; i <= p - k; ++i) rows[i] = (1.0 - uu) * rows[i] + uu * rows[i + 1];
  return Vec3(rows[0]) / rows[0].w;
}

BSplineSurface BezierSurface::ToBSpline() const {
  std::vector<double> ku(2 * (degreeU_ + 1), 0.0), kv(2 * (degreeV_ + 1), 0.0);
  std::fill(ku.begin() + degreeU_ + 1, ku.end(), 1.0);
  std::fill(kv.begin() + degreeV_ + 1, kv.end(), 1.0);
  return BSplineSurface::Create(degreeU_, degreeV_, ku, kv, degreeU_ + 1, degreeV_ + 1, points_,
                                weights_)
      .value();
}

Result<std::vector<Vec3>> BezierSurface::Derivatives(double u, double v, int order,
                                                     DomainPolicy policy) const {
  return ToBSpline().Derivatives(u, v, order, policy);
}

Result<SurfacePoint> BezierSurface::PointD1(double u, double v, DomainPolicy policy) const {
  const detail::SpanTable* t = Table();
  if (t && u >= 0 && u <= 1 && v >= 0 && v <= 1) {
    if (t->bicubicPolynomial) return detail::TablePointD1Bicubic(*t, u, v);
    return detail::TablePointD1(*t, u, v);
  }
  // Out of line so that the fast path above stays small.
  auto slow = [&]() __attribute__((noinline))->Result<SurfacePoint> {
    if (t) {
      COONS_ASSIGN_OR_RETURN(double uu, CheckUnit(u, "u", policy));
      COONS_ASSIGN_OR_RETURN(double vv, CheckUnit(v, "v", policy));
      return detail::TablePointD1(*t, uu, vv);
    }
    return ToBSpline().PointD1(u, v, policy);
  };
  return slow();
}

Status BezierSurface::EvaluateGrid(std::span<const double> us, std::span<const double> vs,
                                   std::span<Vec3> out, DomainPolicy policy) const {
  if (out.size() != us.size() * vs.size()) {
    return Invalid("output size (" + std::to_string(out.size()) +
                   ") != " + std::to_string(us.size()) + " x " + std::to_string(vs.size()));
  }
  const int p = degreeU_, q = degreeV_, wq = q + 1;
  std::vector<double> Bv(vs.size() * wq);
  for (size_t b = 0; b < vs.size(); ++b) {
    COONS_ASSIGN_OR_RETURN(double t, CheckUnit(vs[b], "v", policy));
    AllBernstein(q, t, &Bv[b * wq]);
  }
  std::vector<double> us2(us.size());
  for (size_t a = 0; a < us.size(); ++a) {
    COONS_ASSIGN_OR_RETURN(us2[a], CheckUnit(us[a], "u", policy));
  }
  const bool rational = IsRational();
  std::vector<double> X(wq), Y(wq), Z(wq), W(wq);
  double Bu[curves::kMaxDegree + 1];
  for (size_t a = 0; a < us.size(); ++a) {
    AllBernstein(p, us2[a], Bu);
    for (int j = 0; j <= q; ++j) {
      Vec4 acc(0.0);
      for (int i = 0; i <= p; ++i) {
        const double w = rational ? weights_[i * wq + j] : 1.0;
        acc += Bu[i] * Vec4(points_[i * wq + j] * w, w);
      }
      X[j] = acc.x;
      Y[j] = acc.y;
      Z[j] = acc.z;
      W[j] = acc.w;
    }
    Vec3* row = out.data() + a * vs.size();
    if (q == 3 && !rational) {
      for (size_t b = 0; b < vs.size(); ++b) {
        const double* B = &Bv[b * 4];
        row[b] = Vec3(B[0] * X[0] + B[1] * X[1] + B[2] * X[2] + B[3] * X[3],
                      B[0] * Y[0] + B[1] * Y[1] + B[2] * Y[2] + B[3] * Y[3],
                      B[0] * Z[0] + B[1] * Z[1] + B[2] * Z[2] + B[3] * Z[3]);
      }
      continue;
    }
    for (size_t b = 0; b < vs.size(); ++b) {
      const double* B = &Bv[b * wq];
      double x = 0, y = 0, z = 0, w = 0;
      for (int j = 0; j < wq; ++j) {
        x += B[j] * X[j];
        y += B[j] * Y[j];
        z += B[j] * Z[j];
        w += B[j] * W[j];
      }
      row[b] = rational ? Vec3(x, y, z) / w : Vec3(x, y, z);
    }
  }
  return {};
}

Status BezierSurface::EvaluateGridD1(std::span<const double> us, std::span<const double> vs,
                                     std::span<SurfacePoint> out, DomainPolicy policy) const {
  return ToBSpline().EvaluateGridD1(us, vs, out, policy);
}

}  // namespace coons::surfaces
