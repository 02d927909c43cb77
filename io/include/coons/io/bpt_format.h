#pragma once
// The BPT patch format: plain ASCII, whitespace-separated. A patch count N, then per patch its
// degrees "du dv" followed by (du+1)*(dv+1) points "x y z", row by row: point k is P(i, j) with
// i = k / (dv+1) along u (the slow index) and j = k % (dv+1) along v. This is BezierSurface's
// own control-point order, so nothing is transposed.

#include <cstdint>
#include <string>
#include <vector>

#include "coons/kernel/result.h"
#include "coons/surfaces/bezier_surface.h"

namespace coons::io {

struct BptReadOptions {
  /// Files declaring more patches than this are refused (kLimitExceeded) before anything is
  /// allocated for them. 0 disables the limit.
  std::uint64_t maxPatches = 1'000'000;
};

/// Parses BPT text. `name` is used in error locations. Errors: kParse at "name:line:col" for a
/// missing or malformed count, degree or coordinate, a non-finite coordinate, degrees outside
/// [1, curves::kMaxDegree], and trailing tokens after the last patch; kLimitExceeded for a patch
/// count over the limit.
Result<std::vector<surfaces::BezierSurface>> ParseBpt(const std::string& text,
                                                      const std::string& name,
                                                      const BptReadOptions& options = {});

/// Reads a BPT file. Errors: kIo when it cannot be read, then as ParseBpt.
Result<std::vector<surfaces::BezierSurface>> ReadBpt(const std::string& path,
                                                     const BptReadOptions& options = {});

/// BPT text for non-rational patches, each coordinate in the shortest form that reads back
/// exactly. Errors: kInvalidArgument for a rational patch (BPT has no weights).
Result<std::string> FormatBpt(const std::vector<surfaces::BezierSurface>& patches);

/// Writes FormatBpt's text atomically (a failure leaves no partial file). Errors: as FormatBpt,
/// and kIo.
Status WriteBpt(const std::string& path, const std::vector<surfaces::BezierSurface>& patches);

}  // namespace coons::io
