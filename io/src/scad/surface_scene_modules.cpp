// Single surfaces and derived solids in scenes: bicubic_patch(points), bezier_surface(grid),
// bspline_surface(points, degree, knots, weights) and lathe(points | curve, angle) become
// patch-network leaves (one helper, NetworkLeaf, tessellated under $tol / $ang when the scene is
// evaluated); subdivide(scheme, levels) polyhedron(...) becomes a mesh leaf, the cage's limit
// surface or its refined mesh, computed when the call is evaluated.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "coons/curves/bspline_curve.h"
#include "coons/curves/knots.h"
#include "coons/kernel/aabb.h"
#include "coons/surfaces/control_grid.h"
#include "coons/surfaces/revolution.h"
#include "coons/surfaces/subdivision_surface.h"
#include "curve_values.h"
#include "module_support.h"
#include "surface_module_support.h"

namespace coons::io::scad {

using surfaces::ControlGrid;

// Bad arguments stop the evaluation with an error at the argument, as a sphere of radius -2.5.
Error ArgError(const ModuleCall& call, std::string_view param, std::size_t position,
               std::string message) {
  return Error(ErrorCode::kInvalidArgument, std::move(message))
      .At(ArgumentLoc(call, param, position));
}

// A vector of 3D points (2D ones get z = 0).
Result<std::vector<kernel::Vec3>> PointList(const ModuleCall& call, std::string_view module,
                                            std::string_view param, std::size_t position,
                                            const Value& v) {
  if (!v.IsVector())
    return ArgError(call, param, position,
                    std::string(module) + " " + std::string(param) +
                        " must be a vector of points (got " + v.ToEchoString() + ")");
  std::vector<kernel::Vec3> out;
  for (const Value& p : v.AsVector()) {
    double xyz[3];
    if (!GetVec3(p, xyz, 0.0) || !std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) ||
        !std::isfinite(xyz[2]))
      return ArgError(call, param, position,
                      std::string(module) + " " + std::string(param) + "[" +
                          std::to_string(out.size()) + "] must be a point of finite numbers (got " +
                          p.ToEchoString() + ")");
    out.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  return out;
}

// A grid of points: a vector of rows of points, checked rectangular by ValidateGrid.
Result<ControlGrid> PointGrid(const ModuleCall& call, std::string_view module,
                              std::string_view param, std::size_t position, const Value& v,
                              int minRows, int minCols) {
  if (!v.IsVector())
    return ArgError(call, param, position,
                    std::string(module) + " " + std::string(param) +
                        " must be a grid (a vector of rows of points) (got " + v.ToEchoString() +
                        ")");
  ControlGrid grid;
  for (const Value& row : v.AsVector()) {
    auto points = PointList(call, module, param, position, row);
    if (!points.ok())
      return ArgError(call, param, position,
                      std::string(module) + " " + std::string(param) + " row " +
                          std::to_string(grid.size()) + ": " + points.error().message());
    grid.push_back(std::move(points).value());
  }
  Status s = surfaces::ValidateGrid(grid, minRows, minCols);
  if (!s.ok())
    return ArgError(call, param, position, std::string(module) + ": " + s.error().message());
  return grid;
}

namespace {

std::vector<kernel::Vec3> Flatten(const ControlGrid& grid) {
  std::vector<kernel::Vec3> out;
  for (const auto& row : grid) out.insert(out.end(), row.begin(), row.end());
  return out;
}

// A surface the library refused: the argument's location, the module's name.
Error SurfaceError(const ModuleCall& call, std::string_view module, std::string_view param,
                   std::size_t position, const Error& e) {
  return Error(e.code(), std::string(module) + ": " + e.message())
      .At(ArgumentLoc(call, param, position));
}

Result<InstancePtr> BicubicPatch(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"points", "tolerance", "angle"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  auto points = PointList(call, "bicubic_patch", "points", 0, a[0]);
  if (!points.ok()) return std::move(points).error();
  if (points->size() != 16)
    return ArgError(call, "points", 0,
                    "bicubic_patch needs 16 points (4 rows of 4, row-major as BPT), got " +
                        std::to_string(points->size()));
  auto patch = surfaces::BezierSurface::Create(3, 3, *points);
  if (!patch.ok()) return SurfaceError(call, "bicubic_patch", "points", 0, patch.error());
  const auto tol = ReadSurfaceTolerance(call, "bicubic_patch", a, 1, 2);
  std::string text = "points = " + a[0].ToEchoString() + ", " + SurfaceToleranceText(tol);
  return NetworkLeaf(call, "bicubic_patch", "bicubic_patch", std::move(text), {patch->ToBSpline()},
                     tol, {});
}

Result<InstancePtr> BezierSurfaceModule(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"grid", "tolerance", "angle"};
  static constexpr std::string_view kNamed[] = {"grids"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  std::vector<surfaces::BSplineSurface> patches;
  std::vector<Value> grids;
  std::string_view param = "grid";
  std::size_t position = 0;
  if (a.given[3] && !a.given[0]) {
    param = "grids";
    position = 3;
    if (!a[3].IsVector() || a[3].AsVector().empty())
      return ArgError(call, "grids", 3,
                      "bezier_surface grids must be a non-empty vector of grids (got " +
                          a[3].ToEchoString() + ")");
    for (const Value& g : a[3].AsVector()) grids.push_back(g);
  } else {
    grids.push_back(a[0]);
  }
  for (const Value& g : grids) {
    auto grid = PointGrid(call, "bezier_surface", param, position, g, 2, 2);
    if (!grid.ok()) return std::move(grid).error();
    auto patch = surfaces::BezierFromGrid(*grid);
    if (!patch.ok()) return SurfaceError(call, "bezier_surface", param, position, patch.error());
    patches.push_back(patch->ToBSpline());
  }
  const auto tol = ReadSurfaceTolerance(call, "bezier_surface", a, 1, 2);
  std::string text =
      std::string(param) + " = " + a[position].ToEchoString() + ", " + SurfaceToleranceText(tol);
  return NetworkLeaf(call, "bezier_surface", "bezier_surface", std::move(text), std::move(patches),
                     tol, {});
}

// `degree` as p (both directions) or [p, q].
Result<std::pair<int, int>> Degrees(const ModuleCall& call, const Value& v) {
  auto one = [](const Value& x) -> std::optional<int> {
    if (!x.IsNumber() || !std::isfinite(x.AsNumber())) return std::nullopt;
    const double d = x.AsNumber();
    if (d != std::floor(d) || d < 1 || d > curves::kMaxDegree) return std::nullopt;
    return static_cast<int>(d);
  };
  const std::string rule = "bspline_surface degree must be an integer in [1, " +
                           std::to_string(curves::kMaxDegree) + "] or a pair of them (got " +
                           v.ToEchoString() + ")";
  if (v.IsUndef()) return std::pair{3, 3};
  if (auto p = one(v)) return std::pair{*p, *p};
  if (v.IsVector() && v.AsVector().size() == 2)
    if (auto p = one(v.AsVector()[0]))
      if (auto q = one(v.AsVector()[1])) return std::pair{*p, *q};
  return ArgError(call, "degree", 1, rule);
}

Result<std::vector<double>> NumberList(const ModuleCall& call, std::string_view param,
                                       std::size_t position, const Value& v,
                                       std::string_view what) {
  if (!v.IsVector())
    return ArgError(call, param, position,
                    "bspline_surface " + std::string(what) + " must be a vector of numbers (got " +
                        v.ToEchoString() + ")");
  std::vector<double> out;
  for (const Value& x : v.AsVector()) {
    if (!x.IsNumber() || !std::isfinite(x.AsNumber()))
      return ArgError(call, param, position,
                      "bspline_surface " + std::string(what) + "[" + std::to_string(out.size()) +
                          "] must be a finite number (got " + x.ToEchoString() + ")");
    out.push_back(x.AsNumber());
  }
  return out;
}

Result<InstancePtr> BSplineSurfaceModule(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"points",  "degree",    "knots",
                                                 "weights", "tolerance", "angle"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  auto degrees = Degrees(call, a[1]);
  if (!degrees.ok()) return std::move(degrees).error();
  const auto [p, q] = *degrees;
  auto grid = PointGrid(call, "bspline_surface", "points", 0, a[0], p + 1, q + 1);
  if (!grid.ok()) return std::move(grid).error();
  const int numU = static_cast<int>(grid->size()), numV = static_cast<int>((*grid)[0].size());
  std::vector<double> weights;
  if (!a[3].IsUndef()) {
    if (!a[3].IsVector() || a[3].AsVector().size() != grid->size())
      return ArgError(call, "weights", 3,
                      "bspline_surface weights must be a grid of " + std::to_string(numU) +
                          " rows of " + std::to_string(numV) + " numbers (got " +
                          a[3].ToEchoString() + ")");
    for (const Value& row : a[3].AsVector()) {
      auto w = NumberList(call, "weights", 3, row, "weights row");
      if (!w.ok()) return std::move(w).error();
      if (w->size() != static_cast<std::size_t>(numV))
        return ArgError(call, "weights", 3,
                        "bspline_surface weights row has " + std::to_string(w->size()) +
                            " numbers; the points grid has " + std::to_string(numV) + " columns");
      weights.insert(weights.end(), w->begin(), w->end());
    }
  }
  Result<surfaces::BSplineSurface> surface = Error(ErrorCode::kInternal, "unset");
  if (a[2].IsUndef()) {
    surface = surfaces::BSplineSurface::CreateClampedUniform(p, q, numU, numV, Flatten(*grid),
                                                             std::move(weights));
  } else {
    if (!a[2].IsVector() || a[2].AsVector().size() != 2)
      return ArgError(
          call, "knots", 2,
          "bspline_surface knots must be [knots_u, knots_v] (got " + a[2].ToEchoString() + ")");
    auto ku = NumberList(call, "knots", 2, a[2].AsVector()[0], "knots u");
    if (!ku.ok()) return std::move(ku).error();
    auto kv = NumberList(call, "knots", 2, a[2].AsVector()[1], "knots v");
    if (!kv.ok()) return std::move(kv).error();
    surface = surfaces::BSplineSurface::Create(p, q, std::move(ku).value(), std::move(kv).value(),
                                               numU, numV, Flatten(*grid), std::move(weights));
  }
  if (!surface.ok()) return SurfaceError(call, "bspline_surface", "points", 0, surface.error());
  const auto tol = ReadSurfaceTolerance(call, "bspline_surface", a, 4, 5);
  std::string text = "points = " + a[0].ToEchoString() + ", degree = [" + std::to_string(p) + ", " +
                     std::to_string(q) + "]";
  if (!a[2].IsUndef()) text += ", knots = " + a[2].ToEchoString();
  if (!a[3].IsUndef()) text += ", weights = " + a[3].ToEchoString();
  text += ", " + SurfaceToleranceText(tol);
  return NetworkLeaf(call, "bspline_surface", "bspline_surface", std::move(text),
                     {std::move(surface).value()}, tol, {});
}

// A curve profile goes to LatheCurve (curve_scene_modules.cpp). The [r, z] profile as a polyline
// (degree-1 B-spline segments through the points) in the xz plane, revolved about z. Seams of a
// 360° turn and of a closed profile are found as shared edges within a tolerance (the arc's end row
// is computed from cos/sin of 2 pi, not bit-equal to its start).
Result<InstancePtr> Lathe(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"points", "angle", "tolerance", "angular"};
  static constexpr std::string_view kNamed[] = {"curve"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  double angle = 360.0;
  if (!a[1].IsUndef()) {
    if (!a[1].IsNumber() || !(a[1].AsNumber() > 0.0) || !(a[1].AsNumber() <= 360.0))
      return ArgError(call, "angle", 1,
                      "lathe angle must be a number in (0, 360] (got " + a[1].ToEchoString() + ")");
    angle = a[1].AsNumber();
  }
  const Value& profileValue = a.given[4] ? a[4] : a[0];
  if (IsCurveValue(profileValue))
    return LatheCurve(call, profileValue, a.given[4] ? "curve" : "points", a.given[4] ? 4 : 0,
                      angle, ReadSurfaceTolerance(call, "lathe", a, 2, 3));
  if (!a[0].IsVector())
    return ArgError(
        call, "points", 0,
        "lathe points must be a curve or a vector of [r, z] (got " + a[0].ToEchoString() + ")");
  std::vector<kernel::Vec3> profile;
  for (const Value& p : a[0].AsVector()) {
    double rz[2];
    if (!GetVec2(p, rz) || !std::isfinite(rz[0]) || !std::isfinite(rz[1]) || rz[0] < 0.0)
      return ArgError(call, "points", 0,
                      "lathe points[" + std::to_string(profile.size()) +
                          "] must be [r, z] with finite r >= 0 and z (got " + p.ToEchoString() +
                          ")");
    profile.emplace_back(rz[0], 0.0, rz[1]);
  }
  if (profile.size() < 2)
    return ArgError(call, "points", 0,
                    "lathe needs at least 2 profile points, got " + std::to_string(profile.size()));
  // One patch per profile segment: the tessellator then never spans a profile corner (a
  // single degree-1 profile gave 54k triangles at 1e-2 on a rectangle), and the rows of
  // neighbouring segments, revolved from the same point, match bit for bit.
  std::vector<surfaces::BSplineSurface> patches;
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    if (profile[i] == profile[i + 1]) continue;
    auto curve = curves::BSplineCurve::CreateClampedUniform(1, {profile[i], profile[i + 1]});
    if (!curve.ok()) return SurfaceError(call, "lathe", "points", 0, curve.error());
    auto surface = surfaces::Revolve(*curve, kernel::Vec3(0.0), kernel::Vec3(0.0, 0.0, 1.0), 0.0,
                                     angle * M_PI / 180.0);
    if (!surface.ok()) return SurfaceError(call, "lathe", "points", 0, surface.error());
    patches.push_back(std::move(surface).value());
  }
  if (patches.empty())
    return ArgError(call, "points", 0, "lathe profile points are all the same point");
  const auto tol = ReadSurfaceTolerance(call, "lathe", a, 2, 3);
  std::string text = "points = " + a[0].ToEchoString() + ", angle = " + DumpNumber(angle) + ", " +
                     SurfaceToleranceText(tol);
  double size = 0.0;
  for (const kernel::Vec3& p : profile) size = std::max({size, std::abs(p.x), std::abs(p.z)});
  surfaces::NetworkOptions options;
  options.matchTolerance = 1e-12 * std::max(size, 1.0);
  return NetworkLeaf(call, "lathe", "lathe", std::move(text), std::move(patches), tol, options);
}

// The polyhedron below subdivide(): the first child, through groups of one child.
const tessellate::PolyhedronSpec* CagePolyhedron(const ModuleCall& call) {
  if (call.children.size() != 1) return nullptr;
  const Instance* inst = call.children[0].get();
  while (inst && !inst->geometry && inst->children.size() == 1) inst = inst->children[0].get();
  if (!inst || !inst->geometry) return nullptr;
  return std::get_if<tessellate::PolyhedronSpec>(&*inst->geometry);
}

Result<InstancePtr> Subdivide(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"scheme", "levels", "tolerance"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  surfaces::SubdivisionOptions options;
  if (!a[0].IsUndef()) {
    const std::string s = a[0].IsString() ? a[0].AsString() : "";
    if (s == "catmull_clark")
      options.scheme = surfaces::SubdivisionScheme::kCatmullClark;
    else if (s == "loop")
      options.scheme = surfaces::SubdivisionScheme::kLoop;
    else
      return ArgError(call, "scheme", 0,
                      "subdivide scheme must be \"catmull_clark\" or \"loop\" (got " +
                          a[0].ToEchoString() + ")");
  }
  std::optional<int> levels;
  if (!a[1].IsUndef()) {
    const double l = a[1].IsNumber() ? a[1].AsNumber() : -1.0;
    if (!(l >= 0.0 && l <= surfaces::kMaxRefinementLevel && l == std::floor(l)))
      return ArgError(call, "levels", 1,
                      "subdivide levels must be an integer in [0, " +
                          std::to_string(surfaces::kMaxRefinementLevel) + "] (got " +
                          a[1].ToEchoString() + ")");
    levels = static_cast<int>(l);
  }
  const tessellate::PolyhedronSpec* poly = CagePolyhedron(call);
  if (!poly) return InvalidArgument(call, "subdivide needs one polyhedron child (its cage)");
  surfaces::SubdivisionCage cage;
  cage.positions = poly->points;
  for (const auto& f : poly->faces) cage.AddFace(f);
  // OpenSCAD's polyhedron faces run clockwise seen from outside; the cage's run
  // counter-clockwise.
  for (std::size_t f = 0, o = 0; f < cage.FaceCount(); o += cage.faceSizes[f++])
    std::reverse(cage.faceVertices.begin() + o, cage.faceVertices.begin() + o + cage.faceSizes[f]);
  kernel::AABB box;
  for (const kernel::Vec3& p : cage.positions) box.Extend(p);
  auto surface = surfaces::SubdivisionSurface::Create(std::move(cage), options);
  if (!surface.ok())
    return Error(surface.error().code(), "subdivide cage: " + surface.error().message())
        .At(call.loc);
  std::string text = std::string("scheme = \"") + surfaces::ToString(options.scheme) + "\"";
  Result<kernel::Mesh> mesh = Error(ErrorCode::kInternal, "unset");
  if (levels) {
    text += ", levels = " + std::to_string(*levels);
    mesh = surface->RefineToMesh(*levels);
  } else {
    surfaces::LimitTessellationOptions lt;
    Value t = a[2];
    if (t.IsUndef()) t = SpecialAt(call, a, "$tol");
    if (t.IsNumber() && std::isfinite(t.AsNumber()) && t.AsNumber() > 0.0)
      lt.tolerance = t.AsNumber();
    else
      lt.tolerance = 1e-3 * box.Diagonal();
    text += ", tolerance = " + DumpNumber(lt.tolerance);
    auto limit = surface->TessellateLimit(lt);
    if (limit.ok())
      mesh = std::move(limit->mesh);
    else
      mesh = std::move(limit).error();
  }
  if (!mesh.ok())
    return Error(mesh.error().code(), "subdivide: " + mesh.error().message()).At(call.loc);
  csg::MeshLeaf leaf{std::make_shared<const kernel::Mesh>(std::move(mesh).value()), "subdivide"};
  return MakeInstance(call, "subdivide", std::move(text), csg::NodeKind(std::move(leaf)));
}

constexpr BuiltinModule kModules[] = {{"bicubic_patch", BicubicPatch},
                                      {"bezier_surface", BezierSurfaceModule},
                                      {"bspline_surface", BSplineSurfaceModule},
                                      {"lathe", Lathe},
                                      {"subdivide", Subdivide}};

}  // namespace

std::span<const BuiltinModule> SurfaceSceneModules() { return kModules; }

}  // namespace coons::io::scad
