#include "coons/surfaces/bspline_surface.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "coons/kernel/format.h"
#include "span_cache.h"

namespace coons::surfaces {

using curves::kMaxDegree;

namespace {

using kernel::FormatNumber;
Error Invalid(std::string m) { return Error(ErrorCode::kInvalidArgument, std::move(m)); }
bool Finite(const Vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

double Binom(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

constexpr int kMaxSurfaceOrder = 8;

}  // namespace

Result<BSplineSurface> BSplineSurface::Create(int degreeU, int degreeV, std::vector<double> knotsU,
                                              std::vector<double> knotsV, int numU, int numV,
                                              std::vector<Vec3> controlPoints,
                                              std::vector<double> weights) {
  if (auto s = curves::ValidateKnots(degreeU, knotsU, numU); !s.ok())
    return Invalid("u: " + s.error().message());
  if (auto s = curves::ValidateKnots(degreeV, knotsV, numV); !s.ok())
    return Invalid("v: " + s.error().message());
  const size_t count = static_cast<size_t>(numU) * numV;
  if (controlPoints.size() != count) {
    return Invalid("control point count (" + std::to_string(controlPoints.size()) + ") != numU (" +
                   std::to_string(numU) + ") * numV (" + std::to_string(numV) + ")");
  }
  for (size_t i = 0; i < count; ++i) {
    if (!Finite(controlPoints[i])) {
      return Invalid("controlPoint[" + std::to_string(i / numV) + "][" + std::to_string(i % numV) +
                     "] is " + kernel::FormatPoint(controlPoints[i]));
    }
  }
  if (!weights.empty()) {
    if (weights.size() != count)
      return Invalid("weight count (" + std::to_string(weights.size()) +
                     ") != control point count (" + std::to_string(count) + ")");
    for (size_t i = 0; i < count; ++i) {
      if (!std::isfinite(weights[i]) || !(weights[i] > 0))
        return Invalid("weight[" + std::to_string(i / numV) + "][" + std::to_string(i % numV) +
                       "] (" + FormatNumber(weights[i]) + ") is not > 0");
    }
  }
  BSplineSurface s;
  s.degreeU_ = degreeU;
  s.degreeV_ = degreeV;
  s.numU_ = numU;
  s.numV_ = numV;
  s.knotsU_ = std::move(knotsU);
  s.knotsV_ = std::move(knotsV);
  s.points_ = std::move(controlPoints);
  s.weights_ = std::move(weights);
  s.homog_.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const double w = s.weights_.empty() ? 1.0 : s.weights_[i];
    s.homog_[i] = Vec4(s.points_[i] * w, w);
  }
  s.cache_ = std::make_shared<detail::SpanCache>();
  return s;
}

Result<BSplineSurface> BSplineSurface::CreateClampedUniform(int degreeU, int degreeV, int numU,
                                                            int numV,
                                                            std::vector<Vec3> controlPoints,
                                                            std::vector<double> weights) {
  if (numU <= degreeU || degreeU < 1 || degreeU > kMaxDegree)
    return Create(degreeU, degreeV, {}, {}, numU, numV, std::move(controlPoints),
                  std::move(weights));
  if (numV <= degreeV || degreeV < 1 || degreeV > kMaxDegree)
    return Create(degreeU, degreeV, curves::ClampedUniformKnots(degreeU, numU), {}, numU, numV,
                  std::move(controlPoints), std::move(weights));
  return Create(degreeU, degreeV, curves::ClampedUniformKnots(degreeU, numU),
                curves::ClampedUniformKnots(degreeV, numV), numU, numV, std::move(controlPoints),
                std::move(weights));
}

kernel::AABB BSplineSurface::ControlBox() const {
  kernel::AABB b;
  for (const auto& p : points_) b.Extend(p);
  return b;
}

Result<double> BSplineSurface::Check(double t, const Interval& d, const char* name,
                                     DomainPolicy policy) const {
  if (!std::isfinite(t)) return Invalid(std::string(name) + " is " + FormatNumber(t));
  if (d.Contains(t)) return t;
  if (policy == DomainPolicy::kError)
    return Invalid(std::string(name) + " " + FormatNumber(t) + " outside the domain [" +
                   FormatNumber(d.t0) + ", " + FormatNumber(d.t1) + "]");
  return std::clamp(t, d.t0, d.t1);
}

void BSplineSurface::DersAt(double u, double v, int d, std::span<Vec3> out) const {
  const int p = degreeU_, q = degreeV_;
  const int su = curves::FindSpan(p, knotsU_, numU_, u);
  const int sv = curves::FindSpan(q, knotsV_, numV_, v);
  std::vector<double> Nu((d + 1) * (p + 1)), Nv((d + 1) * (q + 1));
  curves::DersBasisFuns(su, u, p, d, knotsU_, Nu);
  curves::DersBasisFuns(sv, v, q, d, knotsV_, Nv);
  const int w = d + 1;
  std::vector<Vec4> A(w * w, Vec4(0.0));
  for (int k = 0; k <= d; ++k) {
    std::vector<Vec4> temp(q + 1, Vec4(0.0));
    for (int s = 0; s <= q; ++s)
      for (int r = 0; r <= p; ++r)
        temp[s] += Nu[k * (p + 1) + r] * homog_[(su - p + r) * numV_ + sv - q + s];
    for (int l = 0; l <= d - k; ++l)
      for (int s = 0; s <= q; ++s) A[k * w + l] += Nv[l * (q + 1) + s] * temp[s];
  }
  for (auto& o : out) o = Vec3(0.0);
  for (int k = 0; k <= d; ++k) {
    for (int l = 0; l <= d - k; ++l) {
      Vec3 val(A[k * w + l]);
      for (int j = 1; j <= l; ++j) val -= Binom(l, j) * A[j].w * out[k * w + l - j];
      for (int i = 1; i <= k; ++i) {
        val -= Binom(k, i) * A[i * w].w * out[(k - i) * w + l];
        Vec3 v2(0.0);
        for (int j = 1; j <= l; ++j) v2 += Binom(l, j) * A[i * w + j].w * out[(k - i) * w + l - j];
        val -= Binom(k, i) * v2;
      }
      out[k * w + l] = val / A[0].w;
    }
  }
}

bool BSplineSurface::InDomain(double u, double v) const {
  return u >= knotsU_[degreeU_] && u <= knotsU_[numU_] && v >= knotsV_[degreeV_] &&
         v <= knotsV_[numV_];
}

[[gnu::always_inline]] inline const detail::SpanTable* BSplineSurface::Table() const {
  return detail::GetTable(cache_.get(), [this] {
    return detail::BuildSpanTable(degreeU_, degreeV_, knotsU_, knotsV_, numU_, numV_, homog_,
                                  IsRational());
  });
}

Result<Vec3> BSplineSurface::Point(double u, double v, DomainPolicy policy) const {
  // In-domain parameters skip the Result-returning checks (false for NaN); the rest of the
  // work is out of line so that the fast path stays small.
  const detail::SpanTable* t = Table();
  if (t && InDomain(u, v)) {
    if (t->bicubicPolynomial) return detail::TablePointBicubic(*t, u, v);
    return detail::TablePoint(*t, u, v);
  }
  return PointSlow(u, v, policy);
}

Result<Vec3> BSplineSurface::PointSlow(double u, double v, DomainPolicy policy) const {
  COONS_ASSIGN_OR_RETURN(double uu, Check(u, DomainU(), "u", policy));
  COONS_ASSIGN_OR_RETURN(double vv, Check(v, DomainV(), "v", policy));
  if (const detail::SpanTable* t = Table()) return detail::TablePoint(*t, uu, vv);
  const int p = degreeU_, q = degreeV_;
  const int su = curves::FindSpan(p, knotsU_, numU_, uu);
  const int sv = curves::FindSpan(q, knotsV_, numV_, vv);
  double Nu[kMaxDegree + 1], Nv[kMaxDegree + 1];
  curves::BasisFuns(su, uu, p, knotsU_, Nu);
  curves::BasisFuns(sv, vv, q, knotsV_, Nv);
  Vec4 acc(0.0);
  for (int r = 0; r <= p; ++r) {
    Vec4 row(0.0);
    for (int s = 0; s <= q; ++s) row += Nv[s] * homog_[(su - p + r) * numV_ + sv - q + s];
    acc += Nu[r] * row;
  }
  return Vec3(acc) / acc.w;
}

Result<std::vector<Vec3>> BSplineSurface::Derivatives(double u, double v, int order,
                                                      DomainPolicy policy) const {
  if (order < 0 || order > kMaxSurfaceOrder)
    return Invalid("derivative order (" + std::to_string(order) + ") outside [0, 8]");
  COONS_ASSIGN_OR_RETURN(double uu, Check(u, DomainU(), "u", policy));
  COONS_ASSIGN_OR_RETURN(double vv, Check(v, DomainV(), "v", policy));
  std::vector<Vec3> out((order + 1) * (order + 1));
  DersAt(uu, vv, order, out);
  return out;
}

Result<SurfacePoint> BSplineSurface::PointD1(double u, double v, DomainPolicy policy) const {
  const detail::SpanTable* t = Table();
  if (t && InDomain(u, v)) {
    if (t->bicubicPolynomial) return detail::TablePointD1Bicubic(*t, u, v);
    return detail::TablePointD1(*t, u, v);
  }
  // Out of line so that the fast path above stays small.
  auto slow = [&]() __attribute__((noinline))->Result<SurfacePoint> {
    if (t) {
      COONS_ASSIGN_OR_RETURN(double uu, Check(u, DomainU(), "u", policy));
      COONS_ASSIGN_OR_RETURN(double vv, Check(v, DomainV(), "v", policy));
      return detail::TablePointD1(*t, uu, vv);
    }
    COONS_ASSIGN_OR_RETURN(auto d, Derivatives(u, v, 1, policy));
    return SurfacePoint{d[0], d[2], d[1]};
  };
  return slow();
}

Result<Vec3> BSplineSurface::Normal(double u, double v, DomainPolicy policy) const {
  COONS_ASSIGN_OR_RETURN(SurfacePoint sp, PointD1(u, v, policy));
  const Vec3 n = glm::cross(sp.du, sp.dv);
  const double l = glm::length(n);
  if (!(l > 0))
    return Error(ErrorCode::kGeometry,
                 "surface normal undefined at (" + FormatNumber(u) + ", " + FormatNumber(v) + ")");
  return n / l;
}

namespace {

// Per-parameter span and basis values along one direction, for grid evaluation.
struct AxisBasis {
  std::vector<int> first;  // index of the first non-zero basis function
  std::vector<double> N;   // (degree+1) values per parameter
  std::vector<double> dN;  // derivatives (only when requested)
};

Status BuildAxis(std::span<const double> ts, int degree, const std::vector<double>& knots, int num,
                 const Interval& d, const char* name, DomainPolicy policy, bool withD1,
                 AxisBasis& out) {
  const int w = degree + 1;
  out.first.resize(ts.size());
  out.N.resize(ts.size() * w);
  if (withD1) out.dN.resize(ts.size() * w);
  double ders[2 * (kMaxDegree + 1)];
  for (size_t i = 0; i < ts.size(); ++i) {
    double t = ts[i];
    if (!std::isfinite(t)) return Invalid(std::string(name) + " is " + FormatNumber(t));
    if (!d.Contains(t)) {
      if (policy == DomainPolicy::kError)
        return Invalid(std::string(name) + " " + FormatNumber(t) + " outside the domain [" +
                       FormatNumber(d.t0) + ", " + FormatNumber(d.t1) + "]");
      t = std::clamp(t, d.t0, d.t1);
    }
    const int span = curves::FindSpan(degree, knots, num, t);
    out.first[i] = span - degree;
    if (withD1) {
      curves::DersBasisFuns(span, t, degree, 1, knots, ders);
      for (int j = 0; j < w; ++j) {
        out.N[i * w + j] = ders[j];
        out.dN[i * w + j] = ders[w + j];
      }
    } else {
      curves::BasisFuns(span, t, degree, knots, std::span<double>(&out.N[i * w], w));
    }
  }
  return {};
}

template <int Q>
void GridRows(const AxisBasis& ua, const AxisBasis& va, int p, int qRuntime, int numV,
              const std::vector<Vec4>& homog, bool rational, size_t nu, size_t nv, Vec3* out) {
  const int q = Q > 0 ? Q : qRuntime;
  const int wq = q + 1;
  // Isocurve control points in structure-of-arrays form.
  std::vector<double> X(numV), Y(numV), Z(numV), W(numV);
  for (size_t a = 0; a < nu; ++a) {
    const double* Nu = &ua.N[a * (p + 1)];
    const int iu = ua.first[a];
    for (int j = 0; j < numV; ++j) {
      Vec4 acc(0.0);
      for (int r = 0; r <= p; ++r) acc += Nu[r] * homog[(iu + r) * numV + j];
      X[j] = acc.x;
      Y[j] = acc.y;
      Z[j] = acc.z;
      W[j] = acc.w;
    }
    Vec3* row = out + a * nv;
    for (size_t b = 0; b < nv; ++b) {
      const double* Nv = &va.N[b * wq];
      const int j0 = va.first[b];
      double x = 0, y = 0, z = 0;
      for (int s = 0; s < wq; ++s) {
        x += Nv[s] * X[j0 + s];
        y += Nv[s] * Y[j0 + s];
        z += Nv[s] * Z[j0 + s];
      }
      if (rational) {
        double w = 0;
        for (int s = 0; s < wq; ++s) w += Nv[s] * W[j0 + s];
        const double iw = 1.0 / w;
        x *= iw;
        y *= iw;
        z *= iw;
      }
      row[b] = Vec3(x, y, z);
    }
  }
}

// Isocurve of S and of S_u at one u, structure of arrays (x, y, z, w) per control column.
struct IsoSoA {
  std::vector<double> v[8];
  explicit IsoSoA(int n) {
    for (auto& a : v) a.assign(n, 0.0);
  }
};

template <int Q>
void GridRowsD1(const AxisBasis& ua, const AxisBasis& va, int p, int qRuntime, int numV,
                const std::vector<Vec4>& homog, bool rational, size_t nu, size_t nv,
                SurfacePoint* out) {
  const int q = Q > 0 ? Q : qRuntime;
  const int wq = q + 1;
  IsoSoA iso(numV);
  double* X = iso.v[0].data();
  double* Y = iso.v[1].data();
  double* Z = iso.v[2].data();
  double* W = iso.v[3].data();
  double* DX = iso.v[4].data();
  double* DY = iso.v[5].data();
  double* DZ = iso.v[6].data();
  double* DW = iso.v[7].data();
  for (size_t a = 0; a < nu; ++a) {
    const double* Nu = &ua.N[a * (p + 1)];
    const double* dNu = &ua.dN[a * (p + 1)];
    const int iu = ua.first[a];
    for (int j = 0; j < numV; ++j) {
      Vec4 acc(0.0), dacc(0.0);
      for (int r = 0; r <= p; ++r) {
        const Vec4& h = homog[(iu + r) * numV + j];
        acc += Nu[r] * h;
        dacc += dNu[r] * h;
      }
      X[j] = acc.x, Y[j] = acc.y, Z[j] = acc.z, W[j] = acc.w;
      DX[j] = dacc.x, DY[j] = dacc.y, DZ[j] = dacc.z, DW[j] = dacc.w;
    }
    SurfacePoint* row = out + a * nv;
    for (size_t b = 0; b < nv; ++b) {
      const double* Nv = &va.N[b * wq];
      const double* dNv = &va.dN[b * wq];
      const int j0 = va.first[b];
      double x = 0, y = 0, z = 0, ux = 0, uy = 0, uz = 0, vx = 0, vy = 0, vz = 0;
      for (int s = 0; s < wq; ++s) {
        const int j = j0 + s;
        x += Nv[s] * X[j], y += Nv[s] * Y[j], z += Nv[s] * Z[j];
        ux += Nv[s] * DX[j], uy += Nv[s] * DY[j], uz += Nv[s] * DZ[j];
        vx += dNv[s] * X[j], vy += dNv[s] * Y[j], vz += dNv[s] * Z[j];
      }
      SurfacePoint& o = row[b];
      if (!rational) {
        o.point = Vec3(x, y, z);
        o.du = Vec3(ux, uy, uz);
        o.dv = Vec3(vx, vy, vz);
        continue;
      }
      double w = 0, uw = 0, vw = 0;
      for (int s = 0; s < wq; ++s) {
        const int j = j0 + s;
        w += Nv[s] * W[j];
        uw += Nv[s] * DW[j];
        vw += dNv[s] * W[j];
      }
      const double iw = 1.0 / w;
      o.point = Vec3(x, y, z) * iw;
      // Quotient rule: (A' - w' S) / w.
      o.du = (Vec3(ux, uy, uz) - uw * o.point) * iw;
      o.dv = (Vec3(vx, vy, vz) - vw * o.point) * iw;
    }
  }
}

}  // namespace

Status BSplineSurface::EvaluateGrid(std::span<const double> us, std::span<const double> vs,
                                    std::span<Vec3> out, DomainPolicy policy) const {
  if (out.size() != us.size() * vs.size()) {
    return Invalid("output size (" + std::to_string(out.size()) +
                   ") != " + std::to_string(us.size()) + " x " + std::to_string(vs.size()));
  }
  AxisBasis ua, va;
  COONS_RETURN_IF_ERROR(BuildAxis(us, degreeU_, knotsU_, numU_, DomainU(), "u", policy, false, ua));
  COONS_RETURN_IF_ERROR(BuildAxis(vs, degreeV_, knotsV_, numV_, DomainV(), "v", policy, false, va));
  if (degreeV_ == 3) {
    GridRows<3>(ua, va, degreeU_, 3, numV_, homog_, IsRational(), us.size(), vs.size(), out.data());
  } else {
    GridRows<0>(ua, va, degreeU_, degreeV_, numV_, homog_, IsRational(), us.size(), vs.size(),
                out.data());
  }
  return {};
}

Status BSplineSurface::EvaluateGridD1(std::span<const double> us, std::span<const double> vs,
                                      std::span<SurfacePoint> out, DomainPolicy policy) const {
  if (out.size() != us.size() * vs.size()) {
    return Invalid("output size (" + std::to_string(out.size()) +
                   ") != " + std::to_string(us.size()) + " x " + std::to_string(vs.size()));
  }
  AxisBasis ua, va;
  COONS_RETURN_IF_ERROR(BuildAxis(us, degreeU_, knotsU_, numU_, DomainU(), "u", policy, true, ua));
  COONS_RETURN_IF_ERROR(BuildAxis(vs, degreeV_, knotsV_, numV_, DomainV(), "v", policy, true, va));
  if (degreeV_ == 3) {
    GridRowsD1<3>(ua, va, degreeU_, 3, numV_, homog_, IsRational(), us.size(), vs.size(),
                  out.data());
  } else {
    GridRowsD1<0>(ua, va, degreeU_, degreeV_, numV_, homog_, IsRational(), us.size(), vs.size(),
                  out.data());
  }
  return {};
}

Result<curves::BSplineCurve> BSplineSurface::IsoCurveU(double u) const {
  COONS_ASSIGN_OR_RETURN(double uu, Check(u, DomainU(), "u", DomainPolicy::kError));
  const int p = degreeU_;
  const int su = curves::FindSpan(p, knotsU_, numU_, uu);
  double Nu[kMaxDegree + 1];
  curves::BasisFuns(su, uu, p, knotsU_, Nu);
  std::vector<Vec4> h(numV_, Vec4(0.0));
  for (int j = 0; j < numV_; ++j)
    for (int r = 0; r <= p; ++r) h[j] += Nu[r] * homog_[(su - p + r) * numV_ + j];
  return curves::BSplineCurve::FromHomogeneous(degreeV_, knotsV_, h, IsRational());
}

}  // namespace coons::surfaces
