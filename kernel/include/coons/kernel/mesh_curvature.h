#pragma once
// Discrete mean curvature of a triangle mesh (the cotangent Laplace-Beltrami operator).

#include <vector>

#include "coons/kernel/mesh.h"

namespace coons::kernel {

/// Signed mean curvature H at every vertex: H = -(1/2) K(x_i) . n_i, where K is the
/// mean-curvature normal (1 / (2 A_i)) sum_j (cot a_ij + cot b_ij) (x_j - x_i) of Meyer et al.
/// ("Discrete differential-geometry operators for triangulated 2-manifolds", 2003), A_i the
/// barycentric area (a third of the incident triangles' areas) and n_i the area-weighted vertex
/// normal. Convex regions of an outward-oriented mesh are positive: a sphere of radius r gives
/// H -> 1/r, a plane 0, a cylinder of radius r 1/(2r).
/// Vertices on a boundary edge, isolated vertices and vertices whose triangles are all
/// degenerate get 0 (the one-ring is incomplete, so the estimate is not meaningful there).
/// Precondition: mesh.IndicesValid(). O(V + T).
std::vector<double> MeanCurvature(const Mesh& mesh);

}  // namespace coons::kernel
