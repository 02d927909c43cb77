#pragma once
// surface(): the closed solid OpenSCAD 2021.01 builds under a height grid.

#include <cstddef>
#include <vector>

#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::tessellate {

/// Heights on a grid: row r (y = r), column c (x = c); row-major, rows * columns values.
struct HeightGrid {
  std::size_t rows = 0, columns = 0;
  std::vector<double> values;
  /// The z of the solid's bottom: OpenSCAD's min(0, least height - 1), the least over the
  /// values the file gave (entries a ragged .dat row leaves out are 0 but do not count).
  double base = 0.0;
  double At(std::size_t r, std::size_t c) const { return values[r * columns + c]; }
};

/// The solid of surface(): on each grid cell four triangles to the cell's centre at the
/// mean height of its corners, vertical walls down to `grid.base` along the border, and a
/// flat bottom there (OpenSCAD's one bottom polygon, fanned here from its centre: one vertex
/// more than OpenSCAD's). `center` moves the grid's middle to x = y = 0. Closed, outward
/// oriented; its volume is the sum over cells of (mean corner height - base). A grid with
/// fewer than 2 rows or columns gives an empty mesh (OpenSCAD's is degenerate).
/// Errors: kInvalidArgument when values.size() != rows * columns or a value or the base is
/// not finite.
Result<kernel::Mesh> HeightmapMesh(const HeightGrid& grid, bool center);

}  // namespace coons::tessellate
