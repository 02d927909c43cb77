// coons triangulate POINTS -o OUT [--voronoi VOR]
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "coons/io/mesh_writers.h"
#include "coons/io/point_cloud.h"
#include "coons/tessellate/delaunay.h"
#include "coons/tessellate/voronoi.h"

namespace coons::app {
namespace {

struct TriangulateOpts {
  std::string input, output, voronoi;
  double margin = 0.1;
};

// The Delaunay triangles as a mesh of the points they use, heights kept (a 2.5D surface).
kernel::Mesh TriangleMesh(const std::vector<kernel::Vec3>& points,
                          const tessellate::Triangulation2& t) {
  kernel::Mesh mesh;
  std::vector<std::uint32_t> index(points.size(), UINT32_MAX);
  for (const auto& tri : t.triangles) {
    kernel::Triangle out;
    for (int i = 0; i < 3; ++i) {
      std::uint32_t& v = index[tri[i]];
      if (v == UINT32_MAX) {
        v = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(points[tri[i]]);
      }
      out[i] = v;
    }
    mesh.triangles.push_back(out);
  }
  return mesh;
}

// Each cell fanned from its first vertex at z = 0, its triangles' source id the cell's site.
kernel::Mesh CellMesh(const tessellate::VoronoiDiagram& v) {
  kernel::Mesh mesh;
  for (std::size_t i = 0; i < v.cells.size(); ++i) {
    const kernel::Outline2& cell = v.cells[i];
    if (cell.size() < 3) continue;
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (const kernel::Vec2& p : cell) mesh.positions.emplace_back(p, 0.0);
    for (std::uint32_t k = 1; k + 1 < cell.size(); ++k) {
      mesh.triangles.push_back({first, first + k, first + k + 1});
      mesh.sourceIds.push_back(static_cast<std::uint32_t>(i));
    }
  }
  return mesh;
}

int Run(const TriangulateOpts& o) {
  auto points = io::ReadXyz(o.input);
  if (!points.ok()) return ReportError(points.error());
  std::vector<kernel::Vec2> xy(points->size());
  for (std::size_t i = 0; i < xy.size(); ++i) xy[i] = kernel::Vec2((*points)[i]);
  kernel::AABB box;
  for (const kernel::Vec2& p : xy) box.Extend(kernel::Vec3(p, 0.0));
  // A single point (or coincident ones) still gets a unit box around it.
  const double side = std::max(box.Size().x, box.Size().y);
  const double pad = side > 0.0 ? o.margin * side : 1.0;
  box.Extend(box.min - kernel::Vec3(pad, pad, 0.0));
  box.Extend(box.max + kernel::Vec3(pad, pad, 0.0));
  tessellate::Triangulation2 t;
  if (!o.voronoi.empty()) {
    if (box.Empty())
      return ReportError(
          MakeError(ErrorCode::kInvalidArgument, o.input + ": no points for a Voronoi diagram"));
    auto v = tessellate::Voronoi(xy, box);
    if (!v.ok()) return ReportError(v.error().At(FileLoc{o.input, 0, 0}));
    Status w = io::WriteMesh(o.voronoi, CellMesh(*v));
    if (!w.ok()) return ReportError(w.error());
    t = std::move(v->delaunay);
  } else {
    auto d = tessellate::Delaunay(xy);
    if (!d.ok()) return ReportError(d.error().At(FileLoc{o.input, 0, 0}));
    t = std::move(*d);
  }
  const kernel::Mesh mesh = TriangleMesh(*points, t);
  Status w = io::WriteMesh(o.output, mesh);
  if (!w.ok()) return ReportError(w.error());
  std::size_t distinct = 0;
  for (std::uint32_t i = 0; i < t.representative.size(); ++i) distinct += t.representative[i] == i;
  std::printf("points:    %zu (%zu distinct)\n", points->size(), distinct);
  std::printf("triangles: %zu\n", t.triangles.size());
  std::printf("hull:      %zu vertices\n", t.hull.size());
  std::printf("output:    %s\n", o.output.c_str());
  if (!o.voronoi.empty()) std::printf("voronoi:   %s (%zu cells)\n", o.voronoi.c_str(), distinct);
  return kExitOk;
}

}  // namespace

void AddTriangulateCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<TriangulateOpts>();
  CLI::App* cmd = AddSubcommand(
      app, "triangulate",
      "Delaunay-triangulate points (x y [z] per line) and optionally write their Voronoi cells",
      "Read points from a text file (one point a line: x y or x y z, separated by spaces, tabs\n"
      "or commas; '#' starts a comment; further columns are ignored), triangulate them in the\n"
      "xy plane by Delaunay (exact predicates: no point lies inside any triangle's\n"
      "circumcircle), and write the triangles as a mesh over the points with their z kept (a\n"
      "terrain from a height sample). Coincident points become one vertex. With --voronoi,\n"
      "also write the Voronoi cell of every distinct point at z = 0, clipped to the points'\n"
      "bounding box grown by --margin, each cell a fan of triangles. Output formats come from\n"
      "the extensions: .obj, .stl, .ply or .off. Fewer than three points off one line give no\n"
      "triangles. Exit codes: 0 ok, 1 bad input (unreadable or malformed points), 2 usage, 3\n"
      "internal error.");
  cmd->add_option("input", o->input, "Point file (.xyz or any text)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "Output mesh of the triangles (.obj, .stl, .ply, .off)")
      ->required();
  cmd->add_option("--voronoi", o->voronoi, "Also write the Voronoi cells to this mesh file");
  cmd->add_option("--margin", o->margin,
                  "Voronoi: grow the points' bounding box by this fraction of its larger side "
                  "on each side (default 0.1)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->callback([o, &exitCode]() { exitCode = Run(*o); });
}

}  // namespace coons::app
