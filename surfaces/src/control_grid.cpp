#include "coons/surfaces/control_grid.h"

#include <cmath>
#include <string>

#include "coons/kernel/format.h"

namespace coons::surfaces {

namespace {

Error Invalid(std::string m) { return Error(ErrorCode::kInvalidArgument, std::move(m)); }

std::string Plural(size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::vector<Vec3> Flatten(const ControlGrid& rows) {
  std::vector<Vec3> out;
  for (const auto& r : rows) out.insert(out.end(), r.begin(), r.end());
  return out;
}

}  // namespace

Status ValidateGrid(const ControlGrid& rows, int minRows, int minCols) {
  if (rows.size() < static_cast<size_t>(std::max(minRows, 1)))
    return Invalid("control grid has " + Plural(rows.size(), "row") + "; needs at least " +
                   std::to_string(minRows));
  const size_t cols = rows[0].size();
  for (size_t i = 1; i < rows.size(); ++i)
    if (rows[i].size() != cols)
      return Invalid("control grid is not rectangular: row " + std::to_string(i) + " has " +
                     Plural(rows[i].size(), "point") + ", row 0 has " + std::to_string(cols));
  if (cols < static_cast<size_t>(minCols))
    return Invalid("control grid rows have " + Plural(cols, "point") + "; need at least " +
                   std::to_string(minCols));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < cols; ++j) {
      const Vec3& p = rows[i][j];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        return Invalid("control grid point [" + std::to_string(i) + "][" + std::to_string(j) +
                       "] is " + kernel::FormatPoint(p));
    }
  return {};
}

Result<BezierSurface> BezierFromGrid(const ControlGrid& rows, const ControlGrid& weights) {
  COONS_RETURN_IF_ERROR(ValidateGrid(rows));
  std::vector<double> w;
  if (!weights.empty()) {
    // Weights travel as the x of a grid of the same shape (y, z ignored).
    if (weights.size() != rows.size())
      return Invalid("weight grid has " + Plural(weights.size(), "row") + ", control grid " +
                     std::to_string(rows.size()));
    for (size_t i = 0; i < weights.size(); ++i) {
      if (weights[i].size() != rows[i].size())
        return Invalid("weight grid row " + std::to_string(i) + " has " +
                       Plural(weights[i].size(), "value") + ", control grid row " +
                       std::to_string(rows[i].size()));
      for (const Vec3& x : weights[i]) w.push_back(x.x);
    }
  }
  return BezierSurface::Create(static_cast<int>(rows.size()) - 1,
                               static_cast<int>(rows[0].size()) - 1, Flatten(rows), std::move(w));
}

Result<BSplineSurface> BSplineFromGrid(int degreeU, int degreeV, const ControlGrid& rows) {
  COONS_RETURN_IF_ERROR(ValidateGrid(rows, degreeU + 1, degreeV + 1));
  return BSplineSurface::CreateClampedUniform(degreeU, degreeV, static_cast<int>(rows.size()),
                                              static_cast<int>(rows[0].size()), Flatten(rows));
}

}  // namespace coons::surfaces
