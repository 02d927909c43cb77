// Surfaces made from curve values (curve_values.h) in scenes: lathe(curve, angle) (the curve
// branch of lathe), sweep(profile, path), tube(path, r), coons_patch(c0, c1, d0, d1), and
// teapot(). Each becomes a patch-network leaf (NetworkLeaf), tessellated under $tol / $ang
// when the scene is evaluated; the closed ones are solids. A closed profile swept along an
// open path is a capped mesh leaf instead (capped_sweep.cpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coons/curves/conics.h"
#include "coons/io/bpt_format.h"
#include "coons/surfaces/coons_patch.h"
#include "coons/surfaces/loft.h"
#include "coons/surfaces/revolution.h"
#include "coons/surfaces/sweep.h"
#include "curve_values.h"
#include "module_support.h"
#include "surface_module_support.h"
#include "teapot_data.h"

namespace coons::io::scad {

using curves::BSplineCurve;
using kernel::Vec3;

namespace {

// The curve of argument `param`, or its error at the argument.
Result<BSplineCurve> CurveArg(const ModuleCall& call, std::string_view module,
                              std::string_view param, std::size_t position, const Value& v) {
  auto c = CurveFromValue(v, std::string(module) + " " + std::string(param));
  if (!c.ok()) return ArgError(call, param, position, c.error().message());
  return c;
}

Error SurfaceFailure(const ModuleCall& call, std::string_view module, std::string_view param,
                     std::size_t position, const Error& e) {
  return Error(e.code(), std::string(module) + ": " + e.message())
      .At(ArgumentLoc(call, param, position));
}

// The same curve with every control point mapped by `f` (weights and knots kept).
template <typename F>
Result<BSplineCurve> MapPoints(const BSplineCurve& c, F f) {
  std::vector<Vec3> points;
  for (const Vec3& p : c.ControlPoints()) points.push_back(f(p));
  return BSplineCurve::Create(c.Degree(), c.Knots(), std::move(points), c.Weights());
}

double CurveSize(const BSplineCurve& c) {
  double s = 0.0;
  for (const Vec3& p : c.ControlPoints())
    s = std::max({s, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return s;
}

// A clamped curve whose ends meet (within 1e-12 of its size): a closed profile.
bool IsClosed(const BSplineCurve& c) {
  const auto& p = c.ControlPoints();
  return p.size() > 2 && glm::length(p.front() - p.back()) <= 1e-12 * std::max(CurveSize(c), 1.0);
}

// The network's match tolerance: seams computed through cos/sin or frames are equal to
// rounding, not bit for bit.
surfaces::NetworkOptions SeamOptions(double size) {
  surfaces::NetworkOptions o;
  o.matchTolerance = 1e-12 * std::max(size, 1.0);
  return o;
}

// ---- lathe(curve)

}  // namespace

Result<InstancePtr> LatheCurve(ModuleCall& call, const Value& profile, std::string_view param,
                               std::size_t position, double angleDegrees,
                               const tessellate::SurfaceTolerance& tol) {
  COONS_ASSIGN_OR_RETURN(BSplineCurve curve, CurveArg(call, "lathe", param, position, profile));
  // [r, z] in the curve's x and y; its control polygon must stay off the -r side (then, with
  // weights > 0, so does the curve).
  for (std::size_t i = 0; i < curve.ControlPoints().size(); ++i) {
    const Vec3& p = curve.ControlPoints()[i];
    if (p.x < 0.0 || p.z != 0.0)
      return ArgError(call, param, position,
                      "lathe profile control point " + std::to_string(i) + " is [" +
                          DumpNumber(p.x) + ", " + DumpNumber(p.y) + ", " + DumpNumber(p.z) +
                          "]: a profile is 2D, [r, z] with r >= 0");
  }
  auto xz = MapPoints(curve, [](const Vec3& p) { return Vec3(p.x, 0.0, p.y); });
  if (!xz.ok()) return SurfaceFailure(call, "lathe", param, position, xz.error());
  auto surface =
      surfaces::Revolve(*xz, Vec3(0.0), Vec3(0.0, 0.0, 1.0), 0.0, angleDegrees * M_PI / 180.0);
  if (!surface.ok()) return SurfaceFailure(call, "lathe", param, position, surface.error());
  std::string text = "curve = " + profile.ToEchoString() + ", angle = " + DumpNumber(angleDegrees) +
                     ", " + SurfaceToleranceText(tol);
  return NetworkLeaf(call, "lathe", "lathe", std::move(text), {std::move(surface).value()}, tol,
                     SeamOptions(CurveSize(curve)));
}

namespace {

// ---- sweep, tube

// The sweep at `sections`, or at 16, 32, ... 2048 sections until its measured error is at
// most a quarter of the chordal tolerance (the rest is the tessellation's).
struct FittedSurface {
  surfaces::ApproximateSurface swept;
  int sections = 0;
};
// The largest profile control points x sections a sweep builds (about 100 MB of points):
// a long polyline profile at 2048 sections would otherwise exhaust memory.
constexpr std::uint64_t kMaxSweepPoints = std::uint64_t{1} << 22;

Result<FittedSurface> FittedSweep(ModuleCall& call, std::string_view module,
                                  const BSplineCurve& profile, const BSplineCurve& path,
                                  std::optional<int> sections,
                                  const tessellate::SurfaceTolerance& tol) {
  const std::uint64_t perSection = static_cast<std::uint64_t>(profile.NumControlPoints());
  auto tooLarge = [&](int n) {
    return Error(ErrorCode::kLimitExceeded, std::string(module) + ": " +
                                                std::to_string(perSection) +
                                                " profile control points at " + std::to_string(n) +
                                                " sections are past the limit of " +
                                                std::to_string(kMaxSweepPoints) + " swept points");
  };
  if (sections) {
    if (perSection * *sections > kMaxSweepPoints) return tooLarge(*sections);
    COONS_ASSIGN_OR_RETURN(auto s, surfaces::Sweep(profile, path, {.sections = *sections}));
    return FittedSurface{std::move(s), *sections};
  }
  if (perSection * 16 > kMaxSweepPoints) return tooLarge(16);
  for (int n = 16;; n *= 2) {
    auto s = surfaces::Sweep(profile, path, {.sections = n});
    if (!s.ok()) return std::move(s).error();
    const double bound =
        tol.relative ? tol.chordal * s->surface.ControlBox().Diagonal() : tol.chordal;
    if (s->maxError <= 0.25 * bound) return FittedSurface{std::move(s).value(), n};
    if (2 * n > surfaces::kMaxLoftSections || perSection * 2 * n > kMaxSweepPoints) {
      Warn(call, std::string(module) + ": the sweep's measured error " + DumpNumber(s->maxError) +
                     " at " + std::to_string(n) + " sections is over a quarter of $tol (" +
                     DumpNumber(bound) + ")");
      return FittedSurface{std::move(s).value(), n};
    }
  }
}

Result<std::optional<int>> Sections(const ModuleCall& call, std::string_view module,
                                    std::size_t position, const Value& v) {
  if (v.IsUndef()) return std::optional<int>();
  const double d = v.IsNumber() ? v.AsNumber() : NAN;
  if (!(d >= 2 && d <= surfaces::kMaxLoftSections && d == std::floor(d)))
    return ArgError(call, "sections", position,
                    std::string(module) + " sections must be an integer in [2, " +
                        std::to_string(surfaces::kMaxLoftSections) + "] (got " + v.ToEchoString() +
                        ")");
  return std::optional<int>(static_cast<int>(d));
}

// The swept leaf: a patch-network leaf, or for a closed profile on an open path a solid,
// the side tessellated now (under the call's $tol / $ang) and capped (CappedSweepMesh).
// `pathPosition` and `profileParam` / `profilePosition` locate errors.
Result<InstancePtr> SweptLeaf(ModuleCall& call, std::string_view module, std::string text,
                              const BSplineCurve& profile, const BSplineCurve& path,
                              std::optional<int> sections, const tessellate::SurfaceTolerance& tol,
                              std::size_t pathPosition, std::string_view profileParam,
                              std::size_t profilePosition) {
  auto fitted = FittedSweep(call, module, profile, path, sections, tol);
  if (!fitted.ok()) return SurfaceFailure(call, module, "path", pathPosition, fitted.error());
  const surfaces::ApproximateSurface& swept = fitted->swept;
  const surfaces::NetworkOptions seams = SeamOptions(swept.surface.ControlBox().Diagonal());
  text += ", sections = " + std::to_string(fitted->sections) +
          ", error = " + DumpNumber(swept.maxError) + ", " + SurfaceToleranceText(tol);
  if (!IsClosed(profile) || IsClosed(path))
    return NetworkLeaf(call, module, std::string(module), std::move(text), {swept.surface}, tol,
                       seams);
  auto side = surfaces::PatchNetwork::Create({swept.surface}, seams);
  if (!side.ok()) return SurfaceFailure(call, module, profileParam, profilePosition, side.error());
  auto mesh = CappedSweepMesh(*side, tol);
  if (!mesh.ok())
    return Error(mesh.error().code(), std::string(module) + ": " + mesh.error().message())
        .At(call.loc);
  csg::MeshLeaf leaf{std::make_shared<const kernel::Mesh>(std::move(mesh).value()),
                     std::string(module)};
  return MakeInstance(call, std::string(module), std::move(text), csg::NodeKind(std::move(leaf)));
}

Result<InstancePtr> SweepModule(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"profile", "path", "sections", "tolerance",
                                                 "angle"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  COONS_ASSIGN_OR_RETURN(BSplineCurve profile, CurveArg(call, "sweep", "profile", 0, a[0]));
  COONS_ASSIGN_OR_RETURN(BSplineCurve path, CurveArg(call, "sweep", "path", 1, a[1]));
  COONS_ASSIGN_OR_RETURN(std::optional<int> sections, Sections(call, "sweep", 2, a[2]));
  const auto tol = ReadSurfaceTolerance(call, "sweep", a, 3, 4);
  std::string text = "profile = " + a[0].ToEchoString() + ", path = " + a[1].ToEchoString();
  return SweptLeaf(call, "sweep", std::move(text), profile, path, sections, tol, 1, "profile", 0);
}

Result<InstancePtr> TubeModule(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"path", "r", "sections", "tolerance", "angle"};
  static constexpr std::string_view kNamed[] = {"d"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  COONS_ASSIGN_OR_RETURN(BSplineCurve path, CurveArg(call, "tube", "path", 0, a[0]));
  double r = 1.0;
  std::string_view rParam = "r";
  std::size_t rPos = 1;
  if (a.given[5]) {
    rParam = "d", rPos = 5;
    r = a[5].IsNumber() ? a[5].AsNumber() / 2.0 : NAN;
  } else if (a.given[1]) {
    r = a[1].IsNumber() ? a[1].AsNumber() : NAN;
  }
  if (!(r > 0.0) || !std::isfinite(r))
    return ArgError(call, rParam, rPos,
                    "tube " + std::string(rParam) + " must be a finite number > 0 (got " +
                        a[rPos].ToEchoString() + ")");
  COONS_ASSIGN_OR_RETURN(std::optional<int> sections, Sections(call, "tube", 2, a[2]));
  // The exact rational circle in the profile plane z = 0 of the sweep's frames.
  auto circle = curves::Circle(Vec3(0.0), Vec3(0.0, 0.0, 1.0), r);
  if (!circle.ok()) return SurfaceFailure(call, "tube", rParam, rPos, circle.error());
  const auto tol = ReadSurfaceTolerance(call, "tube", a, 3, 4);
  std::string text = "path = " + a[0].ToEchoString() + ", r = " + DumpNumber(r);
  return SweptLeaf(call, "tube", std::move(text), *circle, path, sections, tol, 0, rParam, rPos);
}

// ---- coons_patch

Result<InstancePtr> CoonsPatchModule(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"c0", "c1", "d0", "d1", "tolerance", "angle"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  std::vector<BSplineCurve> c;
  for (std::size_t i = 0; i < 4; ++i) {
    COONS_ASSIGN_OR_RETURN(BSplineCurve curve, CurveArg(call, "coons_patch", kParams[i], i, a[i]));
    c.push_back(std::move(curve));
  }
  double size = 0.0;
  for (const BSplineCurve& k : c) size = std::max(size, CurveSize(k));
  surfaces::CoonsPatchOptions options;
  options.cornerTolerance = 1e-9 * std::max(size, 1.0);
  auto patch = surfaces::CoonsPatch(c[0], c[1], c[2], c[3], options);
  if (!patch.ok())
    return Error(patch.error().code(), "coons_patch: " + patch.error().message()).At(call.loc);
  const auto tol = ReadSurfaceTolerance(call, "coons_patch", a, 4, 5);
  std::string text;
  for (std::size_t i = 0; i < 4; ++i)
    text += std::string(kParams[i]) + " = " + a[i].ToEchoString() + ", ";
  text += SurfaceToleranceText(tol);
  return NetworkLeaf(call, "coons_patch", "coons_patch", std::move(text),
                     {std::move(patch).value()}, tol, {});
}

// ---- teapot

Result<InstancePtr> TeapotModule(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"tolerance", "angle"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  auto patches = ParseBpt(std::string(TeapotBpt()), "teapot.bpt");
  if (!patches.ok())
    return Error(ErrorCode::kInternal,
                 "teapot: the built-in data does not parse: " + patches.error().ToString())
        .At(call.loc);
  std::vector<surfaces::BSplineSurface> splines;
  for (const surfaces::BezierSurface& b : *patches) splines.push_back(b.ToBSpline());
  const auto tol = ReadSurfaceTolerance(call, "teapot", a, 0, 1);
  return NetworkLeaf(call, "teapot", "teapot", SurfaceToleranceText(tol), std::move(splines), tol,
                     {});
}

constexpr BuiltinModule kModules[] = {{"sweep", SweepModule},
                                      {"tube", TubeModule},
                                      {"coons_patch", CoonsPatchModule},
                                      {"teapot", TeapotModule}};

}  // namespace

std::span<const BuiltinModule> CurveSceneModules() { return kModules; }

}  // namespace coons::io::scad
