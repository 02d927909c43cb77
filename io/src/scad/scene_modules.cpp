// The scene-extension modules (camera, light, material, background). This file belongs to the
// scene part of the language, which fills the table; until then there are none.
#include "builtins.h"

namespace coons::io::scad {

std::span<const BuiltinModule> SceneExtensionModules() { return {}; }

}  // namespace coons::io::scad
