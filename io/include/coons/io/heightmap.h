#pragma once
// The files surface() reads: .dat height tables and PNG images.

#include <cstddef>
#include <string>
#include <string_view>

#include "coons/kernel/result.h"
#include "coons/tessellate/heightmap.h"

namespace coons::io {

struct HeightmapReadOptions {
  /// PNG: OpenSCAD 2021.01's invert (z = 100/255 * (1 - grey), grey in 0..255: the heights
  /// become negative, as in that release).
  bool invert = false;
  /// Bound on rows * columns, checked before the grid is built.
  std::size_t maxCells = 4'000'000;
};

/// Reads a surface() file as OpenSCAD 2021.01 does. A file starting with the PNG signature
/// is an image: grey = 0.2126 R + 0.7152 G + 0.0722 B (alpha ignored), z = 100/255 * grey,
/// image row 0 the grid's last row (y up). Anything else is a .dat table: rows of numbers
/// separated by spaces or tabs, blank lines and lines starting with '#' skipped, short rows
/// padded with 0; a token that is not a number ends the table there (OpenSCAD warns "Illegal
/// value" and keeps what it read; here it is a located error instead).
/// Errors: kIo when the file cannot be read; kParse at "file:line:col" for a bad .dat token
/// or a value that is not finite, or a PNG that does not decode; kLimitExceeded past maxCells.
Result<tessellate::HeightGrid> ReadHeightmap(const std::string& path,
                                             const HeightmapReadOptions& options = {});
/// The .dat reading of text in memory.
Result<tessellate::HeightGrid> ParseHeightDat(std::string_view text, const std::string& name,
                                              const HeightmapReadOptions& options = {});

}  // namespace coons::io
