// Spline surfaces in scenes: patch_network(file = "x.bpt" | patches = [...], tolerance, angle,
// continuity, continuity_tolerance, match_tolerance) reads a BPT patch set (or inline Bezier
// grids) and makes a patch-network leaf, tessellated to the chordal tolerance (`tolerance`,
// else $tol, else 1e-3 of the network's size) and the angular one (`angle` in degrees, else
// $ang, else 28.65, OCCT's 0.5 rad) when the scene is evaluated; a required continuity is
// measured at the call (surfaces/continuity_report.h). The single-surface modules
// (bicubic_patch, bezier_surface, bspline_surface, lathe, subdivide) are in
// surface_scene_modules.cpp, the curve ones (sweep, tube, coons_patch, teapot) in
// curve_scene_modules.cpp; all share NetworkLeaf / ReadSurfaceTolerance from here.
#include <cmath>
#include <filesystem>
#include <memory>

#include "coons/io/bpt_format.h"
#include "coons/surfaces/continuity_report.h"
#include "coons/surfaces/control_grid.h"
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

namespace {

// The options that measure `required.level` at its tolerance.
surfaces::ContinuityOptions RequirementOptions(const ContinuityRequirement& required) {
  surfaces::ContinuityOptions o;
  if (!required.tolerance) return o;
  const double t = *required.tolerance;
  if (required.level == "C0") o.gapRelative = t;
  if (required.level == "G1") o.angleDegrees = t;
  if (required.level == "C1") o.crossRelative = t;
  if (required.level == "G2") o.curvatureRelative = t;
  return o;
}

// How far an edge is from `level`, as a fraction of its tolerance (> 1: it fails), and the
// text naming the measured quantity: "kink 12.5 degrees at t = 0.25 (tolerance 0.001)".
struct Miss {
  double ratio = 0.0;
  std::string text;
};
Miss EdgeMiss(const surfaces::EdgeContinuity& e, const surfaces::ContinuityReport& r,
              std::string_view level) {
  auto over = [](double value, double tol) {
    return value <= tol ? 0.0 : (tol > 0.0 ? value / tol : INFINITY);
  };
  auto at = [](const surfaces::EdgeMaximum& m) { return " at t = " + DumpNumber(m.t); };
  const surfaces::ContinuityOptions& o = r.options;
  Miss m{over(e.gap.value, r.gapTolerance), "gap " + DumpNumber(e.gap.value) + at(e.gap) +
                                                " (tolerance " + DumpNumber(r.gapTolerance) + ")"};
  if (m.ratio > 0.0 || level == "C0") return m;
  m = {over(e.angleDegrees.value, o.angleDegrees),
       "kink " + DumpNumber(e.angleDegrees.value) + " degrees" + at(e.angleDegrees) +
           " (tolerance " + DumpNumber(o.angleDegrees) + " degrees)"};
  if (m.ratio > 0.0 || level == "G1") return m;
  if (level == "C1")
    return {over(e.crossMismatchRelative.value, o.crossRelative),
            "cross-boundary derivative mismatch " + DumpNumber(e.crossMismatch.value) +
                " (relative " + DumpNumber(e.crossMismatchRelative.value) + ")" +
                at(e.crossMismatchRelative) + " (tolerance " + DumpNumber(o.crossRelative) +
                " relative)"};
  return {over(e.curvatureRelative.value, o.curvatureRelative),
          "normal curvature differs by " + DumpNumber(e.curvatureRelative.value) + " (relative)" +
              at(e.curvatureRelative) + " (tolerance " + DumpNumber(o.curvatureRelative) + ")"};
}

// Ok, or the located error naming the worst edge that misses `required`.
Status CheckContinuity(const ModuleCall& call, const std::string& name,
                       const surfaces::PatchNetwork& network,
                       const ContinuityRequirement& required) {
  auto report = surfaces::MeasureContinuity(network, RequirementOptions(required));
  if (!report.ok())
    return Error(report.error().code(), name + ": " + report.error().message()).At(call.loc);
  const surfaces::EdgeContinuity* worst = nullptr;
  Miss worstMiss;
  int failing = 0;
  for (const surfaces::EdgeContinuity& e : report->edges) {
    Miss m = EdgeMiss(e, *report, required.level);
    if (m.ratio <= 0.0) continue;
    ++failing;
    if (!worst || m.ratio > worstMiss.ratio) worst = &e, worstMiss = std::move(m);
  }
  if (!worst) return Status();
  return Error(ErrorCode::kGeometry,
               name + ": continuity " + required.level + " does not hold at " +
                   worst->edge.a.ToString() + " / " + worst->edge.b.ToString() + ": " +
                   worstMiss.text + "; " + std::to_string(failing) + " of " +
                   std::to_string(report->edges.size()) + " shared edges miss " + required.level +
                   " (measured " + worst->Verdict() + " there)")
      .At(call.loc);
}

}  // namespace

Result<InstancePtr> NetworkLeaf(ModuleCall& call, std::string_view module, std::string name,
                                std::string text, std::vector<surfaces::BSplineSurface> patches,
                                const tessellate::SurfaceTolerance& tol,
                                const surfaces::NetworkOptions& options,
                                const ContinuityRequirement& required) {
  auto network = surfaces::PatchNetwork::Create(std::move(patches), options);
  if (!network.ok())
    return MakeFailing(
        call, std::string(module), std::move(text),
        Error(network.error().code(), name + ": " + network.error().message()).At(call.loc));
  if (!required.level.empty()) {
    Status s = CheckContinuity(call, name, *network, required);
    if (!s.ok()) return std::move(s).error();
  }
  tessellate::PatchNetworkSpec spec{
      std::make_shared<const surfaces::PatchNetwork>(std::move(network).value()), tol,
      std::move(name)};
  return MakeInstance(call, std::string(module), std::move(text), csg::NodeKind(std::move(spec)));
}

namespace {

// continuity = "C0" | "G1" | "C1" | "G2" and its tolerance, checked.
Result<ContinuityRequirement> ReadRequirement(const ModuleCall& call, const ModuleArgs& a,
                                              std::size_t levelIndex, std::size_t tolIndex) {
  ContinuityRequirement r;
  if (!a[levelIndex].IsUndef()) {
    const std::string s = a[levelIndex].IsString() ? a[levelIndex].AsString() : "";
    if (s != "C0" && s != "G1" && s != "C1" && s != "G2")
      return ArgError(call, "continuity", levelIndex,
                      "patch_network continuity must be \"C0\", \"G1\", \"C1\" or \"G2\" "
                      "(got " +
                          a[levelIndex].ToEchoString() + ")");
    r.level = s;
  }
  if (!a[tolIndex].IsUndef()) {
    const Value& t = a[tolIndex];
    if (!t.IsNumber() || !std::isfinite(t.AsNumber()) || t.AsNumber() < 0.0)
      return ArgError(call, "continuity_tolerance", tolIndex,
                      "patch_network continuity_tolerance must be a finite number >= 0 (got " +
                          t.ToEchoString() + ")");
    if (r.level.empty())
      return ArgError(call, "continuity_tolerance", tolIndex,
                      "patch_network continuity_tolerance needs continuity = \"C0\" | \"G1\" "
                      "| \"C1\" | \"G2\"");
    r.tolerance = t.AsNumber();
  }
  return r;
}

// patches = [grid, ...]: Bezier patches of any degree, each a grid of rows of points (or 16
// points in a row, a bicubic patch as BPT lists it).
Result<std::vector<surfaces::BSplineSurface>> InlinePatches(const ModuleCall& call, const Value& v,
                                                            std::size_t index) {
  if (!v.IsVector() || v.AsVector().empty())
    return ArgError(call, "patches", index,
                    "patch_network patches must be a non-empty vector of patches (got " +
                        v.ToEchoString() + ")");
  std::vector<surfaces::BSplineSurface> out;
  for (const Value& p : v.AsVector()) {
    const std::string what = "patch_network patches[" + std::to_string(out.size()) + "]";
    Result<surfaces::BezierSurface> patch = Error(ErrorCode::kInternal, "unset");
    const bool flat = p.IsVector() && p.AsVector().size() == 16 && p.AsVector()[0].IsVector() &&
                      !p.AsVector()[0].AsVector().empty() &&
                      p.AsVector()[0].AsVector()[0].IsNumber();
    if (flat) {
      auto points = PointList(call, what, "patches", index, p);
      if (!points.ok()) return std::move(points).error();
      patch = surfaces::BezierSurface::Create(3, 3, std::move(points).value());
    } else {
      auto grid = PointGrid(call, what, "patches", index, p, 2, 2);
      if (!grid.ok()) return std::move(grid).error();
      patch = surfaces::BezierFromGrid(*grid);
    }
    if (!patch.ok()) return ArgError(call, "patches", index, what + ": " + patch.error().message());
    out.push_back(patch->ToBSpline());
  }
  return out;
}

Result<InstancePtr> PatchNetworkModule(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"file", "tolerance", "angle"};
  static constexpr std::string_view kNamed[] = {"patches", "continuity", "continuity_tolerance",
                                                "match_tolerance"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  COONS_ASSIGN_OR_RETURN(ContinuityRequirement required, ReadRequirement(call, a, 4, 5));
  surfaces::NetworkOptions options;
  if (!a[6].IsUndef()) {
    if (!a[6].IsNumber() || !std::isfinite(a[6].AsNumber()) || a[6].AsNumber() < 0.0)
      return ArgError(call, "match_tolerance", 6,
                      "patch_network match_tolerance must be a finite number >= 0 (got " +
                          a[6].ToEchoString() + ")");
    options.matchTolerance = a[6].AsNumber();
  }
  const tessellate::SurfaceTolerance tol = ReadSurfaceTolerance(call, "patch_network", a, 1, 2);
  std::string suffix = ", " + SurfaceToleranceText(tol);
  if (!required.level.empty()) suffix += ", continuity = " + DumpString(required.level);
  if (a.given[3] && !a.given[0]) {
    COONS_ASSIGN_OR_RETURN(std::vector<surfaces::BSplineSurface> splines,
                           InlinePatches(call, a[3], 3));
    return NetworkLeaf(call, "patch_network", "patch_network",
                       "patches = " + a[3].ToEchoString() + suffix, std::move(splines), tol,
                       options, required);
  }
  if (!a[0].IsString())
    return InvalidArgument(call, "patch_network needs a file name or patches = [...] (got " +
                                     a[0].ToEchoString() + ")");
  std::filesystem::path path(a[0].AsString());
  if (path.is_relative() && !call.fileDirectory.empty())
    path = std::filesystem::path(std::string(call.fileDirectory)) / path;
  std::string text = "file = " + DumpString(path.string()) + suffix;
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
                     options, required);
}

}  // namespace

std::span<const BuiltinModule> SurfaceModules() {
  static const std::vector<BuiltinModule> all = [] {
    std::vector<BuiltinModule> v{{"patch_network", PatchNetworkModule}};
    for (const BuiltinModule& m : SurfaceSceneModules()) v.push_back(m);
    for (const BuiltinModule& m : CurveSceneModules()) v.push_back(m);
    return v;
  }();
  return all;
}

}  // namespace coons::io::scad
