#pragma once
// The three boolean operations, shared by every boolean engine (exact, BSP).

namespace coons::csg {

enum class BooleanOp { kUnion, kDifference, kIntersection };

/// "union", "difference" or "intersection".
inline const char* ToString(BooleanOp op) {
  switch (op) {
    case BooleanOp::kUnion:
      return "union";
    case BooleanOp::kDifference:
      return "difference";
    case BooleanOp::kIntersection:
      return "intersection";
  }
  return "?";
}

}  // namespace coons::csg
