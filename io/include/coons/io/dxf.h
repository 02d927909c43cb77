#pragma once
// DXF: the 2D import OpenSCAD 2021.01 does (import("x.dxf")) and its 2D export.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "coons/kernel/error.h"
#include "coons/kernel/math.h"
#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"
#include "coons/tessellate/fragments.h"

namespace coons::io {

/// The parameters of import() that a DXF reading takes.
struct DxfReadOptions {
  /// Only entities on this layer (empty: every layer), as import(layer = ...).
  std::string layer;
  /// Subtracted from every entity coordinate before scaling (import(origin = ...)).
  kernel::Vec2 origin{0.0, 0.0};
  /// Multiplies coordinates and radii (import(scale = ...)); must be finite and > 0.
  double scale = 1.0;
  /// $fn, $fa, $fs of the call: how circles, arcs and ellipses are flattened.
  tessellate::Fragments fragments;
  /// Bound on the line segments the file may produce (flattened curves and block inserts
  /// included), checked before they are made.
  std::size_t maxSegments = 4'000'000;
};

/// What a DXF file gives: the region as given (even-odd: the closed paths OpenSCAD joins from
/// the segments, open paths closed) and OpenSCAD's warnings (unsupported entities).
struct DxfImport {
  kernel::Region2 region;
  std::vector<Error> warnings;
};

/// Reads a DXF file as OpenSCAD 2021.01's DxfData does: LINE, LWPOLYLINE (bulges ignored),
/// CIRCLE, ARC, ELLIPSE and INSERT of BLOCKs in the ENTITIES section become line segments;
/// their endpoints are snapped to a 1/1024 grid and joined into paths (open paths first,
/// then closed ones), closed paths oriented as OpenSCAD orients them. Other entities
/// (POLYLINE, SPLINE, TEXT, ...) are skipped with OpenSCAD's "Unsupported DXF Entity" warning.
/// Errors: kIo when the file cannot be read; kParse at "file:line" for a group code that is
/// not an integer, a value that is not a number, an entity missing its points, or a
/// coordinate that is not finite or beyond 1e15; kLimitExceeded past options.maxSegments;
/// kInvalidArgument for a scale that is not finite and > 0.
Result<DxfImport> ReadDxf(const std::string& path, const DxfReadOptions& options = {});
/// The same on text in memory; `nameForErrors` is the file named in errors.
Result<DxfImport> ParseDxf(std::string_view text, const std::string& nameForErrors,
                           const DxfReadOptions& options = {});

/// A region as OpenSCAD 2021.01 exports DXF: an empty BLOCKS section, one LINE per outline
/// edge on layer 0 in the ENTITIES section, an OBJECTS section with a DICTIONARY, EOF.
/// Numbers are the shortest text that reads back exactly (OpenSCAD prints 6 digits).
std::string DxfText(const kernel::Region2& region);
/// Writes DxfText(region) to `path` atomically. Errors: kIo.
Status WriteDxf(const std::string& path, const kernel::Region2& region);

}  // namespace coons::io
