#pragma once
// Sweeps: a profile curve moved along a path with rotation-minimizing frames, and a curve
// extruded along a line while it turns about it (twisted extrusion). Neither is a NURBS in
// general (a point of a twisted extrusion runs on a helix), so both are approximated: copies of
// the profile at `sections` samples of the motion are lofted (cubic interpolation across them,
// loft.h), which is exact along u (the profile) and O(h^4) across. The error is measured and
// returned: at every midpoint between consecutive sections, at 16 points along the profile,
// the distance from the surface to the exact swept position.
//
// Measured (tests/surfaces/sweep_test.cpp): a circle of radius 0.25 swept along a helix of
// radius 2, pitch 1, two turns, 32 sections: maxError 1.5e-3; 64 sections: 6.7e-5 (the error
// falls faster than h^4 here). A unit segment twisted by pi over height 1 with 16 sections:
// maxError 9.9e-5. Choose `sections` for the tolerance you need and check maxError.

#include "coons/curves/bspline_curve.h"
#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces {

/// An approximating surface and its measured error (see the file comment).
struct ApproximateSurface {
  BSplineSurface surface;
  double maxError = 0.0;
};

/// Options of Sweep.
struct SweepOptions {
  /// Profile copies along the path (>= 2; cubic across when >= 4).
  int sections = 32;
  /// Normal of the first frame; projected perpendicular to the path's first tangent; zero picks
  /// any perpendicular.
  Vec3 initialNormal{0.0};
};

/// The profile swept along the path: profile point (x, y, z) in its local frame goes to
/// path(t) + x N(t) + y B(t) + z T(t), with (T, N, B) the rotation-minimizing frames
/// (curves::RotationMinimizingFrames, double reflection) at the section parameters, so a
/// planar profile in z = 0 stays perpendicular to the path. u runs along the profile (on
/// [0, 1]), v along the path (its domain). Errors: sections < 2 or > kMaxLoftSections (2048), and
/// those of RotationMinimizingFrames (a zero tangent, a normal parallel to the tangent) and Loft.
Result<ApproximateSurface> Sweep(const curves::BSplineCurve& profile,
                                 const curves::BSplineCurve& path,
                                 const SweepOptions& options = {});

/// The curve extruded by `direction` while it turns by `twist` radians about the line through
/// `axisPoint` along `direction`: S(u, v) = Rot(v twist) (c(u) - axisPoint) + axisPoint +
/// v direction, v in [0, 1]. twist = 0 gives the exact Extrude. Errors: a zero or non-finite
/// direction, non-finite twist, sections < 2 or > kMaxLoftSections (2048).
Result<ApproximateSurface> TwistedExtrude(const curves::BSplineCurve& c, const Vec3& axisPoint,
                                          const Vec3& direction, double twist, int sections = 16);

}  // namespace coons::surfaces
