// The type tests (is_undef, is_bool, is_num, is_string, is_list, is_function) and version().

#include <cmath>

#include "function_args.h"

namespace coons::io::scad {
namespace {

// The OpenSCAD development snapshot whose behaviour this evaluator follows (its regression
// corpus, master of 2026-07-20); snapshots report their date as the version.
constexpr double kVersionYear = 2026;
constexpr double kVersionMonth = 7;
constexpr double kVersionDay = 20;

template <bool (*Test)(const Value&)>
Result<Value> IsA(FunctionCall& call) {
  if (!CheckCount(call, 1)) return Value();
  return Value::Bool(Test(call.args[0].value));
}

bool Undef(const Value& v) { return v.IsUndef(); }
bool Bool(const Value& v) { return v.IsBool(); }
bool Num(const Value& v) { return v.IsNumberNotNan(); }
bool String(const Value& v) { return v.IsString(); }
bool List(const Value& v) { return v.IsVector(); }
bool Function(const Value& v) { return v.IsFunction(); }

}  // namespace

// is_undef(x): the evaluator must evaluate a plain variable argument without the
// "Ignoring unknown variable" warning, as OpenSCAD does.
Result<Value> BuiltinIsUndef(FunctionCall& call) { return IsA<Undef>(call); }
Result<Value> BuiltinIsBool(FunctionCall& call) { return IsA<Bool>(call); }
Result<Value> BuiltinIsNum(FunctionCall& call) { return IsA<Num>(call); }
Result<Value> BuiltinIsString(FunctionCall& call) { return IsA<String>(call); }
Result<Value> BuiltinIsList(FunctionCall& call) { return IsA<List>(call); }
Result<Value> BuiltinIsFunction(FunctionCall& call) { return IsA<Function>(call); }

Result<Value> BuiltinVersion(FunctionCall& /*call*/) {
  return Value::Vec(Value::Vector{Value::Number(kVersionYear), Value::Number(kVersionMonth),
                                  Value::Number(kVersionDay)});
}

Result<Value> BuiltinVersionNum(FunctionCall& call) {
  // version_num([y, m, d]) = y * 10000 + m * 100 + d (d may be left out); undef otherwise.
  Value v = call.args.empty() ? *BuiltinVersion(call) : call.args[0].value;
  if (!v.IsVector()) return Value();
  const Value::Vector& items = v.AsVector();
  if (items.size() != 2 && items.size() != 3) return Value();
  for (const Value& item : items) {
    if (!item.IsNumber()) return Value();
  }
  const double day = items.size() == 3 ? items[2].AsNumber() : 0.0;
  return Value::Number(items[0].AsNumber() * 10000 + items[1].AsNumber() * 100 + day);
}

}  // namespace coons::io::scad
