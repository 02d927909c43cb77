// The table of built-in modules: one entry per module, joined from the parts that define them.
#include <vector>

#include "module_tables.h"

namespace coons::io::scad {

std::span<const BuiltinModule> BuiltinModules() {
  static const std::vector<BuiltinModule> all = [] {
    std::vector<BuiltinModule> v;
    for (auto part : {PrimitiveModules(), TransformModules(), CombiningModules(),
                      PendingGeometryModules(), SceneExtensionModules(), SurfaceModules()})
      v.insert(v.end(), part.begin(), part.end());
    return v;
  }();
  return all;
}

}  // namespace coons::io::scad
