#pragma once
// Sutherland-Hodgman clipping of convex polygons in homogeneous clip space.

#include <array>
#include <vector>

#include "coons/kernel/math.h"

namespace coons::render {

inline constexpr int kMaxClipAttributes = 24;

/// A clip-space vertex with attributes interpolated linearly in clip space at the cuts
/// (which is perspective-correct: clip space is before the divide).
struct ClipVertex {
  kernel::Vec4 position{0.0, 0.0, 0.0, 1.0};
  std::array<double, kMaxClipAttributes> attributes{};
};

/// The six frustum planes of Coons clip space: -w <= x <= w, -w <= y <= w, 0 <= z <= w.
enum class ClipPlane { kLeft, kRight, kBottom, kTop, kFar, kNear };

/// Signed distance-like value of `p` to `plane`; the inside is >= 0.
double PlaneDistance(ClipPlane plane, const kernel::Vec4& p);

/// Bit i set when the point is outside plane i (ClipPlane order).
unsigned OutCode(const kernel::Vec4& p);

/// Clips the convex polygon `polygon` (any winding) against one plane; the first
/// `attributeCount` attributes are interpolated. Each cut is computed from the inside
/// vertex toward the outside one, so an edge shared by two polygons is cut at the same point.
std::vector<ClipVertex> ClipPolygonAgainst(const std::vector<ClipVertex>& polygon, ClipPlane plane,
                                           int attributeCount);

/// Clips against all six planes in order (left, right, bottom, top, far, near). The result
/// is empty when nothing is inside; it keeps the input winding.
/// Precondition: 0 <= attributeCount <= kMaxClipAttributes.
std::vector<ClipVertex> ClipPolygonToFrustum(const std::vector<ClipVertex>& polygon,
                                             int attributeCount);

/// Liang-Barsky clip of the segment a-b to the rectangle [xmin, xmax] x [ymin, ymax].
/// Returns false when nothing remains; otherwise the parameters t0 <= t1 in [0, 1] of the
/// visible part.
bool ClipSegmentLiangBarsky(const kernel::Vec2& a, const kernel::Vec2& b, double xmin, double ymin,
                            double xmax, double ymax, double& t0, double& t1);

}  // namespace coons::render
