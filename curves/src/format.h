#pragma once
// Private helpers that quote values in error messages.

#include <cstdio>
#include <string>

#include "coons/kernel/error.h"
#include "coons/kernel/math.h"

namespace coons::curves::detail {

/// Shortest round-trippable-looking text for a double ("3", "0.25", "nan", "inf").
inline std::string Fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}
inline std::string Fmt(const kernel::Vec3& v) {
  return "(" + Fmt(v.x) + ", " + Fmt(v.y) + ", " + Fmt(v.z) + ")";
}
inline Error Invalid(std::string message) {
  return Error(ErrorCode::kInvalidArgument, std::move(message));
}
inline bool Finite(const kernel::Vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

}  // namespace coons::curves::detail
