#include "scene_value.h"

#include <cmath>

#include "coons/kernel/format.h"

namespace coons::io {

SceneValue SceneValue::Number(double v, FileLoc loc) {
  SceneValue s;
  s.type = Type::kNumber;
  s.number = v;
  s.loc = std::move(loc);
  return s;
}

SceneValue SceneValue::Bool(bool v, FileLoc loc) {
  SceneValue s;
  s.type = Type::kBool;
  s.boolean = v;
  s.loc = std::move(loc);
  return s;
}

bool SceneValue::IsNumberVector(int n) const {
  if (type != Type::kVector) return false;
  if (n >= 0 && static_cast<int>(items.size()) != n) return false;
  for (const SceneValue& v : items)
    if (!v.IsNumber()) return false;
  return true;
}

bool SceneValue::Truthy() const {
  switch (type) {
    case Type::kUndef:
      return false;
    case Type::kBool:
      return boolean;
    case Type::kNumber:
      return number != 0.0;
    case Type::kString:
      return !string.empty();
    case Type::kVector:
      return !items.empty();
  }
  return false;
}

std::string SceneValue::Describe() const {
  switch (type) {
    case Type::kUndef:
      return "undef";
    case Type::kBool:
      return boolean ? "true" : "false";
    case Type::kNumber:
      return kernel::FormatNumber(number);
    case Type::kString:
      return "\"" + string + "\"";
    case Type::kVector: {
      std::string s = "[";
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (i) s += ", ";
        if (i == 8 && items.size() > 10) {
          s += "... (" + std::to_string(items.size()) + " items)";
          break;
        }
        s += items[i].Describe();
      }
      return s + "]";
    }
  }
  return "?";
}

namespace {
const char* TypeName(const SceneValue& v) {
  switch (v.type) {
    case SceneValue::Type::kUndef:
      return "undef";
    case SceneValue::Type::kBool:
      return "boolean";
    case SceneValue::Type::kNumber:
      return "number";
    case SceneValue::Type::kString:
      return "string";
    case SceneValue::Type::kVector:
      return "vector";
  }
  return "?";
}
}  // namespace

Result<SceneValue> ApplyBinary(const std::string& op, const SceneValue& a, const SceneValue& b,
                               const FileLoc& loc) {
  auto bad = [&]() {
    return MakeError(ErrorCode::kInvalidArgument, "operator " + op + " is not defined for " +
                                                      TypeName(a) + " and " + TypeName(b))
        .At(loc);
  };
  if (a.IsNumber() && b.IsNumber()) {
    double x = a.number, y = b.number, r = 0;
    if (op == "+")
      r = x + y;
    else if (op == "-")
      r = x - y;
    else if (op == "*")
      r = x * y;
    else if (op == "/")
      r = x / y;
    else if (op == "%")
      r = std::fmod(x, y);
    else
      return bad();
    return SceneValue::Number(r, a.loc);
  }
  if (a.IsVector() && b.IsVector() && (op == "+" || op == "-")) {
    SceneValue out;
    out.type = SceneValue::Type::kVector;
    out.loc = a.loc;
    for (std::size_t i = 0; i < std::min(a.items.size(), b.items.size()); ++i) {
      COONS_ASSIGN_OR_RETURN(SceneValue v, ApplyBinary(op, a.items[i], b.items[i], loc));
      out.items.push_back(std::move(v));
    }
    return out;
  }
  const bool scaleRight = a.IsVector() && b.IsNumber() && (op == "*" || op == "/");
  const bool scaleLeft = a.IsNumber() && b.IsVector() && op == "*";
  if (scaleRight || scaleLeft) {
    const SceneValue& vec = scaleRight ? a : b;
    const SceneValue& num = scaleRight ? b : a;
    SceneValue out;
    out.type = SceneValue::Type::kVector;
    out.loc = a.loc;
    for (const SceneValue& item : vec.items) {
      COONS_ASSIGN_OR_RETURN(SceneValue v, scaleRight ? ApplyBinary(op, item, num, loc)
                                                      : ApplyBinary(op, num, item, loc));
      out.items.push_back(std::move(v));
    }
    return out;
  }
  return bad();
}

Result<SceneValue> ApplyUnary(const std::string& op, const SceneValue& a, const FileLoc& loc) {
  if (op == "!") return SceneValue::Bool(!a.Truthy(), loc);
  if (a.IsNumber()) return SceneValue::Number(op == "-" ? -a.number : a.number, loc);
  if (a.IsVector()) {
    SceneValue out = a;
    out.loc = loc;
    for (SceneValue& item : out.items) {
      COONS_ASSIGN_OR_RETURN(item, ApplyUnary(op, item, loc));
    }
    return out;
  }
  return MakeError(ErrorCode::kInvalidArgument,
                   "unary " + op + " is not defined for " + TypeName(a))
      .At(loc);
}

}  // namespace coons::io
