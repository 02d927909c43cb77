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

/// linear_extrude(height, center, convexity, twist, slices, scale, segments, v) with OpenSCAD's
/// defaults applied by the caller (the scene reader). The profile is lifted along `direction`
/// (OpenSCAD's `v`; +z by default), `height` long, turning by `twist` degrees clockwise seen
/// from above (as OpenSCAD does) and scaling by `scale` from bottom to top. Layer j of n is
/// the profile rotated by -twist j/n and scaled by 1 - (1 - scale) j/n, at height j/n.
struct LinearExtrudeSpec {
  double height = 100.0;  ///< >= 0; 0, or a direction with z <= 0, gives an empty solid
  bool center = false;    ///< from -height/2 to +height/2 along `direction`
  double twist = 0.0;     ///< degrees over the whole height
  /// Layers, or 0 for OpenSCAD 2021.01's rule (LinearExtrudeSlices), which depends on the
  /// profile and so is resolved when the profile is known.
  std::uint32_t slices = 0;
  /// OpenSCAD's dev `segments` (points added along outline edges). Kept for the dump and the
  /// cache key; not applied (2021.01 has no such parameter): the outline is used as given.
  std::uint32_t segments = 0;
  kernel::Vec2 scale{1.0};                ///< >= 0 on each axis; 0 collapses the top
  kernel::Vec3 direction{0.0, 0.0, 1.0};  ///< unit length
  Fragments fragments;                    ///< $fn/$fa/$fs for the slice rule
  int convexity = 1;                      ///< kept for the dump; no effect on geometry
  bool operator==(const LinearExtrudeSpec&) const = default;
};

/// rotate_extrude(angle, start, convexity, $fn/$fa/$fs): the profile (x >= 0 or x <= 0
/// throughout) turned about the z axis, x mapping to the radius, profile point (x, y) at
/// angle a going to (x cos a, x sin a, y) (so a profile at x <= 0 comes out turned by 180
/// degrees, as OpenSCAD's). Rings at start + j angle / n for OpenSCAD 2021.01's count n
/// (RotateExtrudeFragments).
struct RotateExtrudeSpec {
  double angle = 360.0;  ///< degrees, in [-360, 360]; +-360 closes the solid, 0 is empty
  /// degrees (OpenSCAD's dev `start`). 2021.01 starts a full turn at 180 (the -x axis) and
  /// a partial one at 0: the scene reader sets that when start is not given.
  double start = 0.0;
  Fragments fragments;
  int convexity = 1;
  bool operator==(const RotateExtrudeSpec&) const = default;
};

/// OpenSCAD 2021.01's layer count for `profile`: spec.slices when > 0; else with twist the
/// helix rule (Calc::get_helix_slices / get_conical_helix_slices on the largest vertex radius,
/// at least ceil(|twist| / 120)); without twist but with scale x != y the diagonal rule
/// (get_diagonal_slices); else 1. Saturates at UINT32_MAX.
std::uint32_t LinearExtrudeSlices(const kernel::Region2& profile, const LinearExtrudeSpec& spec);

/// OpenSCAD 2021.01's ring count: max(1, trunc(FragmentCount(max |x|) |angle| / 360)).
std::uint32_t RotateExtrudeFragments(const kernel::Region2& profile, const RotateExtrudeSpec& spec);

/// Checks the parameters. Errors: kInvalidArgument naming the rule and the value, e.g.
/// "linear_extrude height must be >= 0 (got -1)", "rotate_extrude angle must be in
/// [-360, 360] (got 400)"; every number must be finite.
Status Validate(const LinearExtrudeSpec& s);
Status Validate(const RotateExtrudeSpec& s);

/// The closed, outward, 2-manifold solid of the extrusion of `profile` (a sanitized region,
/// see kernel::Region2), with OpenSCAD 2021.01's vertices:
/// - outlines touching at a vertex are first reconnected (JoinTouchingOutlines), so that each
///   wedge of the region there has its own vertex;
/// - caps are triangulated with TriangulateRegion; side quads are split along their shorter
///   diagonal, ties and collapsed tops as OpenSCAD splits them;
/// - a top collapsed by scale 0 is one apex per outline; with one scale axis 0 the top folds
///   onto a segment, whose two sides are split at each other's vertices (T-junctions closed;
///   exact for convex outlines, a non-convex fold overlaps itself);
/// - rotate_extrude profile vertices on the axis (x = 0) are one vertex for every ring (two,
///   one per cone, where a full turn pinches the solid at a profile vertex touching the axis).
/// Vertex counts therefore equal OpenSCAD's distinct positions (OpenSCAD adds near-copies of
/// the last ring for its rotated caps). An empty profile, height 0 and angle 0 give an empty
/// mesh. Triangles beyond `maxTriangles` (counted before anything is built; also above 2^31
/// vertices or triangles) give kLimitExceeded. Errors: those of Validate; kInvalidArgument
/// for a profile that is not sanitized and for a rotate_extrude profile with points on both
/// sides of the axis ("all points for rotate_extrude() must have the same X coordinate sign
/// (range is -1.00 -> 2.00)"); kGeometry when a cap cannot be triangulated (see
/// TriangulateRegion).
Result<kernel::Mesh> LinearExtrudeMesh(const kernel::Region2& profile,
                                       const LinearExtrudeSpec& spec,
                                       std::uint64_t maxTriangles = UINT64_MAX);
Result<kernel::Mesh> RotateExtrudeMesh(const kernel::Region2& profile,
                                       const RotateExtrudeSpec& spec,
                                       std::uint64_t maxTriangles = UINT64_MAX);

}  // namespace coons::tessellate
