#pragma once
// Continuity analysis at joints: C0/C1/C2 (parametric) and G1/G2 (geometric), with the
// measured numbers behind every verdict.

#include <vector>

#include "coons/curves/bspline_curve.h"
#include "coons/curves/piecewise_curve.h"

namespace coons::curves {

/// Tolerances of the continuity verdicts. `size` is the diagonal of the control boxes of the
/// curves involved.
struct ContinuityTolerances {
  double pointRelative = 1e-9;  ///< C0: gap <= pointRelative * size.
  double derivativeRelative =
      1e-9;             ///< C1/C2: |D_left - D_right| <= this * max(|D_left|, |D_right|).
  double angle = 1e-6;  ///< G1: tangent angle (rad); G2: osculating-plane angle.
  double curvatureRelative = 1e-6;  ///< G2: |k_l - k_r| <= this * max(k_l, k_r).
};

/// Measured quantities and verdicts at one joint (left = end of the first curve, right =
/// start of the second).
struct JointReport {
  double parameterLeft = 0.0;   ///< Parameter of the joint on the left curve.
  double parameterRight = 0.0;  ///< Parameter of the joint on the right curve.
  double size = 0.0;            ///< Reference size (control boxes diagonal).
  double gap = 0.0;             ///< |C_l - C_r|.
  Vec3 d1Left{0.0}, d1Right{0.0}, d2Left{0.0}, d2Right{0.0};
  double d1Difference = 0.0;  ///< |D1_l - D1_r|.
  double d1Ratio = 0.0;       ///< d1Difference / max(|D1_l|, |D1_r|) (0 if both vanish).
  double d2Difference = 0.0;
  double d2Ratio = 0.0;
  double tangentAngle = 0.0;  ///< Angle between D1_l and D1_r (rad); pi if one vanishes.
  double curvatureLeft = 0.0, curvatureRight = 0.0;
  double curvatureRelative = 0.0;  ///< |k_l - k_r| / max(k_l, k_r) (0 if both ~0).
  double osculatingAngle = 0.0;    ///< Angle between the binormals, 0 when a curvature is ~0.
  bool osculatingPlaneMatches = true;
  bool c0 = false, c1 = false, c2 = false, g1 = false, g2 = false;
  /// Highest parametric order met (-1, 0, 1, 2) and highest geometric order (-1, 0, 1, 2).
  int parametricOrder() const { return c2 ? 2 : c1 ? 1 : c0 ? 0 : -1; }
  int geometricOrder() const { return g2 ? 2 : g1 ? 1 : c0 ? 0 : -1; }
};

/// Continuity between the end of `a` and the start of `b` (any two curves that meet).
/// Errors: tolerances negative or not finite.
Result<JointReport> CheckJoint(const BSplineCurve& a, const BSplineCurve& b,
                               const ContinuityTolerances& tol = {});

/// Continuity at every joint of a piecewise curve (NumSegments()-1 reports; with `closed`
/// one more for the last end against the first start). Errors as CheckJoint.
Result<std::vector<JointReport>> CheckJoints(const PiecewiseCurve& curve, bool closed = false,
                                             const ContinuityTolerances& tol = {});

/// Continuity at every distinct interior knot of one B-spline (left and right limits).
/// Errors as CheckJoint.
Result<std::vector<JointReport>> CheckKnots(const BSplineCurve& curve,
                                            const ContinuityTolerances& tol = {});

}  // namespace coons::curves
