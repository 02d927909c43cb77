#include "import_shapes.h"

#include "coons/csg/region_booleans.h"
#include "coons/io/dxf.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/svg.h"

namespace coons::io::scad {
namespace {

// OpenSCAD's result: the union of the elements' (even-odd) regions. Without the 2D booleans
// (csg::Combine unsupported) elements whose bounding boxes are pairwise disjoint are still
// exact as one region as given; overlapping ones keep the boolean's error.
Result<kernel::Region2> MergeShapes(std::vector<kernel::Region2> shapes) {
  if (shapes.empty()) return kernel::Region2{};
  if (shapes.size() == 1) return std::move(shapes[0]);
  auto combined = csg::Combine(csg::BooleanOp::kUnion, shapes);
  if (combined.ok() || combined.error().code() != ErrorCode::kUnsupported) return combined;
  std::vector<kernel::AABB> boxes;
  for (const kernel::Region2& r : shapes) boxes.push_back(kernel::Bounds(r));
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (boxes[i].min.x <= boxes[j].max.x && boxes[j].min.x <= boxes[i].max.x &&
          boxes[i].min.y <= boxes[j].max.y && boxes[j].min.y <= boxes[i].max.y)
        return combined;
  kernel::Region2 all;
  for (kernel::Region2& r : shapes)
    for (kernel::Outline2& o : r.outlines) all.outlines.push_back(std::move(o));
  return all;
}

}  // namespace

InstancePtr ImportShapeInstance(ModuleCall& call, std::string dumpArgs, const ImportShape& shape,
                                const FileLoc& fileArg) {
  auto fail = [&](Error e) {
    if (!e.loc()) e = std::move(e).At(fileArg);
    return MakeFailing(call, "import", std::move(dumpArgs), std::move(e));
  };
  if (LowerExtension(shape.path) == ".dxf") {
    DxfReadOptions o;
    o.layer = shape.layer;
    o.origin = shape.origin;
    o.scale = shape.scale;
    o.fragments = shape.fragments;
    auto dxf = ReadDxf(shape.path, o);
    if (!dxf.ok()) return fail(std::move(dxf).error());
    for (const Error& w : dxf.value().warnings) Warn(call, w.message());
    csg::ShapeLeaf leaf{std::make_shared<const kernel::Region2>(std::move(dxf.value().region)),
                        "import"};
    return MakeInstance(call, "import", std::move(dumpArgs), csg::NodeKind(std::move(leaf)));
  }
  SvgReadOptions o;
  o.dpi = shape.dpi;
  o.center = shape.center;
  auto svg = ReadSvg(shape.path, o);
  if (!svg.ok()) return fail(std::move(svg).error());
  for (const Error& w : svg.value().warnings) Warn(call, w.message());
  auto merged = MergeShapes(std::move(svg.value().shapes));
  if (!merged.ok()) return fail(std::move(merged).error());
  csg::ShapeLeaf leaf{std::make_shared<const kernel::Region2>(std::move(merged).value()), "import"};
  return MakeInstance(call, "import", std::move(dumpArgs), csg::NodeKind(std::move(leaf)));
}

}  // namespace coons::io::scad
