#pragma once
// What the surface modules share (private to io): the tessellation tolerances read from the
// call, and the patch-network leaf they all make.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "builtins.h"
#include "coons/surfaces/bspline_surface.h"
#include "coons/surfaces/control_grid.h"
#include "coons/surfaces/patch_network.h"
#include "coons/tessellate/surface_tessellation.h"
#include "module_support.h"

namespace coons::io::scad {

/// The chordal tolerance from argument `tolIndex` (absolute), else $tol, else 1e-3 of the
/// network's size (relative); the angular one from argument `angIndex` in degrees, else $ang,
/// else 0.5 rad. A value that is not a number > 0 warns "`module`: $tol must be a number > 0"
/// and takes the default.
tessellate::SurfaceTolerance ReadSurfaceTolerance(ModuleCall& call, std::string_view module,
                                                  const ModuleArgs& a, std::size_t tolIndex,
                                                  std::size_t angIndex);
/// "tolerance = 0.001 (relative), angle = 28.6479" as the dump prints it.
std::string SurfaceToleranceText(const tessellate::SurfaceTolerance& tol);

/// A continuity every shared edge of a network must meet (patch_network(continuity = ...)).
struct ContinuityRequirement {
  /// "C0", "G1", "C1" or "G2"; empty: no requirement.
  std::string level;
  /// The tolerance of that level (gap relative to the control diagonal for C0, degrees for
  /// G1, relative cross mismatch for C1, relative curvature difference for G2); unset: the
  /// ContinuityOptions default.
  std::optional<double> tolerance;
};

/// The instance `module(text)` whose leaf is the network of `patches` (PatchNetwork::Create
/// with `options`), tessellated to `tol`, named `name` in messages. A network that cannot be
/// built gives a failing instance ("name: <the network's error>" at the call). A network that
/// misses `required` is a located error at the call naming the worst edge, the measured gap
/// or angle (or mismatch) and where on the edge it occurs.
Result<InstancePtr> NetworkLeaf(ModuleCall& call, std::string_view module, std::string name,
                                std::string text, std::vector<surfaces::BSplineSurface> patches,
                                const tessellate::SurfaceTolerance& tol,
                                const surfaces::NetworkOptions& options,
                                const ContinuityRequirement& required = {});

/// A kInvalidArgument error at the call's argument `param` (position `position`).
Error ArgError(const ModuleCall& call, std::string_view param, std::size_t position,
               std::string message);
/// A vector of 3D points (2D ones get z = 0), each finite; errors name module, param, index.
Result<std::vector<kernel::Vec3>> PointList(const ModuleCall& call, std::string_view module,
                                            std::string_view param, std::size_t position,
                                            const Value& v);
/// A grid of points (a vector of rows), rectangular, at least minRows x minCols.
Result<surfaces::ControlGrid> PointGrid(const ModuleCall& call, std::string_view module,
                                        std::string_view param, std::size_t position,
                                        const Value& v, int minRows, int minCols);

/// lathe(curve, angle): the curve's [r, z] control polygon revolved about z by `angle`
/// degrees as one exact NURBS patch (a closed profile, or one that meets the axis at both
/// ends, bounds a solid). `param`/`position` locate errors.
Result<InstancePtr> LatheCurve(ModuleCall& call, const Value& profile, std::string_view param,
                               std::size_t position, double angleDegrees,
                               const tessellate::SurfaceTolerance& tol);

/// The closed solid of a one-patch swept side whose two ends are closed loops: the side
/// tessellated to `tol`, each end closed by a flat cap triangulated from the side's boundary
/// vertices (ear clipping in the loop's plane), outward. Errors: those of the tessellation, and
/// kGeometry when the side's open boundary is not two simple loops.
Result<kernel::Mesh> CappedSweepMesh(const surfaces::PatchNetwork& side,
                                     const tessellate::SurfaceTolerance& tol);

/// bicubic_patch, bezier_surface, bspline_surface, lathe, subdivide
/// (surface_scene_modules.cpp).
std::span<const BuiltinModule> SurfaceSceneModules();
/// sweep, tube, coons_patch, teapot (curve_scene_modules.cpp).
std::span<const BuiltinModule> CurveSceneModules();

}  // namespace coons::io::scad
