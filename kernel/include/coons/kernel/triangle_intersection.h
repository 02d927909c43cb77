#pragma once
// Exact intersection tests between closed triangles and segments in 3D, built on the exact
// predicates of predicates.h: the answers hold for all finite double coordinates, including
// touching (at a point, along an edge), coplanar and collinear configurations.

#include "coons/kernel/math.h"

namespace coons::kernel {

/// True if the closed triangles abc and pqr have at least one point in common (touching at a
/// vertex or along an edge counts). Precondition: neither triangle is degenerate
/// (Collinear(a, b, c) and Collinear(p, q, r) are false).
bool TrianglesIntersect(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p, const Vec3& q,
                        const Vec3& r);

/// True if the closed segment pq (possibly a single point, p == q) and the closed triangle abc
/// have at least one point in common. Precondition: abc is not degenerate.
bool SegmentIntersectsTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                               const Vec3& c);

/// For triangles abc and abd sharing the edge ab: true if they have a point in common off
/// that edge, which happens exactly when they are coplanar and folded onto each other (c and
/// d strictly on the same side of ab). Precondition: neither triangle is degenerate.
bool TrianglesMeetBeyondEdge(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// For triangles vab and vpq sharing the vertex v only: true if they have a point in common
/// other than v. Precondition: neither triangle is degenerate.
bool TrianglesMeetBeyondVertex(const Vec3& v, const Vec3& a, const Vec3& b, const Vec3& p,
                               const Vec3& q);

}  // namespace coons::kernel
