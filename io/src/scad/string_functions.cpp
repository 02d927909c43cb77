// The string built-ins: str, chr and ord.

#include <cmath>
#include <vector>

#include "function_args.h"
#include "utf8.h"

namespace coons::io::scad {
namespace {

// OpenSCAD refuses to turn ranges of this many elements or more into characters.
constexpr std::size_t kMaxChrRange = 10000;

// chr() of one value: a number is a code point (nothing for 0, negatives, fractions below 1
// and invalid ones), a vector or range the characters of its elements; anything else nothing.
// Returns false when the text passes kMaxStringBytes.
bool AppendChr(FunctionCall& call, const Value& v, std::string& out) {
  struct Frame {
    const Value::Vector* items;
    std::size_t next;
  };
  auto number = [&out](double d) {
    if (d > 0 && d < 1114112.0) {
      const auto c = static_cast<char32_t>(d);
      if (Utf8EncodableCodePoint(c)) AppendUtf8(out, c);
    }
  };
  auto range = [&](const Range& r) {
    const std::size_t n = r.Count();
    if (n >= kMaxChrRange) {
      // OpenSCAD's text, and like OpenSCAD without a location.
      call.diag.Warning(
          "Bad range parameter in for statement: too many elements (" + std::to_string(n) + ").",
          FileLoc{});
      return;
    }
    for (std::size_t i = 0; i < n; ++i) number(r.At(i));
  };
  std::vector<Frame> stack;  // nested vectors without recursion
  auto one = [&](const Value& x) {
    if (x.IsNumber()) {
      number(x.AsNumber());
    } else if (x.IsRange()) {
      range(x.AsRange());
    } else if (x.IsVector()) {
      stack.push_back({&x.AsVector(), 0});
    }
  };
  one(v);
  while (!stack.empty()) {
    if (out.size() > kMaxStringBytes) return false;
    Frame& top = stack.back();
    if (top.next == top.items->size()) {
      stack.pop_back();
      continue;
    }
    one((*top.items)[top.next++]);
  }
  return out.size() <= kMaxStringBytes;
}

}  // namespace

Result<Value> BuiltinStr(FunctionCall& call) {
  // Each argument's text, strings unquoted at the top level.
  std::string out;
  for (const Argument& arg : call.args) {
    if (arg.value.IsString()) {
      out += arg.value.AsString();
    } else if (arg.value.IsNumber()) {
      out += FormatNumber(arg.value.AsNumber());  // ToStrString's text, without its work list
    } else {
      std::optional<std::string> text = arg.value.ToStrString(kMaxStringBytes - out.size());
      if (!text) return LimitError(call, "string length in bytes", kMaxStringBytes);
      out += *text;
    }
    if (out.size() > kMaxStringBytes) {
      return LimitError(call, "string length in bytes", kMaxStringBytes);
    }
  }
  return Value::String(std::move(out));
}

Result<Value> BuiltinChr(FunctionCall& call) {
  std::string out;
  for (const Argument& arg : call.args) {
    if (!AppendChr(call, arg.value, out)) {
      return LimitError(call, "string length in bytes", kMaxStringBytes);
    }
  }
  return Value::String(std::move(out));
}

Result<Value> BuiltinOrd(FunctionCall& call) {
  if (!CheckTypes(call, {Value::Type::kString})) return Value();
  const std::string& s = call.args[0].value.AsString();
  if (!Utf8Valid(s)) {
    call.diag.Warning("ord() argument '" + s + "' is not a valid utf8 string", call.loc);
    return Value();
  }
  if (s.empty()) return Value();
  return Value::Number(static_cast<double>(Utf8FirstCodePoint(s)));
}

}  // namespace coons::io::scad
