// The registry of built-in functions (one entry each) and the argument checks they share.

#include <array>
#include <vector>

#include "curve_values.h"
#include "function_args.h"

namespace coons::io::scad {

void WarnArgCount(FunctionCall& call, std::string_view expected) {
  std::string text(call.name);
  text += "() number of parameters does not match: expected ";
  text += expected;
  text += ", found ";
  text += std::to_string(call.args.size());
  call.diag.Warning(std::move(text), call.loc);
}

void WarnArgType(FunctionCall& call, const std::string& where, const Value& found,
                 Value::Type expected) {
  std::string text(call.name);
  text += "() parameter could not be converted: ";
  text += where;
  text += ": expected ";
  text += Value::TypeName(expected);
  text += ", found ";
  text += found.TypeName();
  text += " (";
  // OpenSCAD prints "..." for a value too deep to print.
  text += found.ToEchoString(kMaxStringBytes).value_or("...");
  text += ')';
  call.diag.Warning(std::move(text), call.loc);
}

bool CheckCount(FunctionCall& call, std::size_t count) {
  if (call.args.size() == count) return true;
  WarnArgCount(call, std::to_string(count));
  return false;
}

bool CheckTypes(FunctionCall& call, std::initializer_list<Value::Type> types) {
  if (!CheckCount(call, types.size())) return false;
  std::size_t i = 0;
  for (Value::Type type : types) {
    const Value& v = call.args[i].value;
    if (v.type() != type) {
      WarnArgType(call, "argument " + std::to_string(i), v, type);
      return false;
    }
    ++i;
  }
  return true;
}

Error LimitError(const FunctionCall& call, std::string_view what, std::size_t limit) {
  std::string text(call.name);
  text += "() result is too large: ";
  text += what;
  text += " past the limit of ";
  text += std::to_string(limit);
  return Error(ErrorCode::kLimitExceeded, std::move(text)).At(call.loc);
}

namespace {

constexpr std::array kFunctions = {
    BuiltinFunction{"abs", BuiltinAbs},
    BuiltinFunction{"sign", BuiltinSign},
    BuiltinFunction{"sin", BuiltinSin},
    BuiltinFunction{"cos", BuiltinCos},
    BuiltinFunction{"tan", BuiltinTan},
    BuiltinFunction{"asin", BuiltinAsin},
    BuiltinFunction{"acos", BuiltinAcos},
    BuiltinFunction{"atan", BuiltinAtan},
    BuiltinFunction{"atan2", BuiltinAtan2},
    BuiltinFunction{"floor", BuiltinFloor},
    BuiltinFunction{"round", BuiltinRound},
    BuiltinFunction{"ceil", BuiltinCeil},
    BuiltinFunction{"ln", BuiltinLn},
    BuiltinFunction{"log", BuiltinLog},
    BuiltinFunction{"exp", BuiltinExp},
    BuiltinFunction{"pow", BuiltinPow},
    BuiltinFunction{"sqrt", BuiltinSqrt},
    BuiltinFunction{"min", BuiltinMin},
    BuiltinFunction{"max", BuiltinMax},
    BuiltinFunction{"norm", BuiltinNorm},
    BuiltinFunction{"cross", BuiltinCross},
    BuiltinFunction{"rands", BuiltinRands},
    BuiltinFunction{"str", BuiltinStr},
    BuiltinFunction{"chr", BuiltinChr},
    BuiltinFunction{"ord", BuiltinOrd},
    BuiltinFunction{"len", BuiltinLen},
    BuiltinFunction{"concat", BuiltinConcat},
    BuiltinFunction{"lookup", BuiltinLookup},
    BuiltinFunction{"search", BuiltinSearch},
    BuiltinFunction{"is_undef", BuiltinIsUndef},
    BuiltinFunction{"is_bool", BuiltinIsBool},
    BuiltinFunction{"is_num", BuiltinIsNum},
    BuiltinFunction{"is_string", BuiltinIsString},
    BuiltinFunction{"is_list", BuiltinIsList},
    BuiltinFunction{"is_function", BuiltinIsFunction},
    BuiltinFunction{"version", BuiltinVersion},
    BuiltinFunction{"version_num", BuiltinVersionNum},
};

}  // namespace

std::span<const BuiltinFunction> BuiltinFunctions() {
  // The curve functions (curve_values.cpp) join the table once.
  static const std::vector<BuiltinFunction> all = [] {
    std::vector<BuiltinFunction> v(kFunctions.begin(), kFunctions.end());
    for (const BuiltinFunction& f : CurveFunctions()) v.push_back(f);
    return v;
  }();
  return all;
}

}  // namespace coons::io::scad
