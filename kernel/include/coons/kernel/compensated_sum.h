#pragma once
// Neumaier's compensated summation, for sums of many terms of both signs (volumes, solid
// angles) whose plain sum would lose the digits that matter.

#include <cmath>

namespace coons::kernel {

/// Accumulates doubles with a running error term; Value() is the compensated total.
struct CompensatedSum {
  double sum = 0.0;
  double c = 0.0;
  void Add(double x) {
    double t = sum + x;
    c += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  double Value() const { return sum + c; }
};

}  // namespace coons::kernel
