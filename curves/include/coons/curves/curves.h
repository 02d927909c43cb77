#pragma once
// Umbrella header of coons::curves.
//
// Overview: every curve type converts exactly to one representation, BSplineCurve (B-spline or
// NURBS of any degree; Bezier curves via BezierCurve::ToBSpline; Hermite, cardinal, Catmull-Rom,
// Kochanek-Bartels and C2 cubic splines via interpolating_splines.h; conics via conics.h), so
// that one evaluator (bspline_curve.h, curve_evaluator.h), one set of operations
// (bspline_ops.h), one analysis module (curve_analysis.h, intersection.h, sampling.h) and one
// continuity checker (continuity.h) serve them all. 2D curves are 3D curves at z = 0.
// Everything is an immutable value built by validating factories that return Result.

#include "coons/curves/bezier_curve.h"
#include "coons/curves/bspline_curve.h"
#include "coons/curves/bspline_ops.h"
#include "coons/curves/conics.h"
#include "coons/curves/continuity.h"
#include "coons/curves/curve_analysis.h"
#include "coons/curves/curve_evaluator.h"
#include "coons/curves/fitting.h"
#include "coons/curves/hermite.h"
#include "coons/curves/interpolating_splines.h"
#include "coons/curves/intersection.h"
#include "coons/curves/knots.h"
#include "coons/curves/parametrization.h"
#include "coons/curves/piecewise_curve.h"
#include "coons/curves/sampling.h"
