#pragma once
// Surfaces from a control grid given as rows (the form scene files and callers write), with
// the grid's shape checked before anything is built.

#include <vector>

#include "coons/surfaces/bezier_surface.h"
#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces {

/// A control grid: rows[i][j] is P(i, j), i along u, j along v.
using ControlGrid = std::vector<std::vector<Vec3>>;

/// Checks that the grid is rectangular with at least `minRows` x `minCols` points, every point
/// finite. Errors (kInvalidArgument): "control grid has 1 row; needs at least 4", "control
/// grid is not rectangular: row 2 has 3 points, row 0 has 4", "control grid point [1][2] is
/// (nan, 0, 0)".
Status ValidateGrid(const ControlGrid& rows, int minRows = 2, int minCols = 2);

/// The Bezier patch of degrees (rows - 1, columns - 1). Errors as ValidateGrid and
/// BezierSurface::Create.
Result<BezierSurface> BezierFromGrid(const ControlGrid& rows, const ControlGrid& weights = {});

/// A clamped uniform B-spline surface of the given degrees on the grid. Errors as ValidateGrid
/// (at least degree + 1 rows and columns) and BSplineSurface::Create.
Result<BSplineSurface> BSplineFromGrid(int degreeU, int degreeV, const ControlGrid& rows);

}  // namespace coons::surfaces
