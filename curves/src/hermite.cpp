#include "coons/curves/hermite.h"

#include "format.h"

namespace coons::curves {

Vec3 EvaluateMatrixForm(const Matrix4& m, const std::array<Vec3, 4>& g, double t) {
  const double tv[4] = {t * t * t, t * t, t, 1.0};
  Vec3 r(0.0);
  for (int j = 0; j < 4; ++j) {
    double c = 0.0;
    for (int i = 0; i < 4; ++i) c += tv[i] * m[i][j];
    r += c * g[j];
  }
  return r;
}

Matrix4 CardinalMatrix(double tension) {
  const double s = (1.0 - tension) / 2.0;
  return {{{-s, 2 - s, s - 2, s}, {2 * s, s - 3, 3 - 2 * s, -s}, {-s, 0, s, 0}, {0, 1, 0, 0}}};
}

Result<BezierCurve> HermiteToBezier(const HermiteSegment& h) {
  const char* names[4] = {"p0", "p1", "t0", "t1"};
  const Vec3 v[4] = {h.p0, h.p1, h.t0, h.t1};
  for (int i = 0; i < 4; ++i) {
    if (!detail::Finite(v[i]))
      return detail::Invalid(std::string("Hermite ") + names[i] + " is " +
                             detail::FormatPoint(v[i]));
  }
  return BezierCurve::Create({h.p0, h.p0 + h.t0 / 3.0, h.p1 - h.t1 / 3.0, h.p1});
}

Vec3 EvaluateHermite(const HermiteSegment& h, double t) {
  return EvaluateMatrixForm(kHermiteMatrix, {h.p0, h.p1, h.t0, h.t1}, t);
}

}  // namespace coons::curves
