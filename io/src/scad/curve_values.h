#pragma once
// Curves as scene values (private to io). The functions bezier(points), bspline(points,
// degree, knots), nurbs(points, weights, degree, knots), hermite(points, tangents),
// cardinal(points, tension) and catmull_rom(points, alpha) check their arguments by building
// the curve (curves/) and return a tagged vector that echoes readably and that the curve
// modules (lathe, sweep, tube, coons_patch) turn back into the same curve:
//
//   ["curve", "bezier", points]
//   ["curve", "bspline", points, degree, knots]          (knots filled in when omitted)
//   ["curve", "nurbs", points, weights, degree, knots]
//   ["curve", "hermite", points, tangents]
//   ["curve", "cardinal", points, tension]
//   ["curve", "catmull_rom", points, alpha]
//
// Points are [x, y] or [x, y, z] (2D points get z = 0). A plain vector of points is taken as
// a polyline (degree-1 curve through the points) wherever a curve is expected.

#include <span>
#include <string>
#include <string_view>

#include "builtins.h"
#include "coons/curves/bspline_curve.h"
#include "coons/kernel/result.h"
#include "value.h"

namespace coons::io::scad {

/// The six curve functions above, for the built-in function registry.
std::span<const BuiltinFunction> CurveFunctions();

/// True for a value of the tagged form above (its first element is the string "curve").
bool IsCurveValue(const Value& v);

/// The curve a value stands for: a tagged curve value, or a vector of at least 2 points (a
/// polyline through them). Errors (kInvalidArgument, unlocated; the caller adds its argument's
/// place): "`what` must be a curve (bezier(...), bspline(...), ...) or a vector of points (got
/// 3)", and the checks of the curve's function (point counts, degrees, non-decreasing knots,
/// weights > 0, finite numbers), each naming the rule and the value.
Result<curves::BSplineCurve> CurveFromValue(const Value& v, std::string_view what);

}  // namespace coons::io::scad
