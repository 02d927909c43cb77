#pragma once
// Private helpers for error messages.

#include <string>

#include "coons/kernel/error.h"
#include "coons/kernel/format.h"
#include "coons/kernel/math.h"

namespace coons::curves::detail {

using kernel::FormatNumber;
using kernel::FormatPoint;
inline Error Invalid(std::string message) {
  return Error(ErrorCode::kInvalidArgument, std::move(message));
}
inline bool Finite(const kernel::Vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

}  // namespace coons::curves::detail
