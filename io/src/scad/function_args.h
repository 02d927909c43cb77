#pragma once
// What the built-in functions share (private to io): OpenSCAD's argument checks and warning
// texts, and the handlers that the registry (builtin_functions.cpp) lists, one per function,
// defined by family in math_functions.cpp, string_functions.cpp, list_functions.cpp and
// type_functions.cpp.
//
// A built-in function takes its arguments by position whatever their names, as OpenSCAD's
// do.

#include <initializer_list>
#include <string>
#include <string_view>

#include "builtins.h"

namespace coons::io::scad {

/// "abs() number of parameters does not match: expected 1, found 2".
void WarnArgCount(FunctionCall& call, std::string_view expected);
/// "ord() parameter could not be converted: argument 0: expected string, found number (3)";
/// `where` is "argument 0" or "vector element 2".
void WarnArgType(FunctionCall& call, const std::string& where, const Value& found,
                 Value::Type expected);
/// True when the call has exactly `count` arguments; warns otherwise.
bool CheckCount(FunctionCall& call, std::size_t count);
/// True when the call has exactly the arguments of these types; warns (count first, then the
/// first argument of a wrong type) otherwise.
bool CheckTypes(FunctionCall& call, std::initializer_list<Value::Type> types);
/// The located kLimitExceeded error of a result past a size limit.
Error LimitError(const FunctionCall& call, std::string_view what, std::size_t limit);

// Math (math_functions.cpp).
Result<Value> BuiltinAbs(FunctionCall& call);
Result<Value> BuiltinSign(FunctionCall& call);
Result<Value> BuiltinSin(FunctionCall& call);
Result<Value> BuiltinCos(FunctionCall& call);
Result<Value> BuiltinTan(FunctionCall& call);
Result<Value> BuiltinAsin(FunctionCall& call);
Result<Value> BuiltinAcos(FunctionCall& call);
Result<Value> BuiltinAtan(FunctionCall& call);
Result<Value> BuiltinAtan2(FunctionCall& call);
Result<Value> BuiltinFloor(FunctionCall& call);
Result<Value> BuiltinRound(FunctionCall& call);
Result<Value> BuiltinCeil(FunctionCall& call);
Result<Value> BuiltinLn(FunctionCall& call);
Result<Value> BuiltinLog(FunctionCall& call);
Result<Value> BuiltinExp(FunctionCall& call);
Result<Value> BuiltinPow(FunctionCall& call);
Result<Value> BuiltinSqrt(FunctionCall& call);
Result<Value> BuiltinMin(FunctionCall& call);
Result<Value> BuiltinMax(FunctionCall& call);
Result<Value> BuiltinNorm(FunctionCall& call);
Result<Value> BuiltinCross(FunctionCall& call);
Result<Value> BuiltinRands(FunctionCall& call);

// Strings (string_functions.cpp).
Result<Value> BuiltinStr(FunctionCall& call);
Result<Value> BuiltinChr(FunctionCall& call);
Result<Value> BuiltinOrd(FunctionCall& call);

// Lists (list_functions.cpp).
Result<Value> BuiltinLen(FunctionCall& call);
Result<Value> BuiltinConcat(FunctionCall& call);
Result<Value> BuiltinLookup(FunctionCall& call);
Result<Value> BuiltinSearch(FunctionCall& call);

// Types and versions (type_functions.cpp).
Result<Value> BuiltinIsUndef(FunctionCall& call);
Result<Value> BuiltinIsBool(FunctionCall& call);
Result<Value> BuiltinIsNum(FunctionCall& call);
Result<Value> BuiltinIsString(FunctionCall& call);
Result<Value> BuiltinIsList(FunctionCall& call);
Result<Value> BuiltinIsFunction(FunctionCall& call);
Result<Value> BuiltinVersion(FunctionCall& call);
Result<Value> BuiltinVersionNum(FunctionCall& call);

}  // namespace coons::io::scad
