#include "derived_solids.h"

#include "coons/kernel/convex_hull.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/overloaded.h"
#include "coons/tessellate/extrusion.h"

namespace coons::csg::detail {

bool IsDerivedSolid(const Node& node) {
  return std::holds_alternative<LinearExtrudeNode>(node.kind()) ||
         std::holds_alternative<RotateExtrudeNode>(node.kind()) ||
         std::holds_alternative<HullNode>(node.kind()) ||
         std::holds_alternative<MinkowskiNode>(node.kind()) ||
         std::holds_alternative<ResizeNode>(node.kind());
}

namespace {

// Each 3D child as its own closed mesh (hull and minkowski take them one by one).
Result<std::vector<kernel::Mesh>> ChildSolids(const Node& node, DerivedContext& ctx) {
  std::vector<kernel::Mesh> out;
  for (std::size_t i = 0; i < node.children().size(); ++i) {
    const NodePtr& c = node.children()[i];
    if (!c) continue;
    const Dimension d = ctx.shapes.DimensionOfNode(c);
    if (d == Dimension::kNone) continue;
    if (d == Dimension::k2) {
      if (ctx.shapes.warnings) ctx.shapes.warnings->push_back(MixedDimensions(*c, d, node));
      continue;
    }
    COONS_ASSIGN_OR_RETURN(kernel::Mesh m, ctx.shapes.solidOfChild(node, i));
    if (!m.Empty()) out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

Result<kernel::Mesh> DerivedSolidMesh(const NodePtr& node, DerivedContext& ctx) {
  return std::visit(
      Overloaded{
          [&](const LinearExtrudeNode& e) -> Result<kernel::Mesh> {
            COONS_ASSIGN_OR_RETURN(kernel::Region2 r, EvaluateShapes(e.children, ctx.shapes));
            return tessellate::LinearExtrudeMesh(r, e.spec, ctx.maxTriangles);
          },
          [&](const RotateExtrudeNode& e) -> Result<kernel::Mesh> {
            COONS_ASSIGN_OR_RETURN(kernel::Region2 r, EvaluateShapes(e.children, ctx.shapes));
            return tessellate::RotateExtrudeMesh(r, e.spec, ctx.maxTriangles);
          },
          [&](const HullNode&) -> Result<kernel::Mesh> {
            COONS_ASSIGN_OR_RETURN(std::vector<kernel::Mesh> solids, ChildSolids(*node, ctx));
            std::vector<kernel::Vec3> points;
            for (const kernel::Mesh& m : solids)
              points.insert(points.end(), m.positions.begin(), m.positions.end());
            return kernel::ConvexHull3WithoutSlivers(points);
          },
          [&](const MinkowskiNode&) -> Result<kernel::Mesh> {
            COONS_ASSIGN_OR_RETURN(std::vector<kernel::Mesh> solids, ChildSolids(*node, ctx));
            if (solids.empty()) return kernel::Mesh{};
            if (solids.size() == 1) return std::move(solids[0]);
            return MinkowskiSum(solids, ctx.unite);
          },
          [&](const ResizeNode& rs) -> Result<kernel::Mesh> {
            COONS_ASSIGN_OR_RETURN(kernel::Mesh m, ctx.shapes.solidOf(*node));
            const kernel::Vec3 s =
                ResizeScale(kernel::Bounds(m), rs, 3, ctx.shapes.warnings, node->loc());
            return m.Transformed(kernel::Transform::Scale(s));
          },
          [&](const auto&) -> Result<kernel::Mesh> {
            return MakeError(ErrorCode::kInternal, node->Name() + " is not a derived solid");
          }},
      node->kind());
}

}  // namespace coons::csg::detail
