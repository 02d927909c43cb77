#pragma once
// Repairs of the zero-area caps and flat tips that rounding an exact boolean result to doubles
// leaves (csg::Evaluate runs them after each rounding); they keep the surface in place.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coons/kernel/error.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"
#include "evaluation_progress.h"

namespace coons::csg {

/// Removes "cap" triangles: triangles with three distinct vertices of which one lies on the
/// segment between the other two (zero area), as rounding leaves them. Each cap is removed by
/// flipping its longest edge with the neighbouring triangle across it, which replaces the
/// pair by two triangles with the same outline. A flip is made only when the new edge does
/// not exist yet and both new triangles have positive area in the neighbour's orientation.
/// Area is measured with `areaTolerance` as in MeshCheckOptions. Preconditions: the mesh is
/// edge-manifold and consistently oriented. Returns the number of flips made.
std::size_t FlipCapTriangles(kernel::Mesh& mesh, double areaTolerance = 1e-14);

/// Removes flat tips that no edge flip can mend. A zero-area cap (a, b, c), with c on its
/// long edge a-b, whose neighbour across a-b is (b, a, d) with c and d already joined by an
/// edge, takes no flip (it would double that edge). Where a (or b) is then a vertex of exactly
/// three triangles, the cap, its neighbour and the triangle on c-d, and lies in the plane of
/// its link (within areaTolerance times the squared diagonal, times the diagonal, of volume),
/// the three triangles become the one triangle its link spans, with the neighbour's source
/// id. No vertex moves; the tip vertex stays in `positions`, unreferenced. Area is measured
/// as in MeshCheckOptions. Preconditions: the mesh is edge-manifold and consistently
/// oriented. Returns the number of tips removed.
std::size_t RemoveFlatCapTips(kernel::Mesh& mesh, double areaTolerance = 1e-14);

/// Flips the zero-area caps FlipCapTriangles refuses because the new edge c-d exists already,
/// and parts the two sheets that then share c-d. A cap (a, b, c) with neighbour (b, a, d)
/// becomes (a, d, c), (d, b, c) (both of positive area, facing as the neighbour did); the new
/// pair and the pair already on c-d are taken as separate sheets through the edge, and every
/// fan of triangles around c (or, if c is one fan, around d) but the first gets its own copy
/// of that vertex, after which a pinch left at the other end is parted the same way. The
/// parts then touch along c-d, with coincident vertices, as touching solids do. Where both
/// ends are one fan (the sheets are joined around both), the cap stays. Area is measured as
/// in MeshCheckOptions. Preconditions: the mesh is edge-manifold and consistently oriented.
/// Returns the number of caps flipped.
std::size_t FlipCapsApart(kernel::Mesh& mesh, double areaTolerance = 1e-14);

/// Rounding an exact boolean result to doubles can make distinct vertices coincide (features
/// thinner than a double's resolution), which leaves zero-area triangles and folded or
/// touching faces. Returns `mesh` with the vertices that became equal merged, the triangles
/// that collapse dropped and the caps above mended, each repair kept only if it leaves fewer
/// defects; each repair made is described in `repairs`, and a result that still has defects
/// adds a kGeometry warning to `warnings`. `moved` (per vertex, when the engine knows) says
/// which vertices rounding may have moved: the first check tests only triangles with such a
/// vertex for intersections. Errors: those of kernel::WeldVertices.
Result<kernel::Mesh> RepairRoundedResult(kernel::Mesh mesh,
                                         const std::optional<std::vector<std::uint8_t>>& moved,
                                         const detail::ProgressRange& progress,
                                         std::vector<std::string>& repairs,
                                         std::vector<Error>& warnings);

}  // namespace coons::csg
