#pragma once
// Point lists in text form (.xyz): one point a line, two or three numbers.

#include <string>
#include <string_view>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/result.h"

namespace coons::io {

/// Reads points from text: each non-blank line holds x y [z] separated by spaces, tabs or
/// commas (z is 0 when left out; further columns, such as normals or colours, are ignored);
/// '#' starts a comment. Errors: kParse at file:line:col for a line that does not start with
/// two finite numbers; kLimitExceeded for more than `maxPoints` points.
Result<std::vector<kernel::Vec3>> ParseXyz(std::string_view text, const std::string& name,
                                           std::size_t maxPoints = std::size_t{1} << 31);
/// ParseXyz of a file. Errors: kIo when it cannot be read, else those of ParseXyz.
Result<std::vector<kernel::Vec3>> ReadXyz(const std::string& path,
                                          std::size_t maxPoints = std::size_t{1} << 31);

}  // namespace coons::io
