// surface()'s inputs as OpenSCAD 2021.01's SurfaceNode reads them.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

#include "coons/io/atomic_file.h"
#include "coons/io/heightmap.h"
#include "coons/io/png.h"
#include "coons/kernel/format.h"

namespace coons::io {
namespace {

Error TooBig(const std::string& name, std::size_t rows, std::size_t cols, std::size_t max) {
  return MakeError(ErrorCode::kLimitExceeded, "height grid of " + std::to_string(rows) + " x " +
                                                  std::to_string(cols) + " is over " +
                                                  std::to_string(max) + " cells")
      .At(FileLoc{name, 0, 0});
}

Result<tessellate::HeightGrid> FromImage(const kernel::Image& img, const std::string& name,
                                         const HeightmapReadOptions& o) {
  const auto w = static_cast<std::size_t>(std::max(img.width, 0));
  const auto h = static_cast<std::size_t>(std::max(img.height, 0));
  if (w && h > o.maxCells / w) return TooBig(name, h, w, o.maxCells);
  tessellate::HeightGrid g;
  g.rows = h;
  g.columns = w;
  g.values.resize(w * h);
  double least = 0.0;
  const int ch = img.channels;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const std::uint8_t* p = &img.pixels[(y * w + x) * static_cast<std::size_t>(ch)];
      // grey and grey+alpha images are RGB with r = g = b, as lodepng expands them
      const double r = p[0], gr = ch >= 3 ? p[1] : p[0], b = ch >= 3 ? p[2] : p[0];
      const double pixel = 0.2126 * r + 0.7152 * gr + 0.0722 * b;
      const double z = 100.0 / 255 * (o.invert ? 1 - pixel : pixel);
      g.values[(h - 1 - y) * w + x] = z;
      least = std::min(least, z - 1);
    }
  g.base = least;
  return g;
}

}  // namespace

Result<tessellate::HeightGrid> ParseHeightDat(std::string_view text, const std::string& name,
                                              const HeightmapReadOptions& o) {
  std::vector<std::vector<double>> rows;
  std::size_t columns = 0, cells = 0;
  double least = 0.0;
  std::size_t pos = 0;
  int lineNo = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    const std::size_t lineStart = pos;
    pos = end + 1;
    ++lineNo;
    std::size_t a = 0;
    while (a < line.size() && std::isspace(static_cast<unsigned char>(line[a]))) ++a;
    if (a == line.size() || line[a] == '#') continue;
    std::vector<double> row;
    std::size_t i = 0;
    while (i < line.size()) {
      if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\v' ||
          line[i] == '\f') {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      std::string_view tok = line.substr(i, j - i);
      if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
      double v = 0;
      auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
      if (ec != std::errc() || p != tok.data() + tok.size() || tok.empty() || !std::isfinite(v))
        return MakeError(ErrorCode::kParse,
                         "'" + std::string(line.substr(i, std::min<std::size_t>(j - i, 40))) +
                             "' is not a finite number")
            .At(FileLoc{name, lineNo, static_cast<int>(i) + 1});
      if (++cells > o.maxCells) return TooBig(name, rows.size() + 1, row.size() + 1, o.maxCells);
      row.push_back(v);
      least = std::min(least, v - 1);
      i = j;
    }
    (void)lineStart;
    columns = std::max(columns, row.size());
    rows.push_back(std::move(row));
  }
  if (columns && rows.size() > o.maxCells / columns)
    return TooBig(name, rows.size(), columns, o.maxCells);
  tessellate::HeightGrid g;
  g.rows = rows.size();
  g.columns = columns;
  g.values.assign(g.rows * g.columns, 0.0);
  for (std::size_t r = 0; r < rows.size(); ++r)
    std::copy(rows[r].begin(), rows[r].end(),
              g.values.begin() + static_cast<std::ptrdiff_t>(r * columns));
  g.base = least;
  return g;
}

Result<tessellate::HeightGrid> ReadHeightmap(const std::string& path,
                                             const HeightmapReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(std::string bytes, ReadFile(path));
  static const char kSignature[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kSignature, 8) == 0) {
    COONS_ASSIGN_OR_RETURN(kernel::Image img, DecodePng(bytes, path));
    return FromImage(img, path, options);
  }
  return ParseHeightDat(bytes, path, options);
}

}  // namespace coons::io
