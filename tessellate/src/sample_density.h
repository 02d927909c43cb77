#pragma once
// Placement of samples along one parameter by equidistributing a density: the tessellator's
// rule for edge samples and for the grid lines of a patch.

#include <vector>

namespace coons::tessellate::detail {

/// A piecewise-constant density on [0, 1]: probes at positions x[0] = 0 < ... < x[n] = 1 and
/// the density rho[i] on interval [x[i], x[i+1]] (n values). Returns the number of intervals,
/// ceil(integral), at least `minIntervals`.
int IntervalCount(const std::vector<double>& x, const std::vector<double>& rho, int minIntervals);

/// `count` + 1 positions 0 = s[0] < ... < s[count] = 1 that split the integral of the density
/// into equal parts. Precondition: count >= 1, x and rho as IntervalCount.
std::vector<double> Equidistribute(const std::vector<double>& x, const std::vector<double>& rho,
                                   int count);

/// Interval densities from probe values: interval i takes max(v[i], v[i+1]) (conservative for
/// a density that varies slowly between probes).
std::vector<double> IntervalMax(const std::vector<double>& v);

}  // namespace coons::tessellate::detail
