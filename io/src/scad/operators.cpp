// ApplyBinary / ApplyUnary: OpenSCAD's operators on values.
//
// The rules and the warning texts follow OpenSCAD's development branch (src/core/Value.cc):
// an operator on types it is not defined for gives undef and the warning "undefined operation
// (bool * bool)"; vector arithmetic recurses elementwise, and undefined element results stay
// in the vector without a warning, as they do in OpenSCAD.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "number_ops.h"
#include "value.h"

namespace coons::io::scad {

namespace {

OpResult Ok(Value v) { return {std::move(v), false, {}}; }
OpResult Undefined(std::string warning) { return {Value(), true, std::move(warning)}; }

// Elementwise operators recurse into nested vectors; past this depth (far beyond any real
// model, within the evaluator's stack) they give undef with a warning instead of exhausting
// the stack.
constexpr int kMaxNesting = 100000;

OpResult TooDeep() {
  return Undefined("vector nested more than " + std::to_string(kMaxNesting) +
                   " deep in an operation");
}

OpResult UndefinedOperation(const char* op, const Value& a, const Value& b) {
  std::string text = "undefined operation (";
  text += a.TypeName();
  text += ' ';
  text += op;
  text += ' ';
  text += b.TypeName();
  text += ')';
  return Undefined(std::move(text));
}

// OpenSCAD's Value::toInt64: truncation; out-of-range and NaN become INT64_MIN as the x86
// conversion OpenSCAD relies on gives them.
std::int64_t ToInt64(double d) {
  const double t = std::trunc(d);
  if (!(t >= -9223372036854775808.0 && t < 9223372036854775808.0)) {
    return std::numeric_limits<std::int64_t>::min();
  }
  return static_cast<std::int64_t>(t);
}

using Vector = Value::Vector;

template <typename F>
Value Elementwise(const Vector& a, const Vector& b, F f) {
  Vector out;
  const std::size_t n = std::min(a.size(), b.size());
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(f(a[i], b[i]));
  return Value::Vec(std::move(out));
}

template <typename F>
Value Each(const Vector& a, F f) {
  Vector out;
  out.reserve(a.size());
  for (const Value& x : a) out.push_back(f(x));
  return Value::Vec(std::move(out));
}

OpResult Add(const Value& a, const Value& b, int depth = 0) {
  if (depth > kMaxNesting) return TooDeep();
  if (a.IsNumber() && b.IsNumber()) return Ok(Value::Number(a.AsNumber() + b.AsNumber()));
  if (a.IsVector() && b.IsVector()) {
    return Ok(Elementwise(a.AsVector(), b.AsVector(), [depth](const Value& x, const Value& y) {
      return Add(x, y, depth + 1).value;
    }));
  }
  return UndefinedOperation("+", a, b);
}

OpResult Sub(const Value& a, const Value& b, int depth = 0) {
  if (depth > kMaxNesting) return TooDeep();
  if (a.IsNumber() && b.IsNumber()) return Ok(Value::Number(a.AsNumber() - b.AsNumber()));
  if (a.IsVector() && b.IsVector()) {
    return Ok(Elementwise(a.AsVector(), b.AsVector(), [depth](const Value& x, const Value& y) {
      return Sub(x, y, depth + 1).value;
    }));
  }
  return UndefinedOperation("-", a, b);
}

OpResult Mul(const Value& a, const Value& b, int depth = 0);

// Every row of `m` a vector of `cols` numbers? Reports the first problem as OpenSCAD does.
OpResult VectorTimesMatrix(const Vector& v, const Vector& m) {
  const std::size_t cols = m[0].IsVector() ? m[0].AsVector().size() : 0;
  Vector out;
  out.reserve(cols);
  for (std::size_t i = 0; i < cols; ++i) {
    double sum = 0.0;
    for (std::size_t j = 0; j < v.size(); ++j) {
      if (!m[j].IsVector() || m[j].AsVector().size() != cols) {
        return Undefined("Matrix must be rectangular. Problem at row " + std::to_string(j));
      }
      if (!v[j].IsNumber()) {
        return Undefined("Vector must contain only numbers. Problem at index " + std::to_string(j));
      }
      const Value& e = m[j].AsVector()[i];
      if (!e.IsNumber()) {
        return Undefined("Matrix must contain only numbers. Problem at row " + std::to_string(j) +
                         ", col " + std::to_string(i));
      }
      sum += v[j].AsNumber() * e.AsNumber();
    }
    out.push_back(Value::Number(sum));
  }
  return Ok(Value::Vec(std::move(out)));
}

OpResult MatrixTimesVector(const Vector& m, const Vector& v) {
  Vector out;
  out.reserve(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (!m[i].IsVector() || m[i].AsVector().size() != v.size()) {
      return Undefined("Matrix must be rectangular. Problem at row " + std::to_string(i));
    }
    const Vector& row = m[i].AsVector();
    double sum = 0.0;
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (!row[j].IsNumber()) {
        return Undefined("Matrix must contain only numbers. Problem at row " + std::to_string(i) +
                         ", col " + std::to_string(j));
      }
      if (!v[j].IsNumber()) {
        return Undefined("Vector must contain only numbers. Problem at index " + std::to_string(j));
      }
      sum += row[j].AsNumber() * v[j].AsNumber();
    }
    out.push_back(Value::Number(sum));
  }
  return Ok(Value::Vec(std::move(out)));
}

OpResult Dot(const Vector& a, const Vector& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].IsNumber() || !b[i].IsNumber()) return UndefinedOperation("*", a[i], b[i]);
    sum += a[i].AsNumber() * b[i].AsNumber();
  }
  return Ok(Value::Number(sum));
}

OpResult MatrixTimesMatrix(const Vector& a, const Vector& b) {
  Vector out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t rowSize = a[i].IsVector() ? a[i].AsVector().size() : 0;
    if (rowSize != b.size()) {
      return Undefined(
          "matrix*matrix left operand row length does not match right operand row count (" +
          std::to_string(rowSize) + " != " + std::to_string(b.size()) + ") at row " +
          std::to_string(i));
    }
    OpResult row = VectorTimesMatrix(a[i].AsVector(), b);
    if (row.undefinedOperation) {
      row.warning += "\n\twhile processing left operand at row " + std::to_string(i);
      return row;
    }
    out.push_back(std::move(row.value));
  }
  return Ok(Value::Vec(std::move(out)));
}

OpResult MulVectors(const Vector& a, const Vector& b) {
  if (a.empty() || b.empty()) return Undefined("Multiplication is undefined on empty vectors");
  const Value& a0 = a[0];
  const Value& b0 = b[0];
  auto sizes = [](std::size_t x, std::size_t y) {
    return "(" + std::to_string(x) + " != " + std::to_string(y) + ")";
  };
  if (a0.IsNumber()) {
    if (b0.IsNumber()) {
      if (a.size() == b.size()) return Dot(a, b);
      return Undefined("vector*vector requires matching lengths " + sizes(a.size(), b.size()));
    }
    if (b0.IsVector()) {
      if (a.size() == b.size()) return VectorTimesMatrix(a, b);
      return Undefined("vector*matrix requires vector length to match matrix row count " +
                       sizes(a.size(), b.size()));
    }
  } else if (a0.IsVector()) {
    const std::size_t cols = a0.AsVector().size();
    if (b0.IsNumber()) {
      if (cols == b.size()) return MatrixTimesVector(a, b);
      return Undefined("matrix*vector requires matrix column count to match vector length " +
                       sizes(cols, b.size()));
    }
    if (b0.IsVector()) {
      if (cols == b.size()) return MatrixTimesMatrix(a, b);
      return Undefined(
          "matrix*matrix requires left operand column count to match right operand row count " +
          sizes(cols, b.size()));
    }
  }
  return Undefined(std::string("undefined vector*vector multiplication where first elements are "
                               "types ") +
                   a0.TypeName() + " and " + b0.TypeName());
}

OpResult Mul(const Value& a, const Value& b, int depth) {
  if (depth > kMaxNesting) return TooDeep();
  if (a.IsNumber() && b.IsNumber()) return Ok(Value::Number(a.AsNumber() * b.AsNumber()));
  if (a.IsVector() && b.IsNumber()) {
    return Ok(
        Each(a.AsVector(), [&b, depth](const Value& x) { return Mul(x, b, depth + 1).value; }));
  }
  if (a.IsNumber() && b.IsVector()) {
    return Ok(
        Each(b.AsVector(), [&a, depth](const Value& x) { return Mul(x, a, depth + 1).value; }));
  }
  if (a.IsVector() && b.IsVector()) return MulVectors(a.AsVector(), b.AsVector());
  return UndefinedOperation("*", a, b);
}

OpResult Div(const Value& a, const Value& b, int depth = 0) {
  if (depth > kMaxNesting) return TooDeep();
  if (a.IsNumber() && b.IsNumber()) return Ok(Value::Number(a.AsNumber() / b.AsNumber()));
  if (a.IsVector() && b.IsNumber()) {
    return Ok(
        Each(a.AsVector(), [&b, depth](const Value& x) { return Div(x, b, depth + 1).value; }));
  }
  if (a.IsNumber() && b.IsVector()) {
    return Ok(
        Each(b.AsVector(), [&a, depth](const Value& x) { return Div(a, x, depth + 1).value; }));
  }
  return UndefinedOperation("/", a, b);
}

OpResult Shift(BinaryOp op, const Value& a, const Value& b) {
  if (!a.IsNumber() || !b.IsNumber()) return UndefinedOperation(ToString(op), a, b);
  const std::int64_t lhs = ToInt64(a.AsNumber());
  const std::int64_t rhs = ToInt64(b.AsNumber());
  if (rhs < 0) return Undefined("negative shift");
  if (rhs >= 64) return Undefined("shift too large");
  const std::int64_t r = op == BinaryOp::kShiftLeft
                             ? static_cast<std::int64_t>(static_cast<std::uint64_t>(lhs) << rhs)
                             : lhs >> rhs;
  return Ok(Value::Number(static_cast<double>(r)));
}

OpResult Bitwise(BinaryOp op, const Value& a, const Value& b) {
  if (!a.IsNumber() || !b.IsNumber()) return UndefinedOperation(ToString(op), a, b);
  const std::int64_t x = ToInt64(a.AsNumber());
  const std::int64_t y = ToInt64(b.AsNumber());
  const std::int64_t r = op == BinaryOp::kBitAnd  ? (x & y)
                         : op == BinaryOp::kBitOr ? (x | y)
                                                  : (x ^ y);
  return Ok(Value::Number(static_cast<double>(r)));
}

// --- comparisons -------------------------------------------------------------------------

enum class Cmp { kLess, kGreater, kLessEqual, kGreaterEqual };

const char* CmpText(Cmp c) {
  switch (c) {
    case Cmp::kLess:
      return "<";
    case Cmp::kGreater:
      return ">";
    case Cmp::kLessEqual:
      return "<=";
    case Cmp::kGreaterEqual:
      return ">=";
  }
  return "<";
}

template <typename T>
bool Compare(Cmp c, const T& a, const T& b) {
  switch (c) {
    case Cmp::kLess:
      return a < b;
    case Cmp::kGreater:
      return a > b;
    case Cmp::kLessEqual:
      return a <= b;
    case Cmp::kGreaterEqual:
      return a >= b;
  }
  return false;
}

// OpenSCAD orders ranges by begin, then step, then element count; empty ranges first.
bool CompareRanges(Cmp c, const Range& a, const Range& b) {
  const std::size_t n1 = a.NumValues();
  const std::size_t n2 = b.NumValues();
  auto lexicographic = [&](bool strict, bool greater) {
    if (greater) {
      return a.begin > b.begin ||
             (a.begin == b.begin &&
              (a.step > b.step || (a.step == b.step && (strict ? n1 > n2 : n1 >= n2))));
    }
    return a.begin < b.begin ||
           (a.begin == b.begin &&
            (a.step < b.step || (a.step == b.step && (strict ? n1 < n2 : n1 <= n2))));
  };
  switch (c) {
    case Cmp::kLess:
      if (n1 == 0) return n2 > 0;
      if (n2 == 0) return false;
      return lexicographic(true, false);
    case Cmp::kLessEqual:
      if (n1 == 0) return true;
      if (n2 == 0) return false;
      return lexicographic(false, false);
    case Cmp::kGreater:
      if (n2 == 0) return n1 > 0;
      if (n1 == 0) return false;
      return lexicographic(true, true);
    case Cmp::kGreaterEqual:
      if (n2 == 0) return true;
      if (n1 == 0) return false;
      return lexicographic(false, true);
  }
  return false;
}

OpResult CompareValues(Cmp c, const Value& a, const Value& b, int depth = 0);

// Lexicographic a < b, undef (with OpenSCAD's note of the index) when elements do not compare.
OpResult VectorLess(const Vector& a, const Vector& b, int depth) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    OpResult r = CompareValues(Cmp::kLess, a[i], b[i], depth + 1);
    if (r.undefinedOperation) {
      r.warning += "\n\tin vector comparison at index " + std::to_string(i);
      return r;
    }
    if (r.value.Truthy()) return Ok(Value::Bool(true));
    if (CompareValues(Cmp::kLess, b[i], a[i], depth + 1).value.Truthy())
      return Ok(Value::Bool(false));
  }
  return Ok(Value::Bool(a.size() < b.size()));
}

OpResult CompareVectors(Cmp c, const Vector& a, const Vector& b, int depth) {
  switch (c) {
    case Cmp::kLess:
      return VectorLess(a, b, depth);
    case Cmp::kGreater:
      return VectorLess(b, a, depth);
    case Cmp::kLessEqual:
    case Cmp::kGreaterEqual: {
      OpResult r = c == Cmp::kLessEqual ? VectorLess(b, a, depth) : VectorLess(a, b, depth);
      if (r.undefinedOperation) return r;
      return Ok(Value::Bool(!r.value.AsBool()));
    }
  }
  return Ok(Value::Bool(false));
}

OpResult CompareValues(Cmp c, const Value& a, const Value& b, int depth) {
  if (depth > kMaxNesting) return TooDeep();
  if (a.type() != b.type()) return UndefinedOperation(CmpText(c), a, b);
  switch (a.type()) {
    case Value::Type::kNumber:
      return Ok(Value::Bool(Compare(c, a.AsNumber(), b.AsNumber())));
    case Value::Type::kBool:
      return Ok(Value::Bool(Compare(c, a.AsBool(), b.AsBool())));
    case Value::Type::kString:
      return Ok(Value::Bool(Compare(c, a.AsString(), b.AsString())));
    case Value::Type::kVector:
      return CompareVectors(c, a.AsVector(), b.AsVector(), depth);
    case Value::Type::kRange:
      return Ok(Value::Bool(CompareRanges(c, a.AsRange(), b.AsRange())));
    case Value::Type::kUndef:
    case Value::Type::kFunction: {
      // OpenSCAD words these two differently from the mixed-type case.
      std::string text = "operation undefined (";
      text += a.TypeName();
      text += ' ';
      text += CmpText(c);
      text += ' ';
      text += b.TypeName();
      text += ')';
      return Undefined(std::move(text));
    }
  }
  return UndefinedOperation(CmpText(c), a, b);
}

OpResult Negate(const Value& a, int depth = 0) {
  if (depth > kMaxNesting) return TooDeep();
  if (a.IsNumber()) return Ok(Value::Number(-a.AsNumber()));
  if (a.IsVector())
    return Ok(Each(a.AsVector(), [depth](const Value& x) { return Negate(x, depth + 1).value; }));
  return Undefined(std::string("undefined operation (-") + a.TypeName() + ")");
}

}  // namespace

const char* ToString(BinaryOp op) {
  switch (op) {
    case BinaryOp::kAdd:
      return "+";
    case BinaryOp::kSub:
      return "-";
    case BinaryOp::kMul:
      return "*";
    case BinaryOp::kDiv:
      return "/";
    case BinaryOp::kMod:
      return "%";
    case BinaryOp::kPow:
      return "^";
    case BinaryOp::kLess:
      return "<";
    case BinaryOp::kLessEqual:
      return "<=";
    case BinaryOp::kGreater:
      return ">";
    case BinaryOp::kGreaterEqual:
      return ">=";
    case BinaryOp::kEqual:
      return "==";
    case BinaryOp::kNotEqual:
      return "!=";
    case BinaryOp::kBitAnd:
      return "&";
    case BinaryOp::kBitOr:
      return "|";
    case BinaryOp::kBitXor:
      return "^";
    case BinaryOp::kShiftLeft:
      return "<<";
    case BinaryOp::kShiftRight:
      return ">>";
  }
  return "?";
}

const char* ToString(UnaryOp op) {
  switch (op) {
    case UnaryOp::kNegate:
      return "-";
    case UnaryOp::kPlus:
      return "+";
    case UnaryOp::kNot:
      return "!";
    case UnaryOp::kBitNot:
      return "~";
  }
  return "?";
}

OpResult ApplyBinary(BinaryOp op, const Value& a, const Value& b) {
  switch (op) {
    case BinaryOp::kAdd:
      return Add(a, b);
    case BinaryOp::kSub:
      return Sub(a, b);
    case BinaryOp::kMul:
      return Mul(a, b);
    case BinaryOp::kDiv:
      return Div(a, b);
    case BinaryOp::kMod:
      if (a.IsNumber() && b.IsNumber()) {
        return Ok(Value::Number(ModNumbers(a.AsNumber(), b.AsNumber())));
      }
      return UndefinedOperation("%", a, b);
    case BinaryOp::kPow:
      if (a.IsNumber() && b.IsNumber()) {
        return Ok(Value::Number(std::pow(a.AsNumber(), b.AsNumber())));
      }
      return UndefinedOperation("^", a, b);
    case BinaryOp::kLess:
      return CompareValues(Cmp::kLess, a, b);
    case BinaryOp::kLessEqual:
      return CompareValues(Cmp::kLessEqual, a, b);
    case BinaryOp::kGreater:
      return CompareValues(Cmp::kGreater, a, b);
    case BinaryOp::kGreaterEqual:
      return CompareValues(Cmp::kGreaterEqual, a, b);
    case BinaryOp::kEqual:
      return Ok(Value::Bool(a == b));
    case BinaryOp::kNotEqual:
      return Ok(Value::Bool(!(a == b)));
    case BinaryOp::kBitAnd:
    case BinaryOp::kBitOr:
    case BinaryOp::kBitXor:
      return Bitwise(op, a, b);
    case BinaryOp::kShiftLeft:
    case BinaryOp::kShiftRight:
      return Shift(op, a, b);
  }
  return UndefinedOperation(ToString(op), a, b);
}

OpResult ApplyUnary(UnaryOp op, const Value& a) {
  switch (op) {
    case UnaryOp::kNegate:
      return Negate(a);
    case UnaryOp::kPlus:
      return Ok(a);
    case UnaryOp::kNot:
      return Ok(Value::Bool(!a.Truthy()));
    case UnaryOp::kBitNot:
      if (a.IsNumber()) return Ok(Value::Number(static_cast<double>(~ToInt64(a.AsNumber()))));
      return Undefined(std::string("undefined operation (~") + a.TypeName() + ")");
  }
  return Ok(a);
}

}  // namespace coons::io::scad
