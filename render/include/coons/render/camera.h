#pragma once
// The renderer's camera: perspective or orthographic, look-at, with near and far planes.

#include <vector>

#include "coons/kernel/aabb.h"
#include "coons/kernel/math.h"
#include "coons/kernel/result.h"

namespace coons::render {

enum class Projection { kPerspective, kOrthographic };

/// A look-at camera. Depth is stored reversed: the near plane maps to depth 1 and the far
/// plane to 0 (better float precision far away), and the depth test keeps the greater value.
struct Camera {
  Projection projection = Projection::kPerspective;
  kernel::Vec3 eye{0.0, -10.0, 0.0};
  kernel::Vec3 center{0.0, 0.0, 0.0};
  kernel::Vec3 up{0.0, 0.0, 1.0};
  /// Perspective only: vertical field of view in degrees, in (0, 180).
  double fovYDegrees = 45.0;
  /// Orthographic only: height of the view volume in world units (> 0).
  double orthoHeight = 10.0;
  /// Distances from the eye along the view direction, 0 < nearPlane < farPlane (for
  /// orthographic, nearPlane may be <= 0 but must stay below farPlane).
  double nearPlane = 0.1;
  double farPlane = 1000.0;
};

/// Checks a camera: finite values, eye != center, up not parallel to the view direction,
/// fov in (0, 180), near < far (and near > 0 in perspective), orthoHeight > 0.
/// Errors: kInvalidArgument naming the field and its value.
Status ValidateCamera(const Camera& camera);

/// World-to-eye matrix (right-handed, the camera looks down -Z).
kernel::Mat4 ViewMatrix(const Camera& camera);

/// Eye-to-clip matrix for an image of `aspect` = width / height. Clip space has
/// -w <= x, y <= w and 0 <= z <= w, with z/w = 1 on the near plane and 0 on the far plane.
kernel::Mat4 ProjectionMatrix(const Camera& camera, double aspect);

/// Returns `base` moved along its view direction (center - eye), keeping up, fov and
/// projection, so that the whole of `box` fits in an image of `aspect` with `margin`
/// (fraction of the view kept free on each side, in [0, 0.45]); the center becomes the box
/// center, near and far bracket the box. An empty box gives `base` unchanged.
Camera FrameBox(const kernel::AABB& box, const Camera& base, double aspect, double margin = 0.05);

/// As FrameBox, but fits the points themselves (tighter than their box when they do not
/// fill its corners). The center becomes the box center of the points. No points: `base`.
Camera FramePoints(const std::vector<kernel::Vec3>& points, const Camera& base, double aspect,
                   double margin = 0.05);

/// The camera of OpenSCAD's viewport variables: `$vpr` rotation in degrees (about X, then Y,
/// then Z), `$vpt` the point looked at, `$vpd` the eye distance, `$vpf` the field of view
/// in degrees. With $vpr = [0,0,0] the camera looks down -Z with +Y up.
Camera FromOpenScadViewport(const kernel::Vec3& vpr, const kernel::Vec3& vpt, double vpd,
                            double vpf = 22.5);

}  // namespace coons::render
