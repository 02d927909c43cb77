#pragma once
// Binary operators on two numbers, the evaluator's fast path (private to io).
//
// ApplyBinary gives the same results (it calls ModNumbers for %); this path only skips the
// OpResult and the dispatch over value types, which dominate arithmetic-heavy scenes.

#include <cmath>
#include <cstdint>

#include "value.h"

namespace coons::io::scad {

/// OpenSCAD's % on numbers: std::fmod. Integral operands below 2^53 take integer division,
/// whose result is exact and equal to fmod's (same sign as x; -0 kept for a zero result).
inline double ModNumbers(double x, double y) {
  constexpr double kExact = 9007199254740992.0;  // 2^53
  if (std::fabs(x) < kExact && std::fabs(y) < kExact && y != 0 && x == std::trunc(x) &&
      y == std::trunc(y)) {
    const std::int64_t r = static_cast<std::int64_t>(x) % static_cast<std::int64_t>(y);
    return r == 0 ? std::copysign(0.0, x) : static_cast<double>(r);
  }
  return std::fmod(x, y);
}

/// a op b for two numbers into `out`, or false for the operators this path leaves to
/// ApplyBinary (bitwise operators and shifts).
[[gnu::always_inline]] inline bool ApplyNumbers(BinaryOp op, double a, double b, Value& out) {
  switch (op) {
    case BinaryOp::kAdd:
      out = Value::Number(a + b);
      return true;
    case BinaryOp::kSub:
      out = Value::Number(a - b);
      return true;
    case BinaryOp::kMul:
      out = Value::Number(a * b);
      return true;
    case BinaryOp::kDiv:
      out = Value::Number(a / b);
      return true;
    case BinaryOp::kMod:
      out = Value::Number(ModNumbers(a, b));
      return true;
    case BinaryOp::kPow:
      out = Value::Number(std::pow(a, b));
      return true;
    case BinaryOp::kLess:
      out = Value::Bool(a < b);
      return true;
    case BinaryOp::kLessEqual:
      out = Value::Bool(a <= b);
      return true;
    case BinaryOp::kGreater:
      out = Value::Bool(a > b);
      return true;
    case BinaryOp::kGreaterEqual:
      out = Value::Bool(a >= b);
      return true;
    case BinaryOp::kEqual:
      out = Value::Bool(a == b);
      return true;
    case BinaryOp::kNotEqual:
      out = Value::Bool(!(a == b));
      return true;
    default:
      return false;
  }
}

}  // namespace coons::io::scad
