// Exact triangle-triangle and segment-triangle tests. Two closed convex polygons that meet
// have a point of their intersection on an edge of one of them (the intersection is convex;
// its extreme points lie on the polygons' boundaries), so both tests reduce to closed
// segment-triangle tests after the plane-side rejections, which decide nearly every pair.
#include "coons/kernel/triangle_intersection.h"

#include <cmath>

#include "coons/kernel/predicates.h"

namespace coons::kernel {
namespace {

int Value(Sign s) { return static_cast<int>(s); }

// An axis whose coordinate plane the plane of the non-degenerate triangle abc projects onto
// one-to-one (its normal's component there is exactly non-zero); the largest floating-point
// component is tried first. -1 for a degenerate triangle.
int ProjectionAxis(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = glm::abs(glm::cross(b - a, c - a));
  const int first = n.x >= n.y ? (n.x >= n.z ? 0 : 2) : (n.y >= n.z ? 1 : 2);
  for (int k = 0; k < 3; ++k) {
    const int axis = (first + k) % 3;
    if (OrientProjected(a, b, c, axis) != Sign::kZero) return axis;
  }
  return -1;
}

// x on the closed segment pq, given that the three are collinear in the projection.
bool OnSegment(const Vec3& p, const Vec3& q, const Vec3& x, int axis) {
  for (int k = 1; k <= 2; ++k) {
    const int i = (axis + k) % 3;
    if (x[i] < std::min(p[i], q[i]) || x[i] > std::max(p[i], q[i])) return false;
  }
  return true;
}

// Closed segments pq and rs of one plane, projected along axis, meet.
bool SegmentsMeet(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s, int axis) {
  const int o1 = Value(OrientProjected(p, q, r, axis)), o2 = Value(OrientProjected(p, q, s, axis));
  const int o3 = Value(OrientProjected(r, s, p, axis)), o4 = Value(OrientProjected(r, s, q, axis));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && OnSegment(p, q, r, axis)) || (o2 == 0 && OnSegment(p, q, s, axis)) ||
         (o3 == 0 && OnSegment(r, s, p, axis)) || (o4 == 0 && OnSegment(r, s, q, axis));
}

// x in the closed triangle abc of its plane, projected along axis.
bool InTriangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c, int axis) {
  const int s = Value(OrientProjected(a, b, c, axis));
  return Value(OrientProjected(a, b, x, axis)) * s >= 0 &&
         Value(OrientProjected(b, c, x, axis)) * s >= 0 &&
         Value(OrientProjected(c, a, x, axis)) * s >= 0;
}

bool CoplanarSegmentTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                             const Vec3& c) {
  const int axis = ProjectionAxis(a, b, c);
  return InTriangle(p, a, b, c, axis) || InTriangle(q, a, b, c, axis) ||
         SegmentsMeet(p, q, a, b, axis) || SegmentsMeet(p, q, b, c, axis) ||
         SegmentsMeet(p, q, c, a, axis);
}

// SegmentIntersectsTriangle with the sides of p and q of the plane abc given.
bool SegmentTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c,
                     Sign sp, Sign sq) {
  if (sp == sq) return sp == Sign::kZero && CoplanarSegmentTriangle(p, q, a, b, c);
  if (Value(sp) * Value(sq) > 0) return false;
  // The line pq crosses the plane within the segment; it meets the closed triangle exactly
  // when it passes no edge on the outside: the three edge orientations never disagree.
  const int s1 = Value(Orient3d(p, q, a, b));
  const int s2 = Value(Orient3d(p, q, b, c));
  const int s3 = Value(Orient3d(p, q, c, a));
  const bool positive = s1 > 0 || s2 > 0 || s3 > 0, negative = s1 < 0 || s2 < 0 || s3 < 0;
  return !(positive && negative);
}

bool AllSameNonZero(const Sign (&s)[3]) {
  return s[0] != Sign::kZero && s[0] == s[1] && s[1] == s[2];
}

}  // namespace

bool SegmentIntersectsTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                               const Vec3& c) {
  return SegmentTriangle(p, q, a, b, c, Orient3d(a, b, c, p), Orient3d(a, b, c, q));
}

bool TrianglesIntersect(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p, const Vec3& q,
                        const Vec3& r) {
  const PlaneSide abcSide(a, b, c);
  const Sign ofPqr[3] = {abcSide(p), abcSide(q), abcSide(r)};
  if (AllSameNonZero(ofPqr)) return false;
  const PlaneSide pqrSide(p, q, r);
  const Sign ofAbc[3] = {pqrSide(a), pqrSide(b), pqrSide(c)};
  if (AllSameNonZero(ofAbc)) return false;
  const Vec3* t[3] = {&a, &b, &c};
  const Vec3* u[3] = {&p, &q, &r};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (SegmentTriangle(*t[i], *t[j], p, q, r, ofAbc[i], ofAbc[j])) return true;
    if (SegmentTriangle(*u[i], *u[j], a, b, c, ofPqr[i], ofPqr[j])) return true;
  }
  return false;
}

bool TrianglesMeetBeyondEdge(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // Folded means c and d on the same side of ab in the common plane, and then in every
  // projection that keeps abc non-degenerate. So a projection in which they lie on opposite
  // sides (or d on ab) answers no without the coplanarity test, which is exact and costly
  // precisely for the coplanar neighbours that tessellations produce.
  const int axis = ProjectionAxis(a, b, c);
  const Sign sc = OrientProjected(a, b, c, axis);
  if (OrientProjected(a, b, d, axis) != sc) return false;
  return Orient3d(a, b, c, d) == Sign::kZero;
}

bool TrianglesMeetBeyondVertex(const Vec3& v, const Vec3& a, const Vec3& b, const Vec3& p,
                               const Vec3& q) {
  // The intersection is convex and contains v, so any further point leads to a vertex of it
  // on one of the far edges ab, pq. If a far edge lies strictly on one side of the other
  // triangle's plane, the triangles meet in v alone. The filters decide that for most
  // pairs; exact evaluation (costly where points are coplanar) only for what they leave.
  const PlaneSide sideOfU(v, p, q);
  Sign s[4];
  bool known[4] = {sideOfU.TryFast(a, s[0]), sideOfU.TryFast(b, s[1]), false, false};
  auto apart = [&](int i) {
    return known[i] && known[i + 1] && s[i] != Sign::kZero && s[i] == s[i + 1];
  };
  if (apart(0)) return false;
  const PlaneSide sideOfT(v, a, b);
  known[2] = sideOfT.TryFast(p, s[2]);
  known[3] = sideOfT.TryFast(q, s[3]);
  if (apart(2)) return false;
  const PlaneSide* plane[4] = {&sideOfU, &sideOfU, &sideOfT, &sideOfT};
  const Vec3* point[4] = {&a, &b, &p, &q};
  for (int i = 0; i < 4; ++i)
    if (!known[i]) {
      s[i] = (*plane[i])(*point[i]);
      known[i] = true;
    }
  if (apart(0) || apart(2)) return false;
  return SegmentTriangle(a, b, v, p, q, s[0], s[1]) || SegmentTriangle(p, q, v, a, b, s[2], s[3]);
}

}  // namespace coons::kernel
