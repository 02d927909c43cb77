// Value: construction, truthiness, equality and the text echo() and str() print.

#include "value.h"

#include <cmath>
#include <limits>
#include <new>
#include <type_traits>
#include <utility>

namespace coons::io::scad {

// OpenSCAD's RangeType::numValues, widened to size_t: NaN anywhere or a step pointing away
// from end gives 0; a single value or an infinite step gives 1; infinite bounds or a zero
// step saturate at kMaxCount. Range comparisons use it as OpenSCAD does.
std::size_t Range::NumValues() const {
  if (std::isnan(begin) || std::isnan(step) || std::isnan(end)) return 0;
  if (step < 0 ? begin < end : begin > end) return 0;
  if (begin == end || std::isinf(step)) return 1;
  if (std::isinf(begin) || std::isinf(end) || step == 0) return kMaxCount;
  // nextafter compensates a quotient that lands just below a whole number.
  const double steps = std::nextafter((end - begin) / step, static_cast<double>(kMaxCount));
  if (!(steps < static_cast<double>(kMaxCount))) return kMaxCount;
  const auto n = static_cast<std::size_t>(steps);
  return n + 1 >= kMaxCount ? kMaxCount : n + 1;
}

std::size_t Range::Count() const {
  // OpenSCAD's iterator yields nothing for a zero step, though numValues says 1 for
  // [x:0:x] (and "too many" for other zero steps, which stays kMaxCount here).
  if (step == 0 && begin == end) return 0;
  return NumValues();
}

template <typename Ptr>
void Value::Emplace(Type t, Ptr p) {
  switch (t) {
    case Type::kString:
      if constexpr (std::is_same_v<Ptr, StringPtr>) new (&u_.s) StringPtr(std::move(p));
      break;
    case Type::kVector:
      if constexpr (std::is_same_v<Ptr, VectorPtr>) new (&u_.v) VectorPtr(std::move(p));
      break;
    case Type::kRange:
      if constexpr (std::is_same_v<Ptr, RangePtr>) new (&u_.r) RangePtr(std::move(p));
      break;
    case Type::kFunction:
      if constexpr (std::is_same_v<Ptr, ClosurePtr>) new (&u_.c) ClosurePtr(std::move(p));
      break;
    default:
      return;
  }
  type_ = t;
}

Value Value::String(std::string s) {
  Value v;
  v.Emplace(Type::kString, StringPtr(std::make_shared<const std::string>(std::move(s))));
  return v;
}

// Frees the nested vectors that `items` alone owns without recursion: they are moved to a
// work list, and each one's own children are moved out before it dies, so that a vector
// nested a million deep does not exhaust the stack. (The friend of Value that may move the
// pointers out of const elements that are about to die.)
struct VectorDeleter {
  static void ReleaseChildren(const Value::Vector& items) {
    std::vector<Value::VectorPtr> pending;
    auto harvest = [&pending](const Value::Vector& list) {
      for (const Value& item : list) {
        if (!item.IsVector()) continue;
        auto& ptr = const_cast<Value::VectorPtr&>(item.u_.v);
        if (ptr.use_count() != 1) continue;
        // A vector of no vectors dies here, one level deep, without the work list (the
        // rows of a list of points, most of what a large list holds).
        bool flat = true;
        for (const Value& inner : *ptr) flat = flat && !inner.IsVector();
        if (flat) {
          ptr.reset();
        } else {
          pending.push_back(std::move(ptr));
        }
      }
    };
    harvest(items);
    while (!pending.empty()) {
      Value::VectorPtr ptr = std::move(pending.back());
      pending.pop_back();
      if (ptr.use_count() == 1) harvest(*ptr);
    }
  }
};

namespace {

// A vector's elements and its reference count in one allocation (make_shared); the Value
// holds an aliasing pointer to the elements.
struct VectorBox {
  Value::Vector items;
  explicit VectorBox(Value::Vector v) : items(std::move(v)) {}
  ~VectorBox() { VectorDeleter::ReleaseChildren(items); }
};

}  // namespace

Value Value::Vec(Vector items) {
  Value v;
  auto box = std::make_shared<VectorBox>(std::move(items));
  const Vector* elements = &box->items;
  v.Emplace(Type::kVector, VectorPtr(std::move(box), elements));
  return v;
}

Value Value::Vec(std::shared_ptr<const Vector> items) {
  Value v;
  if (!items) items = std::make_shared<const Vector>();
  v.Emplace(Type::kVector, VectorPtr(std::move(items)));
  return v;
}

Value Value::FromRange(Range r) {
  Value v;
  v.Emplace(Type::kRange, RangePtr(std::make_shared<const Range>(r)));
  return v;
}

Value Value::Function(std::shared_ptr<const Closure> f) {
  Value v;
  v.Emplace(Type::kFunction, ClosurePtr(std::move(f)));
  return v;
}

bool Value::IsNumberNotNan() const { return IsNumber() && !std::isnan(AsNumber()); }

bool Value::IsNumberVector(int n) const {
  if (!IsVector()) return false;
  const Vector& items = AsVector();
  if (n >= 0 && items.size() != static_cast<std::size_t>(n)) return false;
  for (const Value& item : items) {
    if (!item.IsNumber()) return false;
  }
  return true;
}

bool Value::Truthy() const {
  switch (type()) {
    case Type::kUndef:
      return false;
    case Type::kBool:
      return AsBool();
    case Type::kNumber:
      return AsNumber() != 0;  // NaN != 0: NaN is true, as in OpenSCAD
    case Type::kString:
      return !AsString().empty();
    case Type::kVector:
      return !AsVector().empty();
    case Type::kRange:
      return true;
    case Type::kFunction:
      return true;
  }
  return false;
}

const char* Value::TypeName() const { return TypeName(type()); }

const char* Value::TypeName(Type t) {
  switch (t) {
    case Type::kUndef:
      return "undefined";
    case Type::kBool:
      return "bool";
    case Type::kNumber:
      return "number";
    case Type::kString:
      return "string";
    case Type::kVector:
      return "vector";
    case Type::kRange:
      return "range";
    case Type::kFunction:
      return "function";
  }
  return "undefined";
}

static bool RangesEqual(const Range& a, const Range& b) {
  // OpenSCAD compares ranges by what they iterate: empty ranges are all equal, others by
  // begin, step and element count (so [0:1:5] == [0:1:5.5]).
  const std::size_t n1 = a.NumValues();
  const std::size_t n2 = b.NumValues();
  if (n1 == 0 || n2 == 0) return n1 == n2;
  return a.begin == b.begin && a.step == b.step && n1 == n2;
}

namespace {

bool ScalarsEqual(const Value& a, const Value& b) {
  switch (a.type()) {
    case Value::Type::kUndef:
      return true;
    case Value::Type::kBool:
      return a.AsBool() == b.AsBool();
    case Value::Type::kNumber:
      return a.AsNumber() == b.AsNumber();
    case Value::Type::kString:
      return a.AsString() == b.AsString();
    case Value::Type::kRange:
      return RangesEqual(a.AsRange(), b.AsRange());
    case Value::Type::kFunction:
      return a.AsFunction() == b.AsFunction();
    case Value::Type::kVector:
      break;
  }
  return false;
}

}  // namespace

bool Value::operator==(const Value& other) const {
  if (type() != other.type()) return false;
  if (!IsVector()) return ScalarsEqual(*this, other);
  // Elementwise, with an explicit stack (no recursion on deep nesting).
  struct Frame {
    const Vector* a;
    const Vector* b;
    std::size_t next;
  };
  std::vector<Frame> stack;
  if (AsVector().size() != other.AsVector().size()) return false;
  stack.push_back({&AsVector(), &other.AsVector(), 0});
  while (!stack.empty()) {
    Frame& top = stack.back();
    if (top.next == top.a->size()) {
      stack.pop_back();
      continue;
    }
    const Value& x = (*top.a)[top.next];
    const Value& y = (*top.b)[top.next];
    ++top.next;
    if (x.type() != y.type()) return false;
    if (x.IsVector()) {
      if (x.AsVector().size() != y.AsVector().size()) return false;
      stack.push_back({&x.AsVector(), &y.AsVector(), 0});
    } else if (!ScalarsEqual(x, y)) {
      return false;
    }
  }
  return true;
}

namespace {

// Appends the echo text of `root` without recursion (a vector nested a million deep prints
// without exhausting the stack).
// Returns false as soon as `out` passes `maxBytes`.
bool AppendEcho(const Value& root, bool quoteTopString, std::string& out,
                std::size_t maxBytes = std::numeric_limits<std::size_t>::max()) {
  struct Frame {
    const Value::Vector* items;
    std::size_t next;
  };
  std::vector<Frame> stack;
  auto appendScalar = [&out](const Value& v, bool quote) {
    switch (v.type()) {
      case Value::Type::kUndef:
        out += "undef";
        break;
      case Value::Type::kBool:
        out += v.AsBool() ? "true" : "false";
        break;
      case Value::Type::kNumber:
        out += FormatNumber(v.AsNumber());
        break;
      case Value::Type::kString:
        // OpenSCAD quotes strings in echo but does not escape them.
        if (quote) out += '"';
        out += v.AsString();
        if (quote) out += '"';
        break;
      case Value::Type::kRange: {
        const Range& r = v.AsRange();
        out += '[';
        out += FormatNumber(r.begin);
        out += " : ";
        out += FormatNumber(r.step);
        out += " : ";
        out += FormatNumber(r.end);
        out += ']';
        break;
      }
      case Value::Type::kFunction:
        out += v.AsFunction() ? ToString(*v.AsFunction()) : std::string("function");
        break;
      case Value::Type::kVector:
        break;
    }
  };
  if (!root.IsVector()) {
    appendScalar(root, quoteTopString);
    return out.size() <= maxBytes;
  }
  out += '[';
  stack.push_back({&root.AsVector(), 0});
  while (!stack.empty()) {
    Frame& top = stack.back();
    if (top.next == top.items->size()) {
      out += ']';
      stack.pop_back();
      continue;
    }
    const Value& item = (*top.items)[top.next];
    if (top.next++ > 0) out += ", ";
    if (item.IsVector()) {
      out += '[';
      stack.push_back({&item.AsVector(), 0});
    } else {
      appendScalar(item, true);
    }
    if (out.size() > maxBytes) return false;
  }
  return out.size() <= maxBytes;
}

}  // namespace

std::string Value::ToEchoString() const {
  if (IsNumber()) return FormatNumber(AsNumber());
  std::string out;
  AppendEcho(*this, true, out);
  return out;
}

std::optional<std::string> Value::ToEchoString(std::size_t maxBytes) const {
  std::string out;
  if (!AppendEcho(*this, true, out, maxBytes)) return std::nullopt;
  return out;
}

std::optional<std::string> Value::ToStrString(std::size_t maxBytes) const {
  std::string out;
  if (!AppendEcho(*this, false, out, maxBytes)) return std::nullopt;
  return out;
}

std::string Value::ToStrString() const {
  if (IsString()) return AsString();
  if (IsNumber()) return FormatNumber(AsNumber());
  std::string out;
  AppendEcho(*this, false, out);
  return out;
}

// The evaluator, which owns Closure and the AST printer, defines the real one. Only it can
// make closures, so without it this weak fallback is never reached with a closure; it keeps
// the values library and its tests linkable on their own.
[[gnu::weak]] std::string ToString(const Closure& /*f*/) { return "function"; }

}  // namespace coons::io::scad
