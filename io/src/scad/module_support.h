#pragma once
// What the built-in module handlers share (private to io): binding a call's arguments the way
// OpenSCAD's Parameters::parse does, the dump's number text, $fn/$fa/$fs, and making the
// instance.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "builtins.h"
#include "coons/tessellate/fragments.h"

namespace coons::io::scad {

/// A number as the .csg dump prints it: C++ ostream's default (6 significant digits, %g),
/// e.g. 0.707107, 1e+10, -0, inf, nan.
std::string DumpNumber(double v);
void AppendDumpNumber(std::string& out, double v);

/// The arguments of a module call bound to `positional` parameters (filled in order) and
/// `namedOnly` ones (given by name alone), as OpenSCAD binds them; values of unset
/// parameters are undef.
struct ModuleArgs {
  std::vector<Value> values;  ///< positional then namedOnly, undef when not given
  std::vector<bool> given;
  std::vector<Argument> specials;  ///< the call's own $-arguments
  const Value& operator[](std::size_t i) const { return values[i]; }
};
ModuleArgs BindModuleArgs(ModuleCall& call, std::span<const std::string_view> positional,
                          std::span<const std::string_view> namedOnly = {});

/// The value of `$name` at the call: its own $-argument, else the caller's dynamic scope.
Value SpecialAt(const ModuleCall& call, const ModuleArgs& args, std::string_view name);

/// $fn, $fa, $fs at the call, checked as OpenSCAD's CurveDiscretizer does ("$fn negative -
/// setting to 0", "$fs too small - clamping to 0.010000").
struct Discretizer {
  double fn = 0.0, fa = 12.0, fs = 2.0;
  tessellate::Fragments fragments() const { return {fn, fa, fs}; }
  /// "$fn = 0, $fa = 12, $fs = 2"
  std::string Dump() const;
};
Discretizer ReadDiscretizer(ModuleCall& call, const ModuleArgs& args);

/// For modules that take no children (the primitives): drops them with OpenSCAD's warning
/// "module cube() does not support child modules".
void NoChildren(ModuleCall& call);

/// Where the call gives parameter `name`: its named argument, else its positional one at
/// `position`; the call's location when it gives neither.
FileLoc ArgumentLoc(const ModuleCall& call, std::string_view name, std::size_t position);

/// An OpenSCAD-style warning at the call.
void Warn(ModuleCall& call, std::string message);

/// A kInvalidArgument error at the call: "sphere radius must be > 0 (got -2.5)".
Error InvalidArgument(const ModuleCall& call, std::string message);

/// The instance `name(dumpArgs)` of the call, with the call's children, interned.
InstancePtr MakeInstance(ModuleCall& call, std::string name, std::string dumpArgs,
                         std::optional<csg::NodeKind> geometry);

/// As MakeInstance, for an instance that dumps but cannot be converted: ToCsg gives `error`
/// (e.g. a sphere of radius -2.5, which the kernel cannot take; OpenSCAD would draw nothing).
InstancePtr MakeFailing(ModuleCall& call, std::string name, std::string dumpArgs, Error error);

/// As MakeInstance, for a module whose geometry does not exist yet: converting it gives
/// "`name` is not supported yet" (kUnsupported) at the call.
InstancePtr MakeUnsupported(ModuleCall& call, std::string name, std::string dumpArgs);

/// OpenSCAD's getVec3(x, y, z, default): a vector of 3 numbers, or of 2 (z = `dflt`).
bool GetVec3(const Value& v, double out[3], double dflt);
/// A vector of exactly 2 numbers.
bool GetVec2(const Value& v, double out[2]);

/// OpenSCAD's lookup_radius: the diameter `d` (halved) wins over the radius `r`, with the
/// warning "Ignoring radius variable "r" as diameter "d" is defined too."; nullopt when
/// neither is a number.
std::optional<double> LookupRadius(ModuleCall& call, const Value& d, const Value& r,
                                   std::string_view dName, std::string_view rName);

/// OpenSCAD's static_cast<int>(v.toDouble()), without its undefined behaviour out of range
/// (0 for non-numbers and for values past int's range).
int ToInt(const Value& v);

/// The dump's text of a bool.
inline const char* DumpBool(bool b) { return b ? "true" : "false"; }

/// An OpenSCAD string as the dump quotes it ("a\"b").
std::string DumpString(const std::string& s);

}  // namespace coons::io::scad
