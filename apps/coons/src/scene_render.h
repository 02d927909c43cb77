#pragma once
// What a scene says about rendering it (io::SceneSettings: camera(), light(), material(),
// background(), $vpr/$vpt/$vpd/$vpf) turned into the renderer's types.

#include <optional>
#include <vector>

#include "coons/io/scene_settings.h"
#include "coons/kernel/aabb.h"
#include "coons/kernel/result.h"
#include "coons/render/camera.h"
#include "coons/render/light.h"
#include "coons/render/material.h"

namespace coons::app {

/// How a scene's view is set: by camera() (exact eye, center, up and fov), by OpenSCAD's
/// viewport variables, or not at all.
struct SceneView {
  render::Camera camera;
  /// False when the scene gives a view direction but no distance ($vpr or $vpt without
  /// $vpd): the caller frames the model along `camera`'s direction.
  bool exact = true;
};

/// The scene's view: camera() when the scene calls it (it wins over the $vp* variables),
/// else the $vp* variables when any is set ($vpr default [55, 0, 25], $vpt [0, 0, 0],
/// $vpf 22.5 as in OpenSCAD; without $vpd the view is not exact), else nullopt.
std::optional<SceneView> SceneViewOf(const io::SceneSettings& settings);

/// The scene's lights in the renderer's form (sRGB colours made linear). Errors:
/// kInvalidArgument located at the light() call for a light the renderer refuses.
Result<std::vector<render::Light>> SceneLightsOf(const io::SceneSettings& settings);

/// `base` with the scene material's specular colour, shininess, texture and bump map (the
/// diffuse colour and opacity reach the leaves as their colour). Textures are projected
/// along z, one tile across the larger of the model's x and y extents (`bounds`); bumps are
/// 1 % of that extent high. Errors: an unreadable texture or bump PNG, located at the
/// material() call.
Result<render::Material> WithSceneMaterial(const io::SceneMaterial& material, render::Material base,
                                           const kernel::AABB& bounds);

}  // namespace coons::app
