// DXF and SVG import/export and surface() heightmaps: OpenSCAD 2021.01's figures for the files
// in tests/data/formats2d (expected.tsv, written by make_expected.py), analytic areas, round
// trips, located errors and a short fuzz run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "apps/input_fuzz.h"
#include "coons/csg/evaluate.h"
#include "coons/io/dxf.h"
#include "coons/io/heightmap.h"
#include "coons/io/scene_reader.h"
#include "coons/io/svg.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/heightmap.h"

namespace coons::io {
namespace {

namespace fs = std::filesystem;
const fs::path kDir = fs::path(COONS_SOURCE_DIR) / "tests/data/formats2d";
constexpr double kPi = 3.14159265358979323846;

// Independent of the readers: the even-odd area of outlines that are simple and nested or
// disjoint (each outline's area counted with the sign of its nesting depth).
bool Inside(const kernel::Vec2& p, const kernel::Outline2& o) {
  bool in = false;
  for (std::size_t i = 0, j = o.size() - 1; i < o.size(); j = i++)
    if ((o[i].y > p.y) != (o[j].y > p.y) &&
        p.x < (o[j].x - o[i].x) * (p.y - o[i].y) / (o[j].y - o[i].y) + o[i].x)
      in = !in;
  return in;
}
double Shoelace(const kernel::Outline2& o) {
  double a = 0;
  for (std::size_t i = 0; i < o.size(); ++i) {
    const auto& p = o[i];
    const auto& q = o[(i + 1) % o.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return a / 2;
}
double EvenOddArea(const kernel::Region2& r) {
  double area = 0;
  for (std::size_t i = 0; i < r.outlines.size(); ++i) {
    // a vertex's midpoint with its neighbour, nudged inward, decides the nesting
    int depth = 0;
    for (std::size_t j = 0; j < r.outlines.size(); ++j)
      if (j != i)
        depth += Inside(r.outlines[i][0] * 0.999999 + r.outlines[i][1] * 0.000001, r.outlines[j]);
    area += (depth % 2 ? -1 : 1) * std::fabs(Shoelace(r.outlines[i]));
  }
  return area;
}

struct Figures {
  double volume;
  double lo[3], hi[3];
  int vertices;
};
std::map<std::string, Figures> Expected() {
  std::map<std::string, Figures> out;
  std::ifstream in(kDir / "expected.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string name;
    Figures f{};
    ss >> name >> f.volume >> f.lo[0] >> f.lo[1] >> f.lo[2] >> f.hi[0] >> f.hi[1] >> f.hi[2] >>
        f.vertices;
    out[name] = f;
  }
  return out;
}

// OpenSCAD's STL has 6 significant digits: coordinates are off by up to 5e-5 (13.9453), the
// area by up to the perimeter times that.
void ExpectNear2D(const std::string& name, double area, const kernel::AABB& box) {
  static const auto expected = Expected();
  ASSERT_TRUE(expected.count(name)) << name;
  const Figures& f = expected.at(name);
  EXPECT_NEAR(area, f.volume, 1e-5 * f.volume + 2e-3) << name;
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(box.min[i], f.lo[i], 1e-4 * (1 + std::fabs(f.lo[i]))) << name << " min " << i;
    EXPECT_NEAR(box.max[i], f.hi[i], 1e-4 * (1 + std::fabs(f.hi[i]))) << name << " max " << i;
  }
}

kernel::Region2 Dxf(const std::string& file, DxfReadOptions o = {}) {
  auto r = ReadDxf((kDir / file).string(), o);
  EXPECT_TRUE(r.ok()) << r.error().ToString();
  return r.ok() ? r.value().region : kernel::Region2{};
}

TEST(DxfImport, MatchesOpenScad) {
  ExpectNear2D("square_hole.dxf", EvenOddArea(Dxf("square_hole.dxf")),
               kernel::Bounds(Dxf("square_hole.dxf")));
  DxfReadOptions b;
  b.layer = "B";
  kernel::Region2 layerB = Dxf("layers.dxf", b);
  ASSERT_EQ(layerB.outlines.size(), 1u);
  ExpectNear2D("layers.dxf:B", EvenOddArea(layerB), kernel::Bounds(layerB));
  DxfReadOptions a;
  a.layer = "A";
  a.origin = {5, 5};
  a.scale = 2;
  kernel::Region2 layerA = Dxf("layers.dxf", a);
  ExpectNear2D("layers.dxf:origin_scale", EvenOddArea(layerA), kernel::Bounds(layerA));
  kernel::Region2 slot = Dxf("slot.dxf");
  ASSERT_EQ(slot.outlines.size(), 1u) << "the four entities join into one path";
  ExpectNear2D("slot.dxf", EvenOddArea(slot), kernel::Bounds(slot));
  DxfReadOptions fn;
  fn.fragments.fn = 36;
  kernel::Region2 c36 = Dxf("circle.dxf", fn);
  ExpectNear2D("circle.dxf:fn36", EvenOddArea(c36), kernel::Bounds(c36));
  kernel::Region2 c = Dxf("circle.dxf");
  ExpectNear2D("circle.dxf:default", EvenOddArea(c), kernel::Bounds(c));
  for (const char* f : {"ellipse.dxf", "blocks.dxf"}) {
    kernel::Region2 r = Dxf(f);
    ExpectNear2D(f, EvenOddArea(r), kernel::Bounds(r));
  }
  DxfReadOptions fn24;
  fn24.fragments.fn = 24;
  kernel::Region2 open = Dxf("open_arc.dxf", fn24);
  EXPECT_EQ(open.outlines.size(), 2u) << "two open paths, each closed";
  ExpectNear2D("open_arc.dxf", EvenOddArea(open), kernel::Bounds(open));
}

TEST(DxfImport, AnalyticAreas) {
  // circle r = 10, $fn = 36: the inscribed 36-gon (vertices snapped to 1/1024)
  DxfReadOptions fn;
  fn.fragments.fn = 36;
  kernel::Region2 c = Dxf("circle.dxf", fn);
  ASSERT_EQ(c.outlines.size(), 1u);
  EXPECT_EQ(c.outlines[0].size(), 36u);
  EXPECT_NEAR(EvenOddArea(c), 0.5 * 36 * 100 * std::sin(2 * kPi / 36), 0.02);
  // slot: 10 x 10 rectangle and two half discs of radius 5 (default $fa/$fs: 16 segments per
  // circle, 8 per half)
  const double half = 0.5 * 16 * 25 * std::sin(2 * kPi / 16) / 2;
  EXPECT_NEAR(EvenOddArea(Dxf("slot.dxf")), 100 + 2 * half, 0.01);
  EXPECT_DOUBLE_EQ(EvenOddArea(Dxf("square_hole.dxf")), 400 - 100);
}

TEST(DxfImport, RoundTripsThroughItsWriter) {
  kernel::Region2 region = Dxf("square_hole.dxf");
  auto back = ParseDxf(DxfText(region), "mem.dxf");
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back.value().region.outlines.size(), region.outlines.size());
  EXPECT_DOUBLE_EQ(EvenOddArea(back.value().region), EvenOddArea(region));
  EXPECT_EQ(kernel::Bounds(back.value().region).min, kernel::Bounds(region).min);
  EXPECT_EQ(kernel::Bounds(back.value().region).max, kernel::Bounds(region).max);
  // written atomically to a file too
  const fs::path out = fs::temp_directory_path() / "coons_formats2d_roundtrip.dxf";
  ASSERT_TRUE(WriteDxf(out.string(), region).ok());
  kernel::Region2 file = Dxf(out.string());
  EXPECT_DOUBLE_EQ(EvenOddArea(file), 300.0);
  fs::remove(out);
}

TEST(DxfImport, LocatedErrors) {
  auto bad = ParseDxf("  0\nSECTION\n  2\nENTITIES\nxx\nLINE\n", "x.dxf");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().ToString().rfind("x.dxf:5", 0), 0u) << bad.error().ToString();
  auto value = ParseDxf("  0\nSECTION\n  2\nENTITIES\n  0\nLINE\n 10\nabc\n", "x.dxf");
  ASSERT_FALSE(value.ok());
  EXPECT_EQ(value.error().ToString().rfind("x.dxf:8", 0), 0u) << value.error().ToString();
  auto shortLine =
      ParseDxf("  0\nSECTION\n  2\nENTITIES\n  0\nLINE\n 10\n1\n 20\n2\n  0\nENDSEC\n", "x.dxf");
  ASSERT_FALSE(shortLine.ok());
  EXPECT_NE(shortLine.error().ToString().find("x.dxf:5"), std::string::npos);
  EXPECT_NE(shortLine.error().message().find("LINE needs 2 points"), std::string::npos);
  auto missing = ReadDxf((kDir / "no_such.dxf").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code(), ErrorCode::kIo);
  // a huge arc is refused before it is flattened
  auto huge =
      ParseDxf("  0\nSECTION\n  2\nENTITIES\n  0\nCIRCLE\n 10\n0\n 20\n0\n 40\n1e12\n  0\nENDSEC\n",
               "h.dxf", [] {
                 DxfReadOptions o;
                 o.fragments.fs = 0.01;
                 o.fragments.fa = 0.01;
                 return o;
               }());
  EXPECT_TRUE(huge.ok());  // $fa bounds it: 36000 segments
  auto unsupported =
      ParseDxf("  0\nSECTION\n  2\nENTITIES\n  0\nSPLINE\n  8\n0\n  0\nENDSEC\n", "s.dxf");
  ASSERT_TRUE(unsupported.ok());
  ASSERT_EQ(unsupported.value().warnings.size(), 1u);
  EXPECT_NE(unsupported.value().warnings[0].message().find("Unsupported DXF Entity 'SPLINE'"),
            std::string::npos);
}

TEST(DxfImport, AnglesThatWouldNeverWrapAreRefused) {
  // stop += 360 does not change 1e20: OpenSCAD's wrap-around loop would not end
  auto arc = ParseDxf(
      "  0\nSECTION\n  2\nENTITIES\n  0\nARC\n 10\n0\n 20\n0\n 40\n1\n 50\n1.0000000000000016e20\n"
      " 51\n1e20\n  0\nENDSEC\n",
      "a.dxf");
  ASSERT_FALSE(arc.ok());
  EXPECT_EQ(arc.error().ToString().rfind("a.dxf:5", 0), 0u) << arc.error().ToString();
}

TEST(SvgImport, HugeRoundStrokesStayBounded) {
  std::string points;
  for (int i = 0; i < 2000; ++i) points += std::to_string(i) + "," + std::to_string(i % 2) + " ";
  auto r =
      ParseSvg("<svg><polyline points='" + points +
                   "' stroke-width='1e9' stroke-linejoin='round' stroke-linecap='round'/></svg>",
               "wide.svg");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  std::size_t vertices = 0;
  for (const auto& shape : r.value().shapes) vertices += shape.VertexCount();
  EXPECT_GT(vertices, 0u);
  EXPECT_LT(vertices, 20'000'000u);
}

double SvgArea(const SvgImport& s) {
  double a = 0;
  for (const auto& r : s.shapes) a += EvenOddArea(r);
  return a;
}
kernel::AABB SvgBounds(const SvgImport& s) {
  kernel::AABB box;
  for (const auto& r : s.shapes) {
    const kernel::AABB b = kernel::Bounds(r);
    box.min = glm::min(box.min, b.min);
    box.max = glm::max(box.max, b.max);
  }
  return box;
}
SvgImport Svg(const std::string& file, SvgReadOptions o = {}) {
  auto r = ReadSvg((kDir / file).string(), o);
  EXPECT_TRUE(r.ok()) << r.error().ToString();
  return r.ok() ? r.value() : SvgImport{};
}

TEST(SvgImport, MatchesOpenScad) {
  for (const char* f : {"rect_circle.svg", "arc_path.svg", "group_transform.svg", "stroke_line.svg",
                        "curves.svg", "rounded_ellipse.svg", "skew_nested.svg"}) {
    SvgImport s = Svg(f);
    ExpectNear2D(f, SvgArea(s), SvgBounds(s));
  }
  SvgReadOptions centered;
  centered.center = true;
  SvgImport s = Svg("rect_circle.svg", centered);
  ExpectNear2D("rect_circle.svg:center", SvgArea(s), SvgBounds(s));
  SvgReadOptions dpi96;
  dpi96.dpi = 96;
  SvgImport d = Svg("skew_nested.svg", dpi96);
  ExpectNear2D("skew_nested.svg:dpi96", SvgArea(d), SvgBounds(d));
}

TEST(SvgImport, AnalyticAreas) {
  // rect 30 x 20 and a 40-point circle of radius 10, 1 user unit = 1 mm
  SvgImport s = Svg("rect_circle.svg");
  ASSERT_EQ(s.shapes.size(), 2u);
  EXPECT_NEAR(SvgArea(s), 600 + 0.5 * 40 * 100 * std::sin(2 * kPi / 40), 1e-9);
  // a half disc of radius 10 by an arc of 180 degrees: 14 segments, closed by the diameter
  EXPECT_NEAR(SvgArea(Svg("arc_path.svg")), 0.5 * 100 * 14 * std::sin(kPi / 14), 1e-9);
  // a 20 x 2 stroke of a butt-capped line
  EXPECT_NEAR(SvgArea(Svg("stroke_line.svg")), 40, 1e-6);
}

TEST(SvgImport, RoundTripsThroughItsWriter) {
  kernel::Region2 square;
  square.outlines = {{{0, 0}, {10, 0}, {10, 5}, {0, 5}}, {{2, 1}, {2, 3}, {4, 3}, {4, 1}}};
  auto back = ParseSvg(SvgText(square), "mem.svg", [] {
    SvgReadOptions o;
    o.center = true;  // OpenSCAD's import does not undo the export's page offset
    return o;
  }());
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  ASSERT_EQ(back.value().shapes.size(), 1u);
  EXPECT_NEAR(EvenOddArea(back.value().shapes[0]), 50 - 4, 1e-12);
  const kernel::AABB box = kernel::Bounds(back.value().shapes[0]);
  EXPECT_NEAR(box.max.x - box.min.x, 10, 1e-12);
  EXPECT_NEAR(box.max.y - box.min.y, 5, 1e-12);
}

TEST(SvgImport, LocatedErrors) {
  auto bad = ParseSvg("<svg>\n<rect width='1' height='1'>\n</svg>\n", "x.svg");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code(), ErrorCode::kParse);
  EXPECT_EQ(bad.error().ToString().rfind("x.svg:3", 0), 0u) << bad.error().ToString();
  auto missing = ReadSvg((kDir / "no_such.svg").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code(), ErrorCode::kIo);
  auto prefix = ParseSvg("<svg><rect xlink:href='#a' width='2' height='3'/></svg>", "p.svg");
  ASSERT_TRUE(prefix.ok()) << "an undeclared prefix is recovered from: "
                           << prefix.error().ToString();
  EXPECT_EQ(prefix.value().shapes.size(), 1u);
  auto defs = ParseSvg("<svg><defs><rect width='1' height='1'/></defs></svg>", "d.svg");
  ASSERT_TRUE(defs.ok());
  EXPECT_TRUE(defs.value().shapes.empty()) << "elements in <defs> are not drawn";
}

void ExpectSurface(const std::string& name, const std::string& file, bool center, bool invert) {
  static const auto expected = Expected();
  HeightmapReadOptions o;
  o.invert = invert;
  auto grid = ReadHeightmap((kDir / file).string(), o);
  ASSERT_TRUE(grid.ok()) << grid.error().ToString();
  auto mesh = tessellate::HeightmapMesh(grid.value(), center);
  ASSERT_TRUE(mesh.ok());
  const kernel::Mesh& m = mesh.value();
  EXPECT_TRUE(kernel::IsClosed(m)) << name;
  const Figures& f = expected.at(name);
  EXPECT_NEAR(kernel::SignedVolume(m), f.volume, 2e-6 * std::fabs(f.volume) + 1e-4) << name;
  kernel::AABB box;
  for (const auto& p : m.positions) {
    box.min = glm::min(box.min, p);
    box.max = glm::max(box.max, p);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(box.min[i], f.lo[i], 1e-4 * (1 + std::fabs(f.lo[i]))) << name;
    EXPECT_NEAR(box.max[i], f.hi[i], 1e-4 * (1 + std::fabs(f.hi[i]))) << name;
  }
  // OpenSCAD's vertices and the centre of the bottom fan
  EXPECT_EQ(static_cast<int>(m.positions.size()), f.vertices + 1) << name;
}

TEST(Surface, MatchesOpenScad) {
  ExpectSurface("ramp.dat", "ramp.dat", false, false);
  ExpectSurface("ramp.dat:center", "ramp.dat", true, false);
  ExpectSurface("grey.png", "grey.png", false, false);
  ExpectSurface("grey.png:invert", "grey.png", false, true);
}

TEST(Surface, RaggedRowsAndVolume) {
  auto grid = ReadHeightmap((kDir / "ragged.dat").string());
  ASSERT_TRUE(grid.ok());
  EXPECT_EQ(grid.value().rows, 3u);
  EXPECT_EQ(grid.value().columns, 4u);
  EXPECT_EQ(grid.value().base, 0.0) << "min(0, 5 - 1)";
  // cells: mean corner heights (missing entries 0) minus the base
  auto mesh = tessellate::HeightmapMesh(grid.value(), false);
  ASSERT_TRUE(mesh.ok());
  // rows [5 5 5 0], [5 5 0 0], [5 5 5 5]
  const double v = (5 + 5 + 5 + 5) / 4.0 + (5 + 5 + 5 + 0) / 4.0 + (5 + 0 + 0 + 0) / 4.0 +
                   (5 + 5 + 5 + 5) / 4.0 + (5 + 0 + 5 + 5) / 4.0 + (0 + 0 + 5 + 5) / 4.0;
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(mesh.value()), v);
  EXPECT_NEAR(v, Expected().at("ragged.dat").volume, 1e-9);
  auto bad = ParseHeightDat("1 2\n3 x\n", "b.dat");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().ToString().rfind("b.dat:2:3", 0), 0u) << bad.error().ToString();
}

// The scene language: import() and surface() resolve files beside the scene.
Result<Scene> SceneIn(const fs::path& dir, const std::string& text) {
  return ParseScene(text, (dir / "scene.scad").string());
}
const kernel::Region2* FindShape(const csg::NodePtr& n) {
  if (!n) return nullptr;
  if (const auto* leaf = std::get_if<csg::ShapeLeaf>(&n->kind())) return leaf->region.get();
  for (const csg::NodePtr& c : n->children())
    if (const kernel::Region2* r = FindShape(c)) return r;
  return nullptr;
}

TEST(Formats2dScene, ImportAndSurfaceInScenes) {
  auto surface = SceneIn(kDir, "surface(\"ramp.dat\", center = true);");
  ASSERT_TRUE(surface.ok()) << surface.error().ToString();
  auto model = csg::Evaluate(surface.value().root);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_TRUE(kernel::IsClosed(model.value().mesh));
  EXPECT_NEAR(kernel::SignedVolume(model.value().mesh), Expected().at("ramp.dat:center").volume,
              1e-9);
  auto layer = SceneIn(kDir, "import(\"layers.dxf\", layer = \"B\");");
  ASSERT_TRUE(layer.ok()) << layer.error().ToString();
  ASSERT_NE(FindShape(layer.value().root), nullptr);
  EXPECT_DOUBLE_EQ(EvenOddArea(*FindShape(layer.value().root)), 900.0);
  EXPECT_EQ(csg::DimensionOf(layer.value().root), csg::Dimension::k2);
  auto fn = SceneIn(kDir, "import(\"circle.dxf\", $fn = 36);");
  ASSERT_TRUE(fn.ok());
  ASSERT_NE(FindShape(fn.value().root), nullptr);
  EXPECT_EQ(FindShape(fn.value().root)->outlines.at(0).size(), 36u);
  auto svg = SceneIn(kDir, "import(file = \"rect_circle.svg\", center = true);");
  ASSERT_TRUE(svg.ok()) << svg.error().ToString();
  ASSERT_NE(FindShape(svg.value().root), nullptr);
  // The elements are united on Clipper's grid, which truncates coordinates toward zero: a
  // centred drawing loses up to 2^-16 of width along its whole outline (perimeter about 150
  // here, so up to 0.0023), which OpenSCAD's import of this file does not.
  EXPECT_NEAR(EvenOddArea(*FindShape(svg.value().root)),
              Expected().at("rect_circle.svg:center").volume, 150 * 0x1p-16);
}

TEST(Formats2dScene, BadFilesAreLocatedErrors) {
  const fs::path dir = fs::temp_directory_path() / "coons_formats2d_scene";
  fs::create_directories(dir);
  std::ofstream(dir / "bad.dat") << "1 2 3\n4 five 6\n";
  std::ofstream(dir / "bad.dxf") << "  0\nSECTION\n  2\nENTITIES\n  0\nLINE\n 10\nx\n";
  std::ofstream(dir / "bad.svg") << "<svg><rect></svg>";
  struct Case {
    const char* scene;
    std::string where;
  } cases[] = {
      {"surface(\"bad.dat\");", (dir / "bad.dat").string() + ":2:3: "},
      {"import(\"bad.dxf\");", (dir / "bad.dxf").string() + ":8: "},
      {"import(\"bad.svg\");", (dir / "bad.svg").string() + ":1"},
      {"\n  import(\"missing.dxf\");", (dir / "scene.scad").string() + ":2:10: "},
      {"surface(file = \"missing.png\");", (dir / "scene.scad").string() + ":1:9: "},
  };
  for (const Case& c : cases) {
    auto r = SceneIn(dir, c.scene);
    ASSERT_FALSE(r.ok()) << c.scene;
    EXPECT_EQ(r.error().ToString().rfind(c.where, 0), 0u)
        << c.scene << ": " << r.error().ToString();
  }
  fs::remove_all(dir);
}

TEST(Formats2dFuzz, ReadersNeverCrash) {
  std::vector<test::FuzzInput> seeds;
  for (const char* f : {"square_hole.dxf", "slot.dxf", "circle.dxf", "rect_circle.svg",
                        "arc_path.svg", "group_transform.svg", "stroke_line.svg", "ramp.dat"}) {
    std::ifstream in(kDir / f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    seeds.push_back({f, ss.str()});
  }
  test::Mutator mutator(15, seeds);
  for (int i = 0; i < 600; ++i) {
    const test::FuzzInput& seed = seeds[static_cast<std::size_t>(i) % seeds.size()];
    const std::string bytes = mutator.Mutate(seed.bytes, 1 << 16);
    const std::string ext = fs::path(seed.name).extension().string();
    if (ext == ".dxf") {
      DxfReadOptions o;
      o.maxSegments = 100000;
      auto r = ParseDxf(bytes, seed.name, o);
      if (!r.ok()) {
        EXPECT_TRUE(r.error().loc().has_value()) << r.error().ToString();
      } else {
        EXPECT_TRUE(kernel::IsFinite(r.value().region));
      }
    } else if (ext == ".svg") {
      auto r = ParseSvg(bytes, seed.name);
      if (r.ok()) {
        for (const auto& s : r.value().shapes) EXPECT_TRUE(kernel::IsFinite(s));
      }
    } else {
      auto r = ParseHeightDat(bytes, seed.name);
      if (r.ok()) {
        auto m = tessellate::HeightmapMesh(r.value(), false);
        ASSERT_TRUE(m.ok());
        if (!m.value().Empty()) {
          EXPECT_TRUE(kernel::IsClosed(m.value()));
        }
      }
    }
  }
}

}  // namespace
}  // namespace coons::io
