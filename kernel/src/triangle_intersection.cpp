// Exact triangle-triangle and segment-triangle tests. Two closed convex polygons that meet
// have a point of their intersection on an edge of one of them (the intersection is convex;
// its extreme points lie on the polygons' boundaries), so the triangle tests reduce to
// closed segment-triangle tests after the plane-side rejections, which decide nearly every
// pair; coplanar pairs are decided in a projection by separating axes.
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

// Whether the line through a and b (projected along axis) leaves every point of `others`
// strictly on the side of sign -inside. With inside = 0: strictly on one side, either one.
bool Separates(const Vec3& a, const Vec3& b, int inside, const Vec3* const* others, int n,
               int axis) {
  int side = -inside;
  for (int k = 0; k < n; ++k) {
    const int o = Value(OrientProjected(a, b, *others[k], axis));
    if (o == 0 || (side != 0 && o != side)) return false;
    side = o;
  }
  return true;
}

// Closed convex polygons of one plane are disjoint exactly when the line through an edge of
// one of them leaves the other strictly outside (separating axes). For the segment pq (an
// edge whose line has no inside; p == q allowed) and the triangle abc, projected along the
// triangle's axis.
bool CoplanarSegmentTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                             const Vec3& c) {
  const int axis = ProjectionAxis(a, b, c);
  const int s = Value(OrientProjected(a, b, c, axis));
  const Vec3* segment[2] = {&p, &q};
  const Vec3* triangle[3] = {&a, &b, &c};
  if (!(p == q) && Separates(p, q, 0, triangle, 3, axis)) return false;
  return !Separates(a, b, s, segment, 2, axis) && !Separates(b, c, s, segment, 2, axis) &&
         !Separates(c, a, s, segment, 2, axis);
}

// The same for two triangles of one plane.
bool CoplanarTriangles(const Vec3* const (&t)[3], const Vec3* const (&u)[3]) {
  const int axis = ProjectionAxis(*t[0], *t[1], *t[2]);
  const int st = Value(OrientProjected(*t[0], *t[1], *t[2], axis));
  const int su = Value(OrientProjected(*u[0], *u[1], *u[2], axis));
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (Separates(*t[i], *t[j], st, u, 3, axis) || Separates(*u[i], *u[j], su, t, 3, axis))
      return false;
  }
  return true;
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
  if (ofPqr[0] == Sign::kZero && ofPqr[1] == Sign::kZero && ofPqr[2] == Sign::kZero)
    return CoplanarTriangles(t, u);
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
