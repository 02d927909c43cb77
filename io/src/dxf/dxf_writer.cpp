// DXF export as OpenSCAD 2021.01's export_dxf: one LINE per outline edge.
#include "coons/io/atomic_file.h"
#include "coons/io/dxf.h"
#include "coons/kernel/format.h"

namespace coons::io {

std::string DxfText(const kernel::Region2& region) {
  // Inkscape wants a BLOCKS section, a layer on every entity and an OBJECTS dictionary.
  std::string out = "  0\nSECTION\n  2\nBLOCKS\n  0\nENDSEC\n  0\nSECTION\n  2\nENTITIES\n";
  for (const kernel::Outline2& o : region.outlines) {
    for (std::size_t i = 0; i < o.size(); ++i) {
      const kernel::Vec2& p1 = o[i];
      const kernel::Vec2& p2 = o[(i + 1) % o.size()];
      out += "  0\nLINE\n  8\n0\n 10\n" + kernel::FormatNumber(p1.x) + "\n 20\n" +
             kernel::FormatNumber(p1.y) + "\n 11\n" + kernel::FormatNumber(p2.x) + "\n 21\n" +
             kernel::FormatNumber(p2.y) + "\n";
    }
  }
  out += "  0\nENDSEC\n  0\nSECTION\n  2\nOBJECTS\n  0\nDICTIONARY\n  0\nENDSEC\n  0\nEOF\n";
  return out;
}

Status WriteDxf(const std::string& path, const kernel::Region2& region) {
  const std::string text = DxfText(region);
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    os.write(text.data(), static_cast<std::streamsize>(text.size()));
    return {};
  });
}

}  // namespace coons::io
