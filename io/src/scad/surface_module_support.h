#pragma once
// What the surface modules share (private to io): the tessellation tolerances read from the
// call, and the patch-network leaf they all make.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "builtins.h"
#include "coons/surfaces/bspline_surface.h"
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

/// The instance `module(text)` whose leaf is the network of `patches` (PatchNetwork::Create
/// with `options`), tessellated to `tol`, named `name` in messages. A network that cannot be
/// built gives a failing instance ("name: <the network's error>" at the call).
Result<InstancePtr> NetworkLeaf(ModuleCall& call, std::string_view module, std::string name,
                                std::string text, std::vector<surfaces::BSplineSurface> patches,
                                const tessellate::SurfaceTolerance& tol,
                                const surfaces::NetworkOptions& options);

/// bicubic_patch, bezier_surface, bspline_surface, lathe, subdivide
/// (surface_scene_modules.cpp).
std::span<const BuiltinModule> SurfaceSceneModules();

}  // namespace coons::io::scad
