#pragma once
// Measured continuity of a patch network across each of its shared edges.
//
// Every shared edge is sampled densely along its edge parameter t (of SharedEdge::a; b is
// evaluated at OtherEdgeParameter): `samplesPerSpan` equal steps in every knot span of the
// edge (both span ends included), then each maximum is refined by a golden-section search in
// the two steps around the largest sample. At each sample, with derivatives taken in each
// patch's normalized parameters (its domain mapped to [0, 1]):
//   - gap (C0): |S_a - S_b|;
//   - angle (G1): the kink between the tangent half-planes, 180 degrees minus the dihedral
//     angle: the angle between w_a and -w_b, where w is the unit vector in a patch's tangent
//     plane, perpendicular to the edge and pointing into the patch (it equals the angle between
//     the normals of two consistently oriented patches, and a fold back reads as 180, not 0);
//   - cross mismatch (C1): d_a and d_b are the cross-boundary derivatives pointing into each
//     patch (+S_u on u0, -S_u on u1, +S_v on v0, -S_v on v1); C1 across the edge is
//     d_a = -d_b, so the mismatch is |d_a + d_b|, absolute and relative to max(|d_a|, |d_b|);
//     the ratio |d_a| / |d_b| is reported as a range, and the best constant ratio k (least
//     squares over the samples) with the relative residual of d_a = -k d_b (C1 after a linear
//     reparametrization of one side: the seed's "constant ratio");
//   - curvature (G2): the normal curvatures of both sides in the cross direction w, relative
//     difference |k_a - k_b| / max(|k_a|, |k_b|, 1 / network diagonal). With G1, equal normal
//     curvature in one transverse direction is G2 (Pegna and Wolter's linkage theorem).
// Degenerate normals: where S_u x S_v vanishes on the edge (a collapsed neighbouring edge, a
// pole), w is taken from the limit normal n' = e' x d + e x d' (the derivative of e x d along
// the edge, signed to point the way the edge runs into the patch) and counted in
// `limitNormalSamples`; where that vanishes too, and for the curvature at any degenerate normal,
// the sample is skipped (`skippedSamples`) for that quantity. Nothing reported is NaN.

#include <cstdint>
#include <string>
#include <vector>

#include "coons/kernel/result.h"
#include "coons/surfaces/patch_network.h"

namespace coons::surfaces {

/// The highest of C0 < G1 < C1 an edge meets; G2 is reported beside it (it needs G1, not C1).
enum class Continuity : std::uint8_t { kNone = 0, kC0 = 1, kG1 = 2, kC1 = 3 };

/// "none", "C0", "G1", "C1".
const char* ToString(Continuity c);

/// Tolerances of the verdict and the sampling density.
struct ContinuityOptions {
  /// Sample steps per knot span along the edge, in [1, 100000].
  int samplesPerSpan = 64;
  /// C0: the largest gap, relative to the network's control-box diagonal. Finite, >= 0.
  double gapRelative = 1e-9;
  /// G1: the largest kink angle in degrees. Finite, >= 0.
  double angleDegrees = 1e-3;
  /// C1: the largest relative cross mismatch |d_a + d_b| / max(|d_a|, |d_b|); also the bound on
  /// the relative residual of d_a = -k d_b for `scaledC1`. Finite, >= 0.
  double crossRelative = 1e-5;
  /// G2: the largest relative normal-curvature difference. Finite, >= 0.
  double curvatureRelative = 1e-3;
};

/// A maximum over an edge and where it occurs (edge parameter t of SharedEdge::a).
struct EdgeMaximum {
  double value = 0.0;
  double t = 0.0;
};

/// The measurements of one shared edge.
struct EdgeContinuity {
  SharedEdge edge;
  EdgeMaximum gap;
  EdgeMaximum angleDegrees;
  EdgeMaximum crossMismatch;              ///< |d_a + d_b|
  EdgeMaximum crossMismatchRelative;      ///< |d_a + d_b| / max(|d_a|, |d_b|)
  double ratioMin = 0.0, ratioMax = 0.0;  ///< |d_a| / |d_b| over the samples (0 when none)
  double bestRatio = 0.0;                 ///< least-squares k of d_a = -k d_b
  EdgeMaximum scaledMismatchRelative;     ///< |d_a + k d_b| / max(|d_a|, k |d_b|)
  EdgeMaximum curvatureRelative;
  int samples = 0;
  int limitNormalSamples = 0;  ///< samples whose w came from the limit normal
  int skippedSamples = 0;      ///< samples where an angle or curvature was undefined
  Continuity level = Continuity::kNone;
  /// G1 and d_a = -k d_b for one constant k (C1 after a linear reparametrization).
  bool scaledC1 = false;
  bool g2 = false;
  /// "C1", "G1", "C0", "none", with " G2" when g2, and " (C1 with k = 0.5)" for a scaled C1
  /// that is not C1.
  std::string Verdict() const;
};

/// The report of a whole network, edges in PatchNetwork::SharedEdges() order.
struct ContinuityReport {
  std::vector<EdgeContinuity> edges;
  ContinuityOptions options;
  double gapTolerance = 0.0;  ///< the absolute C0 tolerance used
  /// Edges whose highest level is exactly `level`.
  int Count(Continuity level) const;
  int CountG2() const;
  int CountScaledC1() const;
};

/// Measures every shared edge. Errors: kInvalidArgument for options out of range; an
/// evaluation error of a patch (named "patch 3 edge u1: ...").
Result<ContinuityReport> MeasureContinuity(const PatchNetwork& network,
                                           const ContinuityOptions& options = {});

}  // namespace coons::surfaces
