// Index and Member: a[i] and v.x / v.xy / r.begin as OpenSCAD's development branch reads
// them.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>

#include "utf8.h"
#include "value.h"

namespace coons::io::scad {
namespace {

using Vector = Value::Vector;

// OpenSCAD's index conversion: a finite number in [0, 2^32) truncated; anything else is out
// of every container's range.
std::uint32_t ToIndex(double d) {
  if (!(d >= 0.0 && d < 4294967296.0)) return std::numeric_limits<std::uint32_t>::max();
  return static_cast<std::uint32_t>(d);
}

}  // namespace

Value Index(const Value& container, const Value& index, bool* warn) {
  // OpenSCAD gives undef without a warning for every failed lookup.
  if (warn) *warn = false;
  if (!index.IsNumber()) return Value();
  const std::uint32_t i = ToIndex(index.AsNumber());
  switch (container.type()) {
    case Value::Type::kVector: {
      const Vector& items = container.AsVector();
      return i < items.size() ? items[i] : Value();
    }
    case Value::Type::kString: {
      // The i-th character, stepped over by lead bytes as OpenSCAD (GLib) does.
      const std::string& s = container.AsString();
      std::size_t count = 0;
      for (std::size_t p = 0; p < s.size();) {
        const std::size_t n =
            std::min(Utf8CharSize(static_cast<unsigned char>(s[p])), s.size() - p);
        if (count++ == i) return Value::String(s.substr(p, n));
        p += n;
      }
      return Value();
    }
    case Value::Type::kRange: {
      const Range& r = container.AsRange();
      if (i == 0) return Value::Number(r.begin);
      if (i == 1) return Value::Number(r.step);
      if (i == 2) return Value::Number(r.end);
      return Value();
    }
    default:
      return Value();
  }
}

namespace {

int SwizzleIndex(char c, bool& xyzw) {
  switch (c) {
    case 'x':
      xyzw = true;
      return 0;
    case 'y':
      xyzw = true;
      return 1;
    case 'z':
      xyzw = true;
      return 2;
    case 'w':
      xyzw = true;
      return 3;
    case 'r':
      xyzw = false;
      return 0;
    case 'g':
      xyzw = false;
      return 1;
    case 'b':
      xyzw = false;
      return 2;
    case 'a':
      xyzw = false;
      return 3;
    default:
      return -1;
  }
}

Value At(const Vector& items, int i) {
  return static_cast<std::size_t>(i) < items.size() ? items[i] : Value();
}

}  // namespace

Value Member(const Value& v, std::string_view name) {
  if (v.IsRange()) {
    if (name == "begin") return Value::Number(v.AsRange().begin);
    if (name == "step") return Value::Number(v.AsRange().step);
    if (name == "end") return Value::Number(v.AsRange().end);
    return Value();
  }
  if (!v.IsVector() || name.empty() || name.size() > 4) return Value();
  const Vector& items = v.AsVector();
  // One to four letters, all of xyzw or all of rgba.
  bool firstSet = false;
  int indices[4];
  for (std::size_t k = 0; k < name.size(); ++k) {
    bool xyzw = false;
    indices[k] = SwizzleIndex(name[k], xyzw);
    if (indices[k] < 0) return Value();
    if (k == 0) firstSet = xyzw;
    if (xyzw != firstSet) return Value();
  }
  if (name.size() == 1) return At(items, indices[0]);
  Vector out;
  out.reserve(name.size());
  for (std::size_t k = 0; k < name.size(); ++k) out.push_back(At(items, indices[k]));
  return Value::Vec(std::move(out));
}

}  // namespace coons::io::scad
