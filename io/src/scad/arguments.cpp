// BindArguments: OpenSCAD's binding of call arguments to parameters, with its warnings.

#include <algorithm>
#include <string>

#include "builtins.h"

namespace coons::io::scad {
namespace {

std::string Quoted(std::string_view name) {
  std::string text = "\"";
  text += name;
  text += '"';
  return text;
}

}  // namespace

BoundArguments BindArguments(const std::vector<Argument>& args,
                             std::span<const std::string_view> params, const FileLoc& callLoc,
                             Diagnostics& diag, bool warnUnknown) {
  BoundArguments bound;
  bound.values.resize(params.size());
  auto paramIndex = [&params](std::string_view name) -> std::ptrdiff_t {
    auto it = std::find(params.begin(), params.end(), name);
    return it == params.end() ? -1 : it - params.begin();
  };
  // Names given so far by name (OpenSCAD's named_arguments); positional arguments skip them.
  std::vector<std::string_view> named;
  auto isNamed = [&named](std::string_view name) {
    return std::find(named.begin(), named.end(), name) != named.end();
  };
  std::size_t position = 0;
  bool warnedExtra = false;
  for (const Argument& arg : args) {
    if (!arg.name.empty()) {
      const std::string_view name = arg.name;
      const std::ptrdiff_t index = paramIndex(name);
      const bool special = name.front() == '$';
      if (isNamed(name)) {
        diag.Warning("argument " + Quoted(name) + " supplied more than once", callLoc);
      } else if (index >= 0 && bound.values[index].has_value()) {
        diag.Warning("argument " + Quoted(name) + " overrides positional argument", callLoc);
      } else if (warnUnknown && !special && index < 0) {
        diag.Warning("variable " + Quoted(name) + " not specified as parameter", callLoc);
      }
      named.push_back(name);
      if (index >= 0) {
        bound.values[index] = arg.value;
      } else {
        // A repeated name keeps its first place and takes the last value.
        std::vector<Argument>& list = special ? bound.specials : bound.unknown;
        auto it = std::find_if(list.begin(), list.end(),
                               [&name](const Argument& s) { return s.name == name; });
        if (it == list.end()) {
          list.push_back(arg);
        } else {
          it->value = arg.value;
        }
      }
      continue;
    }
    std::ptrdiff_t target = -1;
    while (position < params.size()) {
      const std::size_t candidate = position++;
      if (!isNamed(params[candidate])) {
        target = static_cast<std::ptrdiff_t>(candidate);
        break;
      }
    }
    if (target < 0) {
      if (warnUnknown && !warnedExtra) {
        diag.Warning("Too many unnamed arguments supplied", callLoc);
        warnedExtra = true;
      }
      continue;
    }
    bound.values[target] = arg.value;
  }
  return bound;
}

}  // namespace coons::io::scad
