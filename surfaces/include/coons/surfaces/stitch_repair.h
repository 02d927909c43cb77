#pragma once
// Stitch repair: the smallest move of the control points beside a network's shared edges that
// makes every shared edge exactly C0, G1 or C1.
//
// The conditions are the seed's, written on control points (non-rational patches with clamped
// knots, e.g. bicubic Bezier; the edge's control row A0 on one side and B0 on the other, the
// next rows inward A1 and B1, and c the boundary-derivative factor degree * domain / first knot
// step, 3 for a Bezier patch on [0, 1]):
//   C0: A0_j = B0_j (the shared boundary row);
//   C1: c_a (A1_j - A0_j) = -c_b (B1_j - B0_j) (the cross-boundary control points are
//       collinear with the boundary point between them, at ratio 1: d_a = -d_b);
//   G1: c_a (A1_j - A0_j) = -k c_b (B1_j - B0_j) with one ratio k > 0 per edge (collinear with
//       a constant ratio: C1 after a linear reparametrization, hence G1). The seed's weaker
//       form, collinear with a ratio per control row, is not G1 between the rows, so it is not
//       used. Edges that continue each other through a vertex of four patches (a seam line)
//       share one k, the total-least-squares ratio of all their rows in the input: two
//       ratios chosen independently there could only be met together by collapsing the
//       corner.
// Collapsed edges stay collapsed (their row is constrained to one point). The rows are the same
// for every coordinate, so the constraints are C x = 0 per coordinate, and the repair is the
// orthogonal projection of the input onto them: x = x0 - C^T (C C^T)^+ C x0, which minimizes the
// sum of squared point moves over the whole network at once. Corners where several edges
// constrain the same points (a corner shared by four patches, the first and last points of an
// inner row, which lie on the neighbouring edges' boundaries) are therefore solved jointly, not
// edge by edge; when the conditions of several edges can only be met together by collapsing
// rows at a vertex (G1 or C1 where three or five patches meet, e.g. a cube's corner), that is
// what the projection does, and the moves say so. (C C^T) y = C x0 is solved by conjugate
// gradients; `residual` reports how well the result meets the conditions. Points that C0 or a
// collapsed edge makes one are then set to their mean, bit for bit, so that the result's shared
// rows match exactly.

#include <vector>

#include "coons/kernel/result.h"
#include "coons/surfaces/continuity_report.h"
#include "coons/surfaces/patch_network.h"

namespace coons::surfaces {

struct StitchOptions {
  /// kC0, kG1 or kC1 (kNone is refused).
  Continuity target = Continuity::kG1;
  /// Conjugate-gradient iterations at most, in [1, 1000000]; the solve stops earlier when the
  /// residual is below 1e-15 of the network size.
  int maxIterations = 10000;
};

/// One control point that moved.
struct PointMove {
  int patch = 0;
  int index = 0;  ///< into ControlPoints(): i * numV + j
  Vec3 from{0.0}, to{0.0};
  double distance = 0.0;
};

struct StitchResult {
  /// The repaired patches, in the network's order (same degrees and knots).
  std::vector<BSplineSurface> patches;
  /// Every point that moved by more than 0, by patch then index.
  std::vector<PointMove> moves;
  double maxMove = 0.0;
  double sumSquaredMoves = 0.0;  ///< what the repair minimized
  /// The largest violation of a condition after the repair, each condition scaled to unit
  /// coefficient norm (a distance); about 1e-16 of the network size when it converged.
  double residual = 0.0;
  int iterations = 0;
  /// The ratio k each shared edge was given (SharedEdges() order): its seam line's for G1, 1
  /// for C1, 0 for C0.
  std::vector<double> ratios;
};

/// Repairs every shared edge of `network`. Errors: kInvalidArgument for bad options;
/// kUnsupported for a rational patch or unclamped knots on a shared edge's cross direction
/// ("patch 3 edge u1: rational patches are not repaired").
Result<StitchResult> Stitch(const PatchNetwork& network, const StitchOptions& options = {});

}  // namespace coons::surfaces
