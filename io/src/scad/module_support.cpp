#include "module_support.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace coons::io::scad {

ModuleArgs BindModuleArgs(ModuleCall& call, std::span<const std::string_view> positional,
                          std::span<const std::string_view> namedOnly) {
  // OpenSCAD's Parameters::parse lets positional arguments run on into the named-only
  // parameters, so one list binds both.
  std::array<std::string_view, 16> joined;
  std::span<const std::string_view> all = positional;
  if (!namedOnly.empty() && positional.size() + namedOnly.size() <= joined.size()) {
    std::copy(positional.begin(), positional.end(), joined.begin());
    std::copy(namedOnly.begin(), namedOnly.end(), joined.begin() + positional.size());
    all = std::span<const std::string_view>(joined.data(), positional.size() + namedOnly.size());
  }
  BoundArguments bound = BindArguments(call.args, all, call.loc, call.diag);
  ModuleArgs out;
  out.values.resize(all.size());
  out.given.resize(all.size(), false);
  for (std::size_t i = 0; i < all.size() && i < bound.values.size(); ++i)
    if (bound.values[i]) {
      out.values[i] = std::move(*bound.values[i]);
      out.given[i] = true;
    }
  out.specials = std::move(bound.specials);
  return out;
}

Value SpecialAt(const ModuleCall& call, const ModuleArgs& args, std::string_view name) {
  // The last one given wins, as an assignment in the call's scope would.
  for (auto it = args.specials.rbegin(); it != args.specials.rend(); ++it)
    if (it->name == name) return it->value;
  return call.specials.Get(name);
}

std::string Discretizer::Dump() const {
  std::string s = "$fn = ";
  AppendDumpNumber(s, fn);
  s += ", $fa = ";
  AppendDumpNumber(s, fa);
  s += ", $fs = ";
  AppendDumpNumber(s, fs);
  return s;
}

Discretizer ReadDiscretizer(ModuleCall& call, const ModuleArgs& args) {
  // Unset (undef) means the evaluation's defaults; any other non-number reads as 0, as
  // OpenSCAD's toDouble does.
  auto read = [&](std::string_view name, double dflt) {
    Value v = SpecialAt(call, args, name);
    if (v.IsUndef()) return dflt;
    return v.IsNumber() ? v.AsNumber() : 0.0;
  };
  Discretizer d;
  d.fn = read("$fn", 0.0);
  d.fa = read("$fa", 12.0);
  d.fs = read("$fs", 2.0);
  constexpr double kMinimum = 0.01;
  if (d.fn < 0.0) {
    Warn(call, "$fn negative - setting to 0");
    d.fn = 0.0;
  }
  if (d.fs < kMinimum) {
    Warn(call, "$fs too small - clamping to 0.010000");
    d.fs = kMinimum;
  }
  if (d.fa < kMinimum) {
    Warn(call, "$fa too small - clamping to 0.010000");
    d.fa = kMinimum;
  }
  return d;
}

void NoChildren(ModuleCall& call) {
  if (call.children.empty()) return;
  Warn(call, "module " + std::string(call.name) + "() does not support child modules");
  call.children.clear();
}

FileLoc ArgumentLoc(const ModuleCall& call, std::string_view name, std::size_t position) {
  for (auto it = call.args.rbegin(); it != call.args.rend(); ++it)
    if (it->name == name) return it->loc;
  std::size_t seen = 0;
  for (const Argument& a : call.args)
    if (a.name.empty() && seen++ == position) return a.loc;
  return call.loc;
}

void Warn(ModuleCall& call, std::string message) {
  call.diag.Warning(std::move(message), call.loc);
}

Error InvalidArgument(const ModuleCall& call, std::string message) {
  return MakeError(ErrorCode::kInvalidArgument, std::move(message)).At(call.loc);
}

InstancePtr MakeInstance(ModuleCall& call, std::string name, std::string dumpArgs,
                         std::optional<csg::NodeKind> geometry) {
  Instance inst;
  inst.name = std::move(name);
  inst.dumpArgs = std::move(dumpArgs);
  inst.loc = call.loc;
  inst.children = std::move(call.children);
  inst.geometry = std::move(geometry);
  return call.builder.Make(std::move(inst));
}

InstancePtr MakeFailing(ModuleCall& call, std::string name, std::string dumpArgs, Error error) {
  Instance inst;
  inst.name = std::move(name);
  inst.dumpArgs = std::move(dumpArgs);
  inst.loc = call.loc;
  inst.children = std::move(call.children);
  inst.unsupported = std::move(error);
  return call.builder.Make(std::move(inst));
}

InstancePtr MakeUnsupported(ModuleCall& call, std::string name, std::string dumpArgs) {
  return MakeFailing(
      call, std::move(name), std::move(dumpArgs),
      MakeError(ErrorCode::kUnsupported, std::string(call.name) + " is not supported yet")
          .At(call.loc));
}

std::optional<double> LookupRadius(ModuleCall& call, const Value& d, const Value& r,
                                   std::string_view dName, std::string_view rName) {
  if (d.IsNumber()) {
    if (r.IsNumber())
      Warn(call, "Ignoring radius variable \"" + std::string(rName) + "\" as diameter \"" +
                     std::string(dName) + "\" is defined too.");
    return d.AsNumber() / 2.0;
  }
  if (r.IsNumber()) return r.AsNumber();
  return std::nullopt;
}

int ToInt(const Value& v) {
  if (!v.IsNumber() || !(std::fabs(v.AsNumber()) < 2147483647.0)) return 0;
  return static_cast<int>(v.AsNumber());
}

bool GetVec2(const Value& v, double out[2]) {
  if (!v.IsVector() || v.AsVector().size() != 2) return false;
  const auto& items = v.AsVector();
  if (!items[0].IsNumber() || !items[1].IsNumber()) return false;
  out[0] = items[0].AsNumber();
  out[1] = items[1].AsNumber();
  return true;
}

bool GetVec3(const Value& v, double out[3], double dflt) {
  if (!v.IsVector()) return false;
  const auto& items = v.AsVector();
  if (items.size() == 2) {
    // OpenSCAD keeps what a failed 2-vector conversion left, and reports success.
    GetVec2(v, out);
    out[2] = dflt;
    return true;
  }
  if (items.size() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    if (!items[i].IsNumber()) return false;
    out[i] = items[i].AsNumber();
  }
  return true;
}

std::string DumpString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        out += c;
    }
  }
  out += '"';
  return out;
}

}  // namespace coons::io::scad
