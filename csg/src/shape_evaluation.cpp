#include "shape_evaluation.h"

#include <algorithm>

#include "coons/csg/region_booleans.h"
#include "coons/kernel/convex_hull.h"
#include "coons/kernel/overloaded.h"
#include "node_path.h"
#include "projection.h"
#include "region_minkowski.h"

namespace coons::csg::detail {
namespace {

// The regions of the 2D children under `xf`, 3D children left out with a warning.
Result<std::vector<kernel::Region2>> ChildRegions(const Node& node, const kernel::Transform& xf,
                                                  ShapeContext& ctx) {
  std::vector<kernel::Region2> out;
  const auto& children = node.children();
  for (std::size_t i = 0; i < children.size(); ++i) {
    const NodePtr& c = children[i];
    if (!c) continue;
    const Dimension d = ctx.DimensionOfNode(c);
    if (d == Dimension::kNone) continue;
    if (d == Dimension::k3) {
      if (ctx.warnings) ctx.warnings->push_back(MixedDimensions(*c, d, node));
      continue;
    }
    Result<kernel::Region2> r = EvaluateShape(c, xf, ctx);
    if (!r.ok()) return std::move(r).error().At(c->loc()).WithParent(ChildLabel(i, *c));
    out.push_back(std::move(r).value());
  }
  return out;
}

Result<kernel::Region2> UnionOf(std::vector<kernel::Region2> regions) {
  if (regions.empty()) return kernel::Region2{};
  if (regions.size() == 1 && regions[0].sanitized) return std::move(regions[0]);
  return Combine(BooleanOp::kUnion, regions);
}

// projection() of the 3D children, each projected alone and the regions united, as OpenSCAD
// projects them: the shadow (or section) of a union is the union of the shadows (sections),
// and no 3D union is needed. 2D children are left out, as OpenSCAD leaves them.
Result<kernel::Region2> ProjectChildren(const Node& node, bool cut, ShapeContext& ctx) {
  if (!ctx.solidOfChild) return MakeError(ErrorCode::kInternal, "projection needs a 3D evaluation");
  std::vector<kernel::Region2> regions;
  const auto& children = node.children();
  for (std::size_t i = 0; i < children.size(); ++i) {
    const NodePtr& c = children[i];
    if (!c || ctx.DimensionOfNode(c) != Dimension::k3) continue;
    Result<kernel::Mesh> solid = ctx.solidOfChild(node, i);
    if (!solid.ok()) return std::move(solid).error();
    Result<kernel::Region2> r = Project(solid.value(), cut);
    if (!r.ok()) return std::move(r).error().At(c->loc()).WithParent(ChildLabel(i, *c));
    if (!r->Empty()) regions.push_back(std::move(r).value());
  }
  return UnionOf(std::move(regions));
}

}  // namespace

Result<kernel::Region2> EvaluateShapes(const std::vector<NodePtr>& children, ShapeContext& ctx) {
  BooleanNode group{BooleanOp::kUnion, children};
  const Node node(std::move(group), FileLoc{});
  COONS_ASSIGN_OR_RETURN(std::vector<kernel::Region2> regions,
                         ChildRegions(node, kernel::Transform(), ctx));
  return UnionOf(std::move(regions));
}

Result<kernel::Region2> EvaluateShape(const NodePtr& node, const kernel::Transform& xf,
                                      ShapeContext& ctx) {
  return std::visit(
      Overloaded{
          [&](const ShapeLeaf& l) -> Result<kernel::Region2> {
            if (!l.region) return kernel::Region2{};
            kernel::Region2 r = kernel::Transformed(*l.region, xf);
            if (r.sanitized) return r;
            return Sanitize(r, FillRule::kEvenOdd);
          },
          [&](const TransformNode& t) -> Result<kernel::Region2> {
            COONS_ASSIGN_OR_RETURN(auto regions, ChildRegions(*node, xf * t.transform, ctx));
            return UnionOf(std::move(regions));
          },
          [&](const ColorNode&) -> Result<kernel::Region2> {
            COONS_ASSIGN_OR_RETURN(auto regions, ChildRegions(*node, xf, ctx));
            return UnionOf(std::move(regions));
          },
          [&](const BooleanNode& b) -> Result<kernel::Region2> {
            COONS_ASSIGN_OR_RETURN(auto regions, ChildRegions(*node, xf, ctx));
            if (regions.size() <= 1) return UnionOf(std::move(regions));
            return Combine(b.op, regions);
          },
          [&](const OffsetNode& o) -> Result<kernel::Region2> {
            COONS_ASSIGN_OR_RETURN(kernel::Region2 r, EvaluateShapes(o.children, ctx));
            COONS_ASSIGN_OR_RETURN(r, Offset(r, o.amount, o.join, o.fragments));
            return kernel::Transformed(r, xf);
          },
          [&](const HullNode&) -> Result<kernel::Region2> {
            COONS_ASSIGN_OR_RETURN(auto regions, ChildRegions(*node, xf, ctx));
            std::vector<kernel::Vec2> points;
            for (const kernel::Region2& r : regions)
              for (const kernel::Outline2& o : r.outlines)
                points.insert(points.end(), o.begin(), o.end());
            kernel::Region2 out;
            out.sanitized = true;
            kernel::Outline2 hull = kernel::ConvexHull2(points);
            if (!hull.empty()) out.outlines.push_back(std::move(hull));
            return out;
          },
          [&](const MinkowskiNode&) -> Result<kernel::Region2> {
            // In the node's own frame, then placed: a translation must move the sum once,
            // not once per operand.
            COONS_ASSIGN_OR_RETURN(auto regions, ChildRegions(*node, kernel::Transform(), ctx));
            COONS_ASSIGN_OR_RETURN(kernel::Region2 r, MinkowskiOfRegions(regions));
            return kernel::Transformed(r, xf);
          },
          [&](const ProjectionNode& p) -> Result<kernel::Region2> {
            COONS_ASSIGN_OR_RETURN(kernel::Region2 r, ProjectChildren(*node, p.cut, ctx));
            return kernel::Transformed(r, xf);
          },
          [&](const ResizeNode& rs) -> Result<kernel::Region2> {
            COONS_ASSIGN_OR_RETURN(kernel::Region2 r, EvaluateShapes(rs.children, ctx));
            const kernel::Vec3 s = ResizeScale(kernel::Bounds(r), rs, 2, ctx.warnings, node->loc());
            r = kernel::Transformed(r, kernel::Transform::Scale(s));
            return kernel::Transformed(r, xf);
          },
          [&](const auto&) -> Result<kernel::Region2> {
            return MakeError(ErrorCode::kInternal, "a 3D " + node->Name() + " in a 2D evaluation");
          }},
      node->kind());
}

Error MixedDimensions(const Node& child, Dimension childDimension, const Node& parent) {
  const bool is3d = childDimension == Dimension::k3;
  return MakeError(ErrorCode::kGeometry,
                   std::string("Mixing 2D and 3D objects is not supported: the ") +
                       (is3d ? "3D " : "2D ") + child.Name() + " in " + (is3d ? "2D " : "3D ") +
                       parent.Name() + " is left out")
      .At(child.loc());
}

kernel::Vec3 ResizeScale(const kernel::AABB& box, const ResizeNode& resize, int dims,
                         std::vector<Error>* warnings, const FileLoc& loc) {
  // OpenSCAD 2021.01's PolySet::resize and Polygon2d::resize: a positive size sets its axis'
  // scale; the auto axes (size not positive) take the scale of the axis with the largest
  // requested size (the first of equal ones), 1 when that size is not positive. Its
  // CGAL_Nef_polyhedron::resize agrees on positive sizes (it mirrors for negative ones). A
  // flat axis keeps scale 1 with OpenSCAD's warning (OpenSCAD would divide by zero).
  kernel::Vec3 scale(1.0);
  const kernel::Vec3 size = box.Size();
  int maxdim = 0;
  for (int i = 1; i < dims; ++i)
    if (resize.size[i] > resize.size[maxdim]) maxdim = i;
  for (int i = 0; i < dims; ++i) {
    if (!(resize.size[i] > 0.0)) continue;
    if (size[i] == 0.0) {
      if (warnings)
        warnings->push_back(MakeError(ErrorCode::kGeometry,
                                      "Resize in direction " + std::to_string(i) +
                                          " has zero thickness. Change in scale is unsupported")
                                .At(loc));
      continue;
    }
    scale[i] = resize.size[i] / size[i];
  }
  const double autoScale = scale[maxdim];
  for (int i = 0; i < dims; ++i)
    if (resize.autoSize[i] && !(resize.size[i] > 0.0)) scale[i] = autoScale;
  return scale;
}

}  // namespace coons::csg::detail
