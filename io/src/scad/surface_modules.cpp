// Spline surfaces in scenes: patch_network(file = "x.bpt", tolerance, angle) reads a BPT patch
// set and makes a patch-network leaf, tessellated to the chordal tolerance (`tolerance`, else
// $tol, else 1e-3 of the network's size) and the angular one (`angle` in degrees, else $ang,
// else 28.65, OCCT's 0.5 rad) when the scene is evaluated. The single-surface modules
// (bicubic_patch, bezier_surface, bspline_surface, lathe, subdivide) are in
// surface_scene_modules.cpp and share NetworkLeaf / ReadSurfaceTolerance from here.
#include <cmath>
#include <filesystem>
#include <memory>

#include "coons/io/bpt_format.h"
#include "coons/surfaces/patch_network.h"
#include "coons/tessellate/patch_network_spec.h"
#include "module_support.h"
#include "module_tables.h"
#include "surface_module_support.h"

namespace coons::io::scad {
namespace {

// A positive finite number from the argument, else from the special variable, else unset.
std::optional<double> Positive(ModuleCall& call, std::string_view module, const ModuleArgs& a,
                               std::size_t index, std::string_view special) {
  Value v = a[index];
  if (v.IsUndef()) v = SpecialAt(call, a, special);
  if (v.IsUndef()) return std::nullopt;
  if (!v.IsNumber() || !std::isfinite(v.AsNumber()) || !(v.AsNumber() > 0.0)) {
    Warn(call, std::string(module) + ": " + std::string(special) + " must be a number > 0 (got " +
                   v.ToEchoString() + "); using the default");
    return std::nullopt;
  }
  return v.AsNumber();
}

}  // namespace

tessellate::SurfaceTolerance ReadSurfaceTolerance(ModuleCall& call, std::string_view module,
                                                  const ModuleArgs& a, std::size_t tolIndex,
                                                  std::size_t angIndex) {
  tessellate::SurfaceTolerance tol;
  if (auto t = Positive(call, module, a, tolIndex, "$tol")) tol = {*t, false, tol.angular};
  if (auto g = Positive(call, module, a, angIndex, "$ang"))
    tol.angular = std::min(*g, 180.0) * M_PI / 180.0;
  return tol;
}

std::string SurfaceToleranceText(const tessellate::SurfaceTolerance& tol) {
  return "tolerance = " + DumpNumber(tol.chordal) + (tol.relative ? " (relative)" : "") +
         ", angle = " + DumpNumber(tol.angular * 180.0 / M_PI);
}

Result<InstancePtr> NetworkLeaf(ModuleCall& call, std::string_view module, std::string name,
                                std::string text, std::vector<surfaces::BSplineSurface> patches,
                                const tessellate::SurfaceTolerance& tol,
                                const surfaces::NetworkOptions& options) {
  auto network = surfaces::PatchNetwork::Create(std::move(patches), options);
  if (!network.ok())
    return MakeFailing(
        call, std::string(module), std::move(text),
        Error(network.error().code(), name + ": " + network.error().message()).At(call.loc));
  tessellate::PatchNetworkSpec spec{
      std::make_shared<const surfaces::PatchNetwork>(std::move(network).value()), tol,
      std::move(name)};
  return MakeInstance(call, std::string(module), std::move(text), csg::NodeKind(std::move(spec)));
}

namespace {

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
  const tessellate::SurfaceTolerance tol = ReadSurfaceTolerance(call, "patch_network", a, 1, 2);
  std::string text = "file = " + DumpString(path.string()) + ", " + SurfaceToleranceText(tol);
  auto patches = ReadBpt(path.string());
  if (!patches.ok()) {
    Error e = std::move(patches).error();
    if (!e.loc()) e = std::move(e).At(ArgumentLoc(call, "file", 0));
    return MakeFailing(call, "patch_network", std::move(text), std::move(e));
  }
  std::vector<surfaces::BSplineSurface> splines;
  splines.reserve(patches->size());
  for (const surfaces::BezierSurface& b : *patches) splines.push_back(b.ToBSpline());
  return NetworkLeaf(call, "patch_network", path.string(), std::move(text), std::move(splines), tol,
                     {});
}

}  // namespace

std::span<const BuiltinModule> SurfaceModules() {
  static const std::vector<BuiltinModule> all = [] {
    std::vector<BuiltinModule> v{{"patch_network", PatchNetworkModule}};
    for (const BuiltinModule& m : SurfaceSceneModules()) v.push_back(m);
    return v;
  }();
  return all;
}

}  // namespace coons::io::scad
