// .xyz point lists.
#include <algorithm>
#include <cstring>

#include "coons/io/point_cloud.h"
#include "mesh_io_util.h"

namespace coons::io {

Result<std::vector<kernel::Vec3>> ParseXyz(std::string_view text, const std::string& name,
                                           std::size_t maxPoints) {
  std::vector<kernel::Vec3> out;
  const char* p = text.data();
  const char* const end = p + text.size();
  auto separator = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r'; };
  for (int line = 1; p < end; ++line) {
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', end - p));
    if (!eol) eol = end;
    const char* lineStart = p;
    const char* stop = static_cast<const char*>(std::memchr(p, '#', eol - p));
    if (!stop) stop = eol;
    double v[3] = {0, 0, 0};
    int count = 0;
    while (count < 3) {
      while (p < stop && separator(*p)) ++p;
      if (p == stop) break;
      const char* at = p;
      if (!mesh::ParseDouble(p, stop, v[count]) || (p < stop && !separator(*p))) {
        if (count < 2)
          return mesh::ParseError(name, line, static_cast<int>(at - lineStart) + 1,
                                  "expected a finite number, found '" +
                                      std::string(at, std::find_if(at, stop, separator)) + "'");
        break;  // a third column that is not a number: a 2D point with extra data
      }
      ++count;
    }
    if (count == 1)
      return mesh::ParseError(name, line, static_cast<int>(p - lineStart) + 1,
                              "a point needs at least 2 coordinates");
    if (count >= 2) {
      if (out.size() >= maxPoints)
        return MakeError(ErrorCode::kLimitExceeded, name + ":" + std::to_string(line) +
                                                        ": more than " + std::to_string(maxPoints) +
                                                        " points");
      out.emplace_back(v[0], v[1], v[2]);
    }
    p = eol + 1;
  }
  return out;
}

Result<std::vector<kernel::Vec3>> ReadXyz(const std::string& path, std::size_t maxPoints) {
  COONS_ASSIGN_OR_RETURN(mesh::MappedFile f, mesh::MappedFile::Open(path));
  return ParseXyz(f.bytes(), path, maxPoints);
}

}  // namespace coons::io
