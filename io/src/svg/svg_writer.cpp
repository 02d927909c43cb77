// SVG export as OpenSCAD 2021.01's export_svg: one path, y negated, a page in whole mm.
#include <cmath>

#include "coons/io/atomic_file.h"
#include "coons/io/svg.h"
#include "coons/kernel/format.h"

namespace coons::io {

std::string SvgText(const kernel::Region2& region) {
  const kernel::AABB box = kernel::Bounds(region);
  long long minx = 0, miny = 0, maxx = 0, maxy = 0;
  if (!region.Empty()) {
    minx = static_cast<long long>(std::floor(box.min.x));
    miny = static_cast<long long>(std::floor(-box.max.y));
    maxx = static_cast<long long>(std::ceil(box.max.x));
    maxy = static_cast<long long>(std::ceil(-box.min.y));
  }
  const long long width = maxx - minx, height = maxy - miny;
  std::string out =
      "<?xml version=\"1.0\" standalone=\"no\"?>\n"
      "<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" "
      "\"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">\n";
  out +=
      "<svg width=\"" + std::to_string(width) + "mm\" height=\"" + std::to_string(height) +
      "mm\" viewBox=\"" + std::to_string(minx) + " " + std::to_string(miny) + " " +
      std::to_string(width) + " " + std::to_string(height) +
      "\" xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\">\n<title>OpenSCAD Model</title>\n";
  out += "<path d=\"\n";
  for (const kernel::Outline2& o : region.outlines) {
    if (o.empty()) continue;
    // y negated, 0 as "-0" as in OpenSCAD's files
    auto y = [](double v) { return kernel::FormatNumber(-v); };
    out += "M " + kernel::FormatNumber(o[0].x) + "," + y(o[0].y);
    for (std::size_t i = 1; i < o.size(); ++i) {
      out += " L " + kernel::FormatNumber(o[i].x) + "," + y(o[i].y);
      if (i % 6 == 5) out += "\n";
    }
    out += " z\n";
  }
  out += "\" stroke=\"black\" fill=\"lightgray\" stroke-width=\"0.5\"/>\n</svg>\n";
  return out;
}

Status WriteSvg(const std::string& path, const kernel::Region2& region) {
  const std::string text = SvgText(region);
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    os.write(text.data(), static_cast<std::streamsize>(text.size()));
    return {};
  });
}

}  // namespace coons::io
