#pragma once
// Differential geometry and metric queries on B-spline/NURBS surfaces: principal curvatures and
// directions from the first and second fundamental forms, closest point (point inversion) and a
// tight bounding box.

#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces {

/// Curvature of a surface at a point. Curvatures are signed with respect to `normal`
/// (Su x Sv normalized): positive where the surface bends towards the normal (a sphere with an
/// outward normal has k1 = k2 = -1/r).
struct SurfaceCurvature {
  Vec3 point{0.0};
  Vec3 normal{0.0};
  double k1 = 0.0, k2 = 0.0;  ///< principal curvatures, k1 >= k2
  Vec3 dir1{0.0}, dir2{0.0};  ///< unit principal directions (tangent), dir1 for k1
  double gaussian = 0.0;      ///< k1 k2 = (LN - M^2) / (EG - F^2)
  double mean = 0.0;          ///< (k1 + k2) / 2 = (EN - 2FM + GL) / (2 (EG - F^2))
};

/// Curvatures at (u, v). At an umbilic (k1 = k2 to 1e-12 relative) every tangent direction is
/// principal: dir1 = Su normalized, dir2 = normal x dir1. Errors as Point; kGeometry where the
/// surface is singular (Su x Sv = 0).
Result<SurfaceCurvature> Curvature(const BSplineSurface& s, double u, double v,
                                   DomainPolicy policy = DomainPolicy::kError);

/// A surface point nearest to a query point.
struct SurfaceClosestPoint {
  double u = 0.0, v = 0.0;
  Vec3 point{0.0};
  double distance = 0.0;
};

/// Options of ClosestPointOn.
struct ClosestPointOptions {
  /// Grid samples per knot span in each direction for the starting points.
  int samplesPerSpan = 6;
  /// Newton runs from this many of the best grid samples.
  int starts = 4;
};

/// Point inversion: the best grid samples start Newton iterations on
/// (S - q).Su = (S - q).Sv = 0, each step clamped into the domain (so a nearest point on the
/// boundary is found too). Local, like every Newton method: a far better minimum between the
/// samples can be missed. Errors: q not finite, samplesPerSpan outside [1, 64], starts < 1.
Result<SurfaceClosestPoint> ClosestPointOn(const BSplineSurface& s, const Vec3& q,
                                           const ClosestPointOptions& options = {});

/// A box that contains the surface and is at most `relativeTolerance` * (control box diagonal)
/// larger than the tightest box on each side: the surface is cut into Bezier patches, and
/// patches whose control boxes stick out of the box of the surface points found so far (patch
/// corners) are subdivided until they do not. Errors: tolerance not > 0 (or not finite).
Result<kernel::AABB> TightBoundingBox(const BSplineSurface& s, double relativeTolerance = 1e-9);

}  // namespace coons::surfaces
