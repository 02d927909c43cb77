#pragma once
// Values of the scene language and constant arithmetic on them (private to io).

#include <string>
#include <vector>

#include "coons/kernel/error.h"
#include "coons/kernel/result.h"

namespace coons::io {

struct SceneValue {
  enum class Type { kUndef, kBool, kNumber, kString, kVector };
  Type type = Type::kUndef;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<SceneValue> items;
  FileLoc loc;

  static SceneValue Number(double v, FileLoc loc);
  static SceneValue Bool(bool v, FileLoc loc);

  bool IsNumber() const { return type == Type::kNumber; }
  bool IsVector() const { return type == Type::kVector; }
  /// True for a vector of `n` numbers (any n when n < 0).
  bool IsNumberVector(int n = -1) const;
  /// OpenSCAD truthiness (undef, false, 0, "" and [] are false).
  bool Truthy() const;
  /// A short rendering for messages: -2.5, "abc", [1, 2, 3], undef, true.
  std::string Describe() const;
};

/// Applies a binary operator (+ - * / %) to constants. Vectors add and subtract elementwise
/// and scale by numbers, as in OpenSCAD. Errors: kInvalidArgument at `loc` for operand types
/// the operator does not take.
Result<SceneValue> ApplyBinary(const std::string& op, const SceneValue& a, const SceneValue& b,
                               const FileLoc& loc);
/// Unary minus / plus / not. Errors as ApplyBinary.
Result<SceneValue> ApplyUnary(const std::string& op, const SceneValue& a, const FileLoc& loc);

}  // namespace coons::io
