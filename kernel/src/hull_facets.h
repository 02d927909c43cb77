#pragma once
// The last step of ConvexHull3 (private to the kernel): coplanar hull triangles merged into
// facets, facet corners kept, vertices inside facets or on edges dropped.

#include <span>
#include <vector>

#include "coons/kernel/mesh.h"

namespace coons::kernel::internal {

/// `triangles` form a closed, outward, weakly convex triangulation of the convex hull of
/// `points` (adjacency[t][e] is the triangle across edge e, v[e] -> v[e + 1]). Returns the
/// hull with every facet (maximal set of exactly coplanar, edge-connected triangles)
/// re-triangulated as a fan over its corners, so that every vertex is a corner of the
/// polytope; the vertices are compacted and keep their input coordinates.
Mesh MergeHullFacets(std::span<const Vec3> points, const std::vector<Triangle>& triangles,
                     const std::vector<Triangle>& adjacency);

}  // namespace coons::kernel::internal
