#pragma once
// Writing files so that a failure never leaves a partial file behind.

#include <functional>
#include <ostream>
#include <string>

#include "coons/kernel/result.h"

namespace coons::io {

/// Calls `write` with a binary stream on a temporary file beside `path`, then renames the
/// temporary over `path`. If `write` fails (returns an error or leaves the stream bad) or the
/// rename fails, the temporary is removed and `path` is left untouched.
/// Errors: kIo naming the path and the system's reason; errors from `write` pass through.
Status WriteFileAtomically(const std::string& path,
                           const std::function<Status(std::ostream&)>& write);

/// Reads a whole regular file. Errors: kIo naming the path and the reason (also for a folder
/// or a device, which are not read).
Result<std::string> ReadFile(const std::string& path);

}  // namespace coons::io
