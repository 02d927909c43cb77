#pragma once
// A small dense LU factorization with partial pivoting, for the interpolation systems of
// lofting (one factorization, solved for every control-point column).

#include <cmath>
#include <utility>
#include <vector>

#include "coons/kernel/math.h"

namespace coons::surfaces::detail {

class DenseLu {
 public:
  /// Factors the n x n row-major matrix a. Returns false when a pivot is below 1e-14 (singular).
  bool Factor(std::vector<double> a, int n) {
    a_ = std::move(a);
    n_ = n;
    perm_.resize(n);
    for (int i = 0; i < n; ++i) perm_[i] = i;
    for (int k = 0; k < n; ++k) {
      int best = k;
      for (int i = k + 1; i < n; ++i)
        if (std::abs(a_[i * n + k]) > std::abs(a_[best * n + k])) best = i;
      if (!(std::abs(a_[best * n + k]) > 1e-14)) return false;
      if (best != k) {
        for (int j = 0; j < n; ++j) std::swap(a_[k * n + j], a_[best * n + j]);
        std::swap(perm_[k], perm_[best]);
      }
      for (int i = k + 1; i < n; ++i) {
        const double f = a_[i * n + k] /= a_[k * n + k];
        for (int j = k + 1; j < n; ++j) a_[i * n + j] -= f * a_[k * n + j];
      }
    }
    return true;
  }
  /// Solves A x = b (b indexed like the original rows).
  std::vector<kernel::Vec4> Solve(const std::vector<kernel::Vec4>& b) const {
    const int n = n_;
    std::vector<kernel::Vec4> x(n);
    for (int i = 0; i < n; ++i) {
      kernel::Vec4 s = b[perm_[i]];
      for (int j = 0; j < i; ++j) s -= a_[i * n + j] * x[j];
      x[i] = s;
    }
    for (int i = n - 1; i >= 0; --i) {
      kernel::Vec4 s = x[i];
      for (int j = i + 1; j < n; ++j) s -= a_[i * n + j] * x[j];
      x[i] = s / a_[i * n + i];
    }
    return x;
  }

 private:
  std::vector<double> a_;
  std::vector<int> perm_;
  int n_ = 0;
};

}  // namespace coons::surfaces::detail
