#pragma once
// import() of 2D drawings (.dxf, .svg) as shape leaves (private to the scene modules).

#include <string>

#include "coons/kernel/math.h"
#include "coons/tessellate/fragments.h"
#include "module_support.h"

namespace coons::io::scad {

/// The import() parameters a drawing takes.
struct ImportShape {
  std::string path;   ///< resolved
  std::string layer;  ///< DXF
  kernel::Vec2 origin{0.0, 0.0};
  double scale = 1.0;
  tessellate::Fragments fragments;
  bool center = false;  ///< SVG
  double dpi = 72.0;    ///< SVG
};

/// The instance import(...) makes for a drawing: a csg::ShapeLeaf "import" with the DXF
/// region, or for SVG the union of one leaf per drawn element (OpenSCAD unions them). The
/// readers' warnings become the call's warnings; a file that cannot be read, or is
/// malformed, keeps its error (located in the file, else at `fileArg`) in the instance.
InstancePtr ImportShapeInstance(ModuleCall& call, std::string dumpArgs, const ImportShape& shape,
                                const FileLoc& fileArg);

}  // namespace coons::io::scad
