#include "surface_module.h"

#include "coons/io/heightmap.h"
#include "coons/tessellate/heightmap.h"

namespace coons::io::scad {

InstancePtr SurfaceInstance(ModuleCall& call, std::string dumpArgs, const std::string& path,
                            bool center, bool invert, const FileLoc& fileArg) {
  auto fail = [&](Error e) {
    if (!e.loc()) e = std::move(e).At(fileArg);
    return MakeFailing(call, "surface", std::move(dumpArgs), std::move(e));
  };
  if (path.empty()) return fail(MakeError(ErrorCode::kInvalidArgument, "surface needs a file"));
  HeightmapReadOptions o;
  o.invert = invert;
  auto grid = ReadHeightmap(path, o);
  if (!grid.ok()) return fail(std::move(grid).error());
  auto mesh = tessellate::HeightmapMesh(grid.value(), center);
  if (!mesh.ok()) return fail(std::move(mesh).error());
  csg::MeshLeaf leaf{std::make_shared<const kernel::Mesh>(std::move(mesh).value()), path};
  return MakeInstance(call, "surface", std::move(dumpArgs), csg::NodeKind(std::move(leaf)));
}

}  // namespace coons::io::scad
