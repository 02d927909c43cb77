#pragma once
// surface(): the heightmap solid of a .dat or PNG file (private to the scene modules).

#include <string>

#include "module_support.h"

namespace coons::io::scad {

/// The instance surface(...) makes: a csg::MeshLeaf "surface" holding the solid
/// tessellate::HeightmapMesh builds from the file (io::ReadHeightmap). A file that cannot be
/// read or is malformed keeps its error (located in the file, else at `fileArg`).
InstancePtr SurfaceInstance(ModuleCall& call, std::string dumpArgs, const std::string& path,
                            bool center, bool invert, const FileLoc& fileArg);

}  // namespace coons::io::scad
