#include "coons/io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace coons::io {

Status WriteFileAtomically(const std::string& path,
                           const std::function<Status(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  // The temporary lives in the target's folder so that the rename stays on one file system.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  Status result;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      return MakeError(ErrorCode::kIo,
                       "cannot open '" + path + "' for writing: " + std::strerror(errno));
    }
    try {
      result = write(out);
    } catch (...) {
      // E.g. std::bad_alloc while formatting: no temporary may outlive the failed write.
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw;
    }
    out.flush();
    if (result.ok() && !out) {
      result = MakeError(ErrorCode::kIo, "error writing '" + path + "': " + std::strerror(errno));
    }
  }
  if (!result.ok()) {
    std::error_code ec;
    fs::remove(tmp, ec);
    return result;
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return MakeError(ErrorCode::kIo,
                     "cannot rename temporary file onto '" + path + "': " + ec.message());
  }
  return {};
}

Result<std::string> ReadFile(const std::string& path) {
  // A device (a link to /dev/zero, say) or a folder would be read forever or fail obscurely.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    return MakeError(ErrorCode::kIo, "cannot read '" + path + "': not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return MakeError(ErrorCode::kIo, "cannot open '" + path + "': " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return MakeError(ErrorCode::kIo, "error reading '" + path + "'");
  return s.str();
}

}  // namespace coons::io
