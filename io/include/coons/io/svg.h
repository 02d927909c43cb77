#pragma once
// SVG: the 2D import OpenSCAD 2021.01 does (import("x.svg")) and its 2D export.

#include <string>
#include <string_view>
#include <vector>

#include "coons/kernel/error.h"
#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"

namespace coons::io {

struct SvgReadOptions {
  /// Pixels per inch for unitless lengths of the page (import(dpi = ...)); must be >= 0.001.
  double dpi = 72.0;
  /// Centre the drawing's bounding box on the origin (import(center = true)).
  bool center = false;
};

/// What an SVG file gives: one region per drawn element (as given, even-odd), in millimetres,
/// y up. OpenSCAD's result is the union of these regions.
struct SvgImport {
  std::vector<kernel::Region2> shapes;
  std::vector<Error> warnings;
};

/// Reads an SVG file as OpenSCAD 2021.01's libsvg and import_svg do: path (every command;
/// curves flattened to 20 segments, arcs to |sweep| / 18 + 4), rect (rounded corners as
/// arcs), circle and ellipse (40 points), polygon; line, polyline and open subpaths are
/// stroked with their stroke-width (Clipper offset, stroke-linecap and -linejoin). Elements
/// in <defs> are skipped; transforms of the element and its enclosing groups apply (not the
/// outer <svg>'s). The page's width/height units and viewBox (with preserveAspectRatio) map
/// user units to mm, unitless widths at `dpi`; y is flipped about the page height.
/// Differences from OpenSCAD: tabs and newlines separate path numbers (OpenSCAD reads
/// "10\n" as 0); an arc with a zero radius is a straight line (the SVG rule).
/// Errors: kIo when the file cannot be read; kParse at "file:line" for malformed XML or a
/// coordinate that is not finite; kInvalidArgument for dpi < 0.001.
Result<SvgImport> ReadSvg(const std::string& path, const SvgReadOptions& options = {});
/// The same on text in memory.
Result<SvgImport> ParseSvg(std::string_view text, const std::string& nameForErrors,
                           const SvgReadOptions& options = {});

/// A region as OpenSCAD 2021.01 exports SVG: a page of whole millimetres around the bounding
/// box, one <path> with an M ... z subpath per outline, y negated (SVG is y down), numbers
/// the shortest text that reads back exactly (OpenSCAD prints 6 digits).
std::string SvgText(const kernel::Region2& region);
/// Writes SvgText(region) to `path` atomically. Errors: kIo.
Status WriteSvg(const std::string& path, const kernel::Region2& region);

}  // namespace coons::io
