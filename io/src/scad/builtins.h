#pragma once
// The registry of built-in functions and modules (private to io). Registering a built-in is
// one table entry: a name and a handler. The evaluator looks names up here after the user's
// definitions; it keeps for itself only the built-ins that need its scopes (echo, assert, let,
// for, intersection_for, if, children, parent_module, each, function literals).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "coons/kernel/error.h"
#include "coons/kernel/result.h"
#include "diagnostics.h"
#include "instance.h"
#include "value.h"

namespace coons::io::text {
class FontCatalog;
}

namespace coons::io::scad {

/// One evaluated argument of a call; `name` is empty for a positional one.
struct Argument {
  std::string name;
  Value value;
  FileLoc loc;  ///< where the argument's expression starts
};

/// Binds call arguments to `params` as OpenSCAD does, and warns as it does:
/// positional arguments fill the parameters in order ("Too many unnamed arguments
/// supplied"); a named argument sets its parameter ("argument \"a\" overrides positional
/// argument", "argument \"a\" supplied more than once"); a name that is no parameter warns
/// "variable \"d\" not specified as parameter" when `warnUnknown` (never for $-names, which
/// are returned in `specials`). Result: one optional value per parameter, unset when the call
/// did not give it (the caller applies the default).
struct BoundArguments {
  std::vector<std::optional<Value>> values;
  std::vector<Argument> specials;  ///< named $-arguments, in call order
  /// Named arguments that are no parameter (and no $-name), in call order: OpenSCAD still
  /// binds them in a user module's or function's scope.
  std::vector<Argument> unknown;
};
BoundArguments BindArguments(const std::vector<Argument>& args,
                             std::span<const std::string_view> params, const FileLoc& callLoc,
                             Diagnostics& diag, bool warnUnknown = true);

/// What a built-in function sees of its call.
struct FunctionCall {
  std::string_view name;
  FileLoc loc;
  std::vector<Argument> args;
  Diagnostics& diag;
  /// The seed source of rands() without a seed: one per evaluation, so that results never
  /// depend on anything but the input and the evaluation's options.
  std::uint64_t& randomState;
};
/// A built-in function returns its value (undef after a warning, as OpenSCAD does), or an
/// Error that stops the evaluation (an assert, a limit: located at the call).
using FunctionHandler = Result<Value> (*)(FunctionCall& call);
struct BuiltinFunction {
  std::string_view name;
  FunctionHandler handler;
};
/// All built-in functions (math, strings, lists, is_*, version, rands, ...).
std::span<const BuiltinFunction> BuiltinFunctions();
/// The built-in functions of one number that return a number (sin, sqrt, floor, ...): `fn`
/// gives what the handler of the same name returns for a call with one argument that is a
/// number, so that the evaluator can call it without building a FunctionCall.
struct NumberFunction {
  std::string_view name;
  double (*fn)(double);
};
std::span<const NumberFunction> NumberFunctions();

/// The dynamic ($-)variables visible at a call, as the evaluator resolves them.
class SpecialVariables {
 public:
  virtual ~SpecialVariables() = default;
  /// The value of `$name` (name includes the '$'), undef when unset.
  virtual Value Get(std::string_view name) const = 0;
};

/// What a built-in module sees of its instantiation. Its children are already evaluated, in
/// the caller's scope; modifiers (% # ! *) are applied by the evaluator.
struct ModuleCall {
  std::string_view name;
  FileLoc loc;
  std::vector<Argument> args;
  const SpecialVariables& specials;
  std::vector<InstancePtr> children;
  Diagnostics& diag;
  InstanceBuilder& builder;
  /// The scene's settings (camera, lights, materials, background) that scene-extension
  /// modules fill in.
  SceneSettings& settings;
  /// The folder of the file the call is written in (for import(), surface(), ...).
  std::string_view fileDirectory;
  /// The evaluation's fonts (for text()); nullptr: text() opens fonts of its own.
  text::FontCatalog* fonts = nullptr;
};
/// A built-in module returns its instance (nullptr for none, e.g. camera()), or an Error that
/// stops the evaluation (a sphere of radius -2.5: kInvalidArgument at the argument).
using ModuleHandler = Result<InstancePtr> (*)(ModuleCall& call);
struct BuiltinModule {
  std::string_view name;
  ModuleHandler handler;
};
/// All built-in modules (primitives, transforms, booleans, color, render, group, import, 2D,
/// extrusions, hull, minkowski, ..., and the scene extensions camera, light, material,
/// background).
std::span<const BuiltinModule> BuiltinModules();
/// The scene-extension modules alone (camera, light, material, background); BuiltinModules()
/// includes them.
std::span<const BuiltinModule> SceneExtensionModules();

}  // namespace coons::io::scad
