#pragma once
// The parts of the built-in module table (private to io); BuiltinModules() joins them.

#include <span>

#include "builtins.h"

namespace coons::io::scad {

/// cube, sphere, cylinder, polyhedron, torus, import.
std::span<const BuiltinModule> PrimitiveModules();
/// translate, rotate, scale, mirror, multmatrix, resize.
std::span<const BuiltinModule> TransformModules();
/// union, difference, intersection, group, render, color.
std::span<const BuiltinModule> CombiningModules();
/// The modules that are parsed, checked and dumped but have no geometry yet: 2D shapes,
/// extrusions, hull, minkowski, text, surface, projection, offset, roof, fill.
std::span<const BuiltinModule> PendingGeometryModules();
/// patch_network (surface_modules.cpp), the single-surface modules
/// (surface_scene_modules.cpp) and the curve ones (curve_scene_modules.cpp).
std::span<const BuiltinModule> SurfaceModules();

}  // namespace coons::io::scad
