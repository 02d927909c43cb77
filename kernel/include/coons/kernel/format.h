#pragma once
// How messages quote numbers: one format for every module, so that a value reads the same in
// every error.

#include <string>

#include "coons/kernel/math.h"

namespace coons::kernel {

/// The shortest text that reads back as exactly `v` (std::to_chars): 0.1 is "0.1", -2.5 is
/// "-2.5", 3 is "3", 1e-300 is "1e-300"; "inf", "-inf" and "nan" (any NaN) for the others.
std::string FormatNumber(double v);

/// "(x, y, z)" with each coordinate as FormatNumber gives it.
std::string FormatPoint(const Vec3& p);

}  // namespace coons::kernel
