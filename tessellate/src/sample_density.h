#pragma once
// Placement of samples along one parameter by equidistributing a density: the tessellator's
// rule for edge samples and for the grid lines of a patch.

#include <vector>

namespace coons::tessellate::detail {

/// A piecewise-constant density on [0, 1]: probes at positions x[0] = 0 < ... < x[n] = 1 and
/// density values rho[i] at them; interval i carries max(rho[i], rho[i+1]), so that the
/// placement is conservative. Returns the number of intervals, ceil(integral), at least
/// `minIntervals`.
int IntervalCount(const std::vector<double>& x, const std::vector<double>& rho, int minIntervals);

/// `count` + 1 positions 0 = s[0] < ... < s[count] = 1 that split the integral of the density
/// into equal parts. Precondition: count >= 1, x and rho as IntervalCount.
std::vector<double> Equidistribute(const std::vector<double>& x, const std::vector<double>& rho,
                                   int count);

}  // namespace coons::tessellate::detail
