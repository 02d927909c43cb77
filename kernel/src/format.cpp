#include "coons/kernel/format.h"

#include <charconv>
#include <cmath>

namespace coons::kernel {

std::string FormatNumber(double v) {
  // to_chars writes "-nan" for a NaN with its sign bit set; the sign of a NaN means nothing.
  if (std::isnan(v)) return "nan";
  char buf[32];  // the longest shortest form, "-2.2250738585072014e-308", has 24 characters
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string FormatPoint(const Vec3& p) {
  return "(" + FormatNumber(p.x) + ", " + FormatNumber(p.y) + ", " + FormatNumber(p.z) + ")";
}

}  // namespace coons::kernel
