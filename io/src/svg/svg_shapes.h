#pragma once
// libsvg's shapes as OpenSCAD 2021.01 draws them (private to the SVG reader).

#include <map>
#include <string>
#include <vector>

#include "coons/kernel/math.h"

namespace coons::io::svg {

using Polyline = std::vector<kernel::Vec2>;
using Attributes = std::map<std::string, std::string>;

/// libsvg's parse_double: the whole text as a number, else 0.
double ParseNumber(const std::string& text);

/// The stroke style of an element (attribute, else its style="..." entry).
struct Stroke {
  double width = 1.0;
  int cap = 0;   ///< 0 butt, 1 round, 2 square (OpenSCAD's default)
  int join = 0;  ///< 0 miter (default), 1 round, 2 square (bevel)
};
Stroke StrokeOf(const Attributes& attrs);

/// Appends the outline of the stroke of an open polyline (Clipper offset by width / 2 at
/// 1/10000 resolution, as libsvg's offset_path).
void StrokeInto(std::vector<Polyline>& out, const Polyline& line, const Stroke& stroke);

/// The paths of <path d=...> (subpaths; open ones stroked as libsvg does).
std::vector<Polyline> PathPolylines(const std::string& d, const Stroke& stroke);

/// The paths of an element named `name` (empty for containers and unknown elements).
std::vector<Polyline> ElementPolylines(const std::string& name, const Attributes& attrs);

}  // namespace coons::io::svg
