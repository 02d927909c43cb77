#pragma once
// What a scene file says about how to render it: camera, lights, materials, background
// (the scene-language extensions camera(), light(), material() and background(), and
// OpenSCAD's $vpr/$vpt/$vpd/$vpf). Unset parts leave the renderer's defaults, or the
// command line's options, in place.

#include <optional>
#include <string>
#include <vector>

#include "coons/kernel/error.h"
#include "coons/kernel/math.h"

namespace coons::io {

/// Material of a `material(...) { ... }` block (scene extension).
struct SceneMaterial {
  std::string name;
  kernel::Vec3 diffuse{0.8, 0.8, 0.8};  ///< sRGB, 0..1
  kernel::Vec3 specular{1.0, 1.0, 1.0};
  double shininess = 32.0;
  double opacity = 1.0;
  std::string texture;  ///< PNG path (resolved against the scene file), empty for none
  std::string bump;     ///< PNG height map, empty for none
  FileLoc loc;          ///< where the material() call is written (for the renderer's errors)
};

struct SceneCamera {
  kernel::Vec3 eye{0.0, -10.0, 0.0};
  kernel::Vec3 center{0.0, 0.0, 0.0};
  kernel::Vec3 up{0.0, 0.0, 1.0};
  double fovDegrees = 45.0;
};

struct SceneLight {
  enum class Type { kDirectional, kPoint, kSpot };
  Type type = Type::kDirectional;
  kernel::Vec3 position{0.0, 0.0, 10.0};
  kernel::Vec3 direction{0.0, 0.0, -1.0};
  kernel::Vec3 color{1.0, 1.0, 1.0};
  double intensity = 1.0;
  bool shadows = true;
  FileLoc loc;
};

/// What the scene says about how to render it. Unset parts leave the renderer's defaults (or
/// the command line's options) in place.
struct SceneSettings {
  std::optional<SceneCamera> camera;
  std::vector<SceneLight> lights;
  std::vector<SceneMaterial> materials;  ///< indexed by the material id in the csg tree
  std::optional<kernel::Vec4> background;
  /// OpenSCAD's viewport variables when the top-level scope assigns them.
  std::optional<kernel::Vec3> vpr, vpt;
  std::optional<double> vpd, vpf;
};

}  // namespace coons::io
