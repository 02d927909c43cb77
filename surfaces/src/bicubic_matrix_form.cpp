#include "coons/surfaces/bicubic_matrix_form.h"

namespace coons::surfaces {

using kernel::Vec3;

Vec3 EvaluateBicubicMatrixForm(const curves::Matrix4& m, const GeometryMatrix& g, double u,
                               double v) {
  const double U[4] = {u * u * u, u * u, u, 1.0}, V[4] = {v * v * v, v * v, v, 1.0};
  // a = U M and b = V M (so M^T V^T = b^T), then P = sum_ij a_i G_ij b_j.
  double a[4] = {0, 0, 0, 0}, b[4] = {0, 0, 0, 0};
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 4; ++k) {
      a[j] += U[k] * m[k][j];
      b[j] += V[k] * m[k][j];
    }
  Vec3 p(0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p += a[i] * b[j] * g[i][j];
  return p;
}

Vec3 EvaluateBicubicBezier(const std::array<Vec3, 16>& controlPoints, double u, double v) {
  GeometryMatrix g;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) g[i][j] = controlPoints[i * 4 + j];
  return EvaluateBicubicMatrixForm(curves::kBezierMatrix, g, u, v);
}

}  // namespace coons::surfaces
