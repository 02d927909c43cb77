#pragma once
// PatchNetwork: a set of surface patches and the topology of their boundaries: which boundary
// edges two patches share, which edges are free (a hole or an open border) and which are
// collapsed to a point (a pole, e.g. the teapot's lid apex).
//
// Patches are B-spline surfaces (Bezier patches enter through BezierSurface::ToBSpline(), which
// keeps the control points). An edge is one of the four boundary rows of the control net; two
// edges are shared when their control rows match point for point, in the same or the reversed
// order, with matching boundary knots and weights. Matching is exact by default.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/result.h"
#include "coons/surfaces/bezier_surface.h"
#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces {

/// A boundary side of a patch, named by the fixed parameter. Each side's own edge parameter
/// t in [0, 1] runs along the free parameter, increasing:
/// kU0: u = u_min, control row P(0, j), t ~ v;   kU1: u = u_max, row P(numU-1, j), t ~ v;
/// kV0: v = v_min, column P(i, 0), t ~ u;         kV1: v = v_max, column P(i, numV-1), t ~ u.
/// (The BPT format's edge names u0, u3, v0, v3 are kU0, kU1, kV0, kV1 of a bicubic patch.)
enum class PatchSide : std::uint8_t { kU0 = 0, kU1 = 1, kV0 = 2, kV1 = 3 };

/// "u0", "u1", "v0", "v1".
const char* ToString(PatchSide side);

/// One boundary edge of one patch.
struct EdgeRef {
  int patch = 0;
  PatchSide side = PatchSide::kU0;
  bool operator==(const EdgeRef&) const = default;
  /// "patch 3 edge u1".
  std::string ToString() const;
};

/// Two patch edges that are the same curve. When `reversed`, b's edge parameter runs opposite to
/// a's: the point at a's t is b's point at 1 - t.
struct SharedEdge {
  EdgeRef a;
  EdgeRef b;
  bool reversed = false;
  /// The two patches traverse the edge in opposite directions around their boundary loops
  /// (P(0,0) -> P(0,m) -> P(n,m) -> P(n,0)), i.e. their Su x Sv normals agree in orientation.
  bool consistentOrientation = true;
  /// The largest distance between corresponding control points (0 for an exact match).
  double controlGap = 0.0;
};

struct NetworkOptions {
  /// Two control points match when their distance is at most this (0: bit-exact). Must be
  /// finite and >= 0.
  double matchTolerance = 0.0;
  /// Free edges whose control rows match within this distance but not within matchTolerance
  /// make Create fail: a network whose boundaries almost meet is reported with the gap rather
  /// than left with silent cracks. Relative to the diagonal of the network's control box; 0
  /// disables the check.
  double nearMissRelative = 1e-6;
};

/// An immutable patch network with its edge topology.
class PatchNetwork {
 public:
  /// Finds shared, free and collapsed edges. Shared edges are reported once, with a.patch <
  /// b.patch (or a.side < b.side on the same patch), sorted by a then b. Errors:
  /// kInvalidArgument for an empty list or bad options; kGeometry when an edge matches more than
  /// one other edge ("patch 2 edge u1 matches patch 5 edge v0 and patch 9 edge u0: the network
  /// is not 2-manifold") or when two free edges almost match ("patch 3 edge u1 and patch 7 edge
  /// v0 almost match: gap 2.5e-05, over the match tolerance 0").
  static Result<PatchNetwork> Create(std::vector<BSplineSurface> patches,
                                     const NetworkOptions& options = {});
  /// Bezier patches, converted with ToBSpline(). Errors as Create.
  static Result<PatchNetwork> FromBezier(std::span<const BezierSurface> patches,
                                         const NetworkOptions& options = {});
  /// A network whose shared edges are given by the caller (no matching). Each listed pair is
  /// checked: both edges must have the same number of control points; the gap is measured into
  /// SharedEdge::controlGap. Edges not listed are collapsed (all control points equal) or free.
  /// Errors: kInvalidArgument for a bad patch index, an edge listed twice, or mismatched counts.
  static Result<PatchNetwork> CreateWithEdges(std::vector<BSplineSurface> patches,
                                              std::vector<SharedEdge> shared);

  const std::vector<BSplineSurface>& Patches() const { return patches_; }
  const std::vector<SharedEdge>& SharedEdges() const { return shared_; }
  /// Edges shared with no other edge and not collapsed, in patch then side order.
  const std::vector<EdgeRef>& FreeEdges() const { return free_; }
  /// Edges whose control points all coincide (within the match tolerance), in patch then side
  /// order.
  const std::vector<EdgeRef>& CollapsedEdges() const { return collapsed_; }
  /// No free edges: the network bounds a region (if it is also consistently oriented).
  bool IsClosed() const { return free_.empty(); }
  /// Every shared edge has consistentOrientation.
  bool IsConsistentlyOriented() const;
  /// Box of all control points.
  kernel::AABB ControlBox() const;
  /// The diagonal of ControlBox(), computed without overflow (finite for any finite points).
  double ControlDiagonal() const;

 private:
  PatchNetwork() = default;
  std::vector<BSplineSurface> patches_;
  std::vector<SharedEdge> shared_;
  std::vector<EdgeRef> free_;
  std::vector<EdgeRef> collapsed_;
};

/// The control points of a boundary edge, in the order of the edge parameter t.
std::vector<kernel::Vec3> EdgeControlPoints(const BSplineSurface& patch, PatchSide side);

/// The (u, v) of a patch at edge parameter t in [0, 1] of `side` (t maps affinely onto the free
/// parameter's domain).
kernel::Vec2 EdgeUV(const BSplineSurface& patch, PatchSide side, double t);

/// The parameter on edge b corresponding to parameter t on edge a of a shared edge.
inline double OtherEdgeParameter(const SharedEdge& edge, double t) {
  return edge.reversed ? 1.0 - t : t;
}

}  // namespace coons::surfaces
