// Spline surfaces in scenes: patch_network(file = "x.bpt", tolerance, angle) reads a BPT patch
// set and makes a patch-network leaf, tessellated to the chordal tolerance (`tolerance`, else
// $tol, else 1e-3 of the network's size) and the angular one (`angle` in degrees, else $ang,
// else 28.65, OCCT's 0.5 rad) when the scene is evaluated.
#include <cmath>
#include <filesystem>
#include <memory>

#include "coons/io/bpt_format.h"
#include "coons/surfaces/patch_network.h"
#include "coons/tessellate/patch_network_spec.h"
#include "module_support.h"
#include "module_tables.h"

namespace coons::io::scad {
namespace {

// A positive finite number from the argument, else from the special variable, else unset.
std::optional<double> Positive(ModuleCall& call, const ModuleArgs& a, std::size_t index,
                               std::string_view special) {
  Value v = a[index];
  if (v.IsUndef()) v = SpecialAt(call, a, special);
  if (v.IsUndef()) return std::nullopt;
  if (!v.IsNumber() || !std::isfinite(v.AsNumber()) || !(v.AsNumber() > 0.0)) {
    Warn(call, "patch_network: " + std::string(special) + " must be a number > 0 (got " +
                   v.ToEchoString() + "); using the default");
    return std::nullopt;
  }
  return v.AsNumber();
}

Result<InstancePtr> PatchNetworkModule(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"file", "tolerance", "angle"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  if (!a[0].IsString())
    return InvalidArgument(call,
                           "patch_network needs a file name (got " + a[0].ToEchoString() + ")");
  std::filesystem::path path(a[0].AsString());
  if (path.is_relative() && !call.fileDirectory.empty())
    path = std::filesystem::path(std::string(call.fileDirectory)) / path;
  tessellate::SurfaceTolerance tol;
  if (auto t = Positive(call, a, 1, "$tol")) tol = {*t, false, tol.angular};
  if (auto g = Positive(call, a, 2, "$ang")) tol.angular = std::min(*g, 180.0) * M_PI / 180.0;
  std::string text =
      "file = " + DumpString(path.string()) + ", tolerance = " + DumpNumber(tol.chordal) +
      (tol.relative ? " (relative)" : "") + ", angle = " + DumpNumber(tol.angular * 180.0 / M_PI);
  auto patches = ReadBpt(path.string());
  if (!patches.ok()) {
    Error e = std::move(patches).error();
    if (!e.loc()) e = std::move(e).At(ArgumentLoc(call, "file", 0));
    return MakeFailing(call, "patch_network", std::move(text), std::move(e));
  }
  auto network = surfaces::PatchNetwork::FromBezier(*patches);
  if (!network.ok())
    return MakeFailing(
        call, "patch_network", std::move(text),
        Error(network.error().code(), path.string() + ": " + network.error().message())
            .At(call.loc));
  tessellate::PatchNetworkSpec spec{
      std::make_shared<const surfaces::PatchNetwork>(std::move(network).value()), tol,
      path.string()};
  return MakeInstance(call, "patch_network", std::move(text), csg::NodeKind(std::move(spec)));
}

constexpr BuiltinModule kSurfaces[] = {{"patch_network", PatchNetworkModule}};

}  // namespace

std::span<const BuiltinModule> SurfaceModules() { return kSurfaces; }

}  // namespace coons::io::scad
