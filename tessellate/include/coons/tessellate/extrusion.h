#pragma once
// linear_extrude and rotate_extrude: solids swept from a planar region, with OpenSCAD's
// vertices for the same parameters.

#include <cstdint>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"
#include "coons/tessellate/fragments.h"

namespace coons::tessellate {

/// linear_extrude(height, center, convexity, twist, slices, scale, segments, v) with every
/// parameter resolved by the caller (the scene reader applies OpenSCAD's defaults and its
/// slice rule from $fn/$fa/$fs). The profile is lifted along `direction` (OpenSCAD's `v`;
/// +z by default), `height` long, turning by `twist` degrees clockwise seen from above (as
/// OpenSCAD does) and scaling by `scale` from bottom to top.
struct LinearExtrudeSpec {
  double height = 100.0;
  bool center = false;
  double twist = 0.0;  ///< degrees over the whole height
  int slices = 1;      ///< layers, >= 1
  int segments = 0;    ///< extra points per outline edge (OpenSCAD's dev `segments`), >= 0
  kernel::Vec2 scale{1.0};
  kernel::Vec3 direction{0.0, 0.0, 1.0};  ///< unit length
  int convexity = 1;                      ///< kept for the dump; no effect on geometry
  bool operator==(const LinearExtrudeSpec&) const = default;
};

/// rotate_extrude(angle, start, convexity, $fn/$fa/$fs): the profile (x >= 0 or x <= 0
/// throughout) turned about the z axis, x mapping to the radius.
struct RotateExtrudeSpec {
  double angle = 360.0;  ///< degrees, in [-360, 360], not 0
  double start = 0.0;    ///< degrees (OpenSCAD's dev `start`); 2021.01 starts at 0 (360: 180)
  Fragments fragments;
  int convexity = 1;
  bool operator==(const RotateExtrudeSpec&) const = default;
};

/// Checks the parameters. Errors: kInvalidArgument naming the rule and the value, e.g.
/// "linear_extrude height must be > 0 (got -1)", "linear_extrude slices must be >= 1 (got 0)".
Status Validate(const LinearExtrudeSpec& s);
Status Validate(const RotateExtrudeSpec& s);

/// The closed, outward solid of the extrusion of `profile` (a sanitized region, see
/// kernel::Region2). An empty profile gives an empty mesh. Triangles beyond `maxTriangles`
/// (counted before anything is built) give kLimitExceeded. Errors: those of Validate;
/// kInvalidArgument for a rotate_extrude profile with points on both sides of the axis
/// ("all points for rotate_extrude() must have the same X coordinate sign (range is -2 -> 3)").
Result<kernel::Mesh> LinearExtrudeMesh(const kernel::Region2& profile,
                                       const LinearExtrudeSpec& spec,
                                       std::uint64_t maxTriangles = UINT64_MAX);
Result<kernel::Mesh> RotateExtrudeMesh(const kernel::Region2& profile,
                                       const RotateExtrudeSpec& spec,
                                       std::uint64_t maxTriangles = UINT64_MAX);

}  // namespace coons::tessellate
