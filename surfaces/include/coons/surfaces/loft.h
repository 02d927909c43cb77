#pragma once
// Ruled surfaces, lofts (skinning, The NURBS Book 10.3) and linear extrusions: exact
// constructions from curves that return one BSplineSurface. u runs along the curves (on
// [0, 1] after MakeCompatible), v across them.

#include <span>
#include <vector>

#include "coons/curves/bspline_curve.h"
#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces {

/// Most sections a loft takes (its interpolation system is a dense K x K matrix).
inline constexpr int kMaxLoftSections = 2048;

/// Options of Loft.
struct LoftOptions {
  /// Degree across the sections; lowered to sections - 1 when there are fewer sections.
  int degree = 3;
  /// Section parameters v_k (strictly increasing, one per section); empty: the averaged chord
  /// lengths between corresponding control points, normalized to [0, 1] (NURBS Book eq. 10.8).
  std::vector<double> parameters;
};

/// The surface that passes through every section: S(u, v_k) = section_k(u) after
/// MakeCompatible, exactly (rational sections too: the columns of homogeneous control points
/// are interpolated). v knots by averaging (eq. 9.8), v domain [v_0, v_last].
/// Errors: more than kMaxLoftSections sections (kLimitExceeded), interpolated weights that are
/// not > 0 (from Create), fewer than 2 sections ("loft needs
/// at least 2 sections (1)"), degree < 1, parameters of the wrong count or not strictly increasing
/// (quoted), coincident sections with automatic parameters, a singular system.
Result<BSplineSurface> Loft(std::span<const curves::BSplineCurve> sections,
                            const LoftOptions& options = {});

/// The ruled surface S(u, v) = (1 - v) c0(u) + v c1(u), v in [0, 1], after making c0 and c1
/// compatible (degree 1 in v). Errors as MakeCompatible.
Result<BSplineSurface> RuledSurface(const curves::BSplineCurve& c0, const curves::BSplineCurve& c1);

/// The linear extrusion S(u, v) = c(u) + v d, v in [0, 1]. Errors: d not finite or zero.
Result<BSplineSurface> Extrude(const curves::BSplineCurve& c, const Vec3& d);

}  // namespace coons::surfaces
