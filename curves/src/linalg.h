#pragma once
// Small dense linear algebra for fitting and splines (private).

#include <cmath>
#include <vector>

#include "coons/kernel/math.h"

namespace coons::curves::detail {

/// Solves A X = B (A n x n row-major, B n right-hand sides of Vec3) by Gaussian elimination
/// with partial pivoting. Returns false if A is numerically singular.
inline bool SolveDense(std::vector<double> a, std::vector<kernel::Vec3>& b, int n) {
  for (int col = 0; col < n; ++col) {
    int piv = col;
    for (int r = col + 1; r < n; ++r)
      if (std::abs(a[r * n + col]) > std::abs(a[piv * n + col])) piv = r;
    if (std::abs(a[piv * n + col]) < 1e-300) return false;
    if (piv != col) {
      for (int c = 0; c < n; ++c) std::swap(a[piv * n + c], a[col * n + c]);
      std::swap(b[piv], b[col]);
    }
    const double inv = 1.0 / a[col * n + col];
    for (int r = col + 1; r < n; ++r) {
      const double f = a[r * n + col] * inv;
      if (f == 0.0) continue;
      for (int c = col; c < n; ++c) a[r * n + c] -= f * a[col * n + c];
      b[r] -= f * b[col];
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    kernel::Vec3 s = b[r];
    for (int c = r + 1; c < n; ++c) s -= a[r * n + c] * b[c];
    b[r] = s / a[r * n + r];
  }
  return true;
}

}  // namespace coons::curves::detail
