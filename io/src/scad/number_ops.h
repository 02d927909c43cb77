#pragma once
// Binary operators on two numbers, the evaluator's fast path (private to io).
//
// ApplyBinary gives the same results (it calls ModNumbers for %); this path only skips the
// OpResult and the dispatch over value types, which dominate arithmetic-heavy scenes.

#include <cmath>
#include <cstdint>
#include <optional>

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

/// a op b for two numbers, or nullopt for the operators this path leaves to ApplyBinary
/// (bitwise operators and shifts).
inline std::optional<Value> ApplyNumbers(BinaryOp op, double a, double b) {
  switch (op) {
    case BinaryOp::kAdd:
      return Value::Number(a + b);
    case BinaryOp::kSub:
      return Value::Number(a - b);
    case BinaryOp::kMul:
      return Value::Number(a * b);
    case BinaryOp::kDiv:
      return Value::Number(a / b);
    case BinaryOp::kMod:
      return Value::Number(ModNumbers(a, b));
    case BinaryOp::kPow:
      return Value::Number(std::pow(a, b));
    case BinaryOp::kLess:
      return Value::Bool(a < b);
    case BinaryOp::kLessEqual:
      return Value::Bool(a <= b);
    case BinaryOp::kGreater:
      return Value::Bool(a > b);
    case BinaryOp::kGreaterEqual:
      return Value::Bool(a >= b);
    case BinaryOp::kEqual:
      return Value::Bool(a == b);
    case BinaryOp::kNotEqual:
      return Value::Bool(!(a == b));
    default:
      return std::nullopt;
  }
}

}  // namespace coons::io::scad
