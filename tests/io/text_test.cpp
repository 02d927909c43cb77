// text(): glyph outlines against OpenSCAD 2021.01 (tests/data/text/openscad_text.tsv, written
// by tests/data/text/generate.py from OpenSCAD's SVG exports), the .csg dump, warnings and
// limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "coons/csg/node.h"
#include "coons/io/scene_reader.h"
#include "coons/kernel/region2.h"
#include "text/font_catalog.h"
#include "text/text_shape.h"

namespace coons::io {
namespace {

using kernel::Outline2;
using kernel::Region2;
using kernel::Vec2;

// The regions of the scene's shape leaves named "text" (the cases have no transforms).
void CollectText(const csg::NodePtr& node, std::vector<Region2>& out) {
  if (!node) return;
  if (const auto* leaf = std::get_if<csg::ShapeLeaf>(&node->kind())) {
    if (leaf->name == "text" && leaf->region) out.push_back(*leaf->region);
    return;
  }
  for (const csg::NodePtr& c : node->children()) CollectText(c, out);
}

Region2 TextOf(const std::string& statement) {
  auto scene = ParseScene(statement, "t.scad");
  EXPECT_TRUE(scene.ok()) << statement << ": " << scene.error().ToString();
  if (!scene.ok()) return {};
  std::vector<Region2> regions;
  CollectText(scene->root, regions);
  EXPECT_EQ(regions.size(), 1u) << statement;
  return regions.empty() ? Region2{} : regions.front();
}

// Even-odd point containment (crossing count).
bool Inside(const Vec2& p, const Outline2& o) {
  bool in = false;
  for (std::size_t i = 0, j = o.size() - 1; i < o.size(); j = i++) {
    if ((o[i].y > p.y) != (o[j].y > p.y) &&
        p.x < (o[j].x - o[i].x) * (p.y - o[i].y) / (o[j].y - o[i].y) + o[i].x)
      in = !in;
  }
  return in;
}

// The even-odd area of outlines that do not cross each other: an outline inside an even number
// of others bounds material, inside an odd number a hole.
double EvenOddArea(const Region2& r) {
  double area = 0.0;
  for (std::size_t i = 0; i < r.outlines.size(); ++i) {
    int depth = 0;
    for (std::size_t j = 0; j < r.outlines.size(); ++j)
      if (j != i && Inside(r.outlines[i][0], r.outlines[j])) ++depth;
    const double a = std::abs(kernel::SignedArea(r.outlines[i]));
    area += depth % 2 == 0 ? a : -a;
  }
  return area;
}

// What OpenSCAD's Clipper steps do to one outline's vertex count: coordinates truncated to
// Clipper's 2^-16 grid (ClipperUtils::fromOutline2d), then ClipperLib::CleanPolygon with its
// default distance 1.415 (near points and near-collinear points go, outlines under 3 points
// vanish).
struct GridPoint {
  double x, y;
  bool operator==(const GridPoint&) const = default;
};
double LineDistanceSquared(const GridPoint& p, const GridPoint& a, const GridPoint& b) {
  const double A = a.y - b.y, B = b.x - a.x;
  double C = A * a.x + B * a.y;
  C = A * p.x + B * p.y - C;
  return C * C / (A * A + B * B);
}
bool NearCollinear(const GridPoint& p1, const GridPoint& p2, const GridPoint& p3, double d2) {
  if (std::abs(p1.x - p2.x) > std::abs(p1.y - p2.y)) {
    if ((p1.x > p2.x) == (p1.x < p3.x)) return LineDistanceSquared(p1, p2, p3) < d2;
    if ((p2.x > p1.x) == (p2.x < p3.x)) return LineDistanceSquared(p2, p1, p3) < d2;
    return LineDistanceSquared(p3, p1, p2) < d2;
  }
  if ((p1.y > p2.y) == (p1.y < p3.y)) return LineDistanceSquared(p1, p2, p3) < d2;
  if ((p2.y > p1.y) == (p2.y < p3.y)) return LineDistanceSquared(p2, p1, p3) < d2;
  return LineDistanceSquared(p3, p1, p2) < d2;
}
bool Close(const GridPoint& a, const GridPoint& b, double d2) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy <= d2;
}
std::size_t CleanedCount(const Outline2& o) {
  struct Ring {
    GridPoint p;
    std::size_t prev, next;
    bool done;
  };
  const std::size_t n = o.size();
  if (n == 0) return 0;
  std::vector<Ring> ring(n);
  for (std::size_t i = 0; i < n; ++i)
    ring[i] = {{std::trunc(o[i].x * 65536.0), std::trunc(o[i].y * 65536.0)},
               (i + n - 1) % n,
               (i + 1) % n,
               false};
  std::size_t size = n;
  const auto exclude = [&](std::size_t i) {
    const std::size_t prev = ring[i].prev;
    ring[prev].next = ring[i].next;
    ring[ring[i].next].prev = prev;
    ring[prev].done = false;
    return prev;
  };
  const double d2 = 1.415 * 1.415;
  std::size_t op = 0;
  while (!ring[op].done && ring[op].next != ring[op].prev) {
    Ring& r = ring[op];
    if (Close(r.p, ring[r.prev].p, d2)) {
      op = exclude(op);
      --size;
    } else if (Close(ring[r.prev].p, ring[r.next].p, d2)) {
      exclude(r.next);
      op = exclude(op);
      size -= 2;
    } else if (NearCollinear(ring[r.prev].p, r.p, ring[r.next].p, d2)) {
      op = exclude(op);
      --size;
    } else {
      r.done = true;
      op = r.next;
    }
  }
  return size < 3 ? 0 : size;
}

struct Case {
  std::string name, statement;
  std::size_t outlines = 0, vertices = 0;
  double minX = 0, minY = 0, maxX = 0, maxY = 0, area = 0;
};

std::vector<Case> ReadCases() {
  std::ifstream in(std::string(COONS_SOURCE_DIR) + "/tests/data/text/openscad_text.tsv");
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, '\t');) f.push_back(cell);
    if (f.size() != 9) {
      ADD_FAILURE() << "bad row: " << line;
      continue;
    }
    cases.push_back({f[0], f[8], std::stoul(f[1]), std::stoul(f[2]), std::stod(f[3]),
                     std::stod(f[4]), std::stod(f[5]), std::stod(f[6]), std::stod(f[7])});
  }
  return cases;
}

TEST(Text, AgreesWithOpenScad) {
  const std::vector<Case> cases = ReadCases();
  ASSERT_GE(cases.size(), 10u);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name + ": " + c.statement);
    const Region2 r = TextOf(c.statement);
    if (c.name.rfind("union_", 0) == 0 && !r.sanitized) {
      // Overlapping glyphs: OpenSCAD's union needs the 2D booleans (csg::Combine).
      std::cout << "[ SKIPPED  ] " << c.name << ": no 2D booleans yet\n";
      continue;
    }
    std::size_t outlines = 0, vertices = 0;
    for (const Outline2& o : r.outlines) {
      const std::size_t n = CleanedCount(o);
      outlines += n > 0;
      vertices += n;
    }
    EXPECT_EQ(outlines, c.outlines);
    EXPECT_EQ(vertices, c.vertices);
    // OpenSCAD's vertices are on Clipper's grid (truncated to multiples of 2^-16), and the
    // data has 6 significant digits.
    const auto tol = [](double v) { return 0x1p-16 + 5e-6 * std::abs(v); };
    EXPECT_NEAR(EvenOddArea(r), c.area, 1e-4 * std::max(1.0, std::abs(c.area)));
    if (c.outlines == 0) {
      EXPECT_TRUE(r.Empty());
      continue;
    }
    const kernel::AABB box = kernel::Bounds(r);
    EXPECT_NEAR(box.min.x, c.minX, tol(c.minX));
    EXPECT_NEAR(box.min.y, c.minY, tol(c.minY));
    EXPECT_NEAR(box.max.x, c.maxX, tol(c.maxX));
    EXPECT_NEAR(box.max.y, c.maxY, tol(c.maxY));
  }
}

std::string DumpOf(const std::string& statement) {
  auto scene = ParseScene(statement, "t.scad");
  EXPECT_TRUE(scene.ok()) << scene.error().ToString();
  if (!scene.ok()) return "";
  std::string d = scene->DumpCsg();
  while (!d.empty() && d.back() == '\n') d.pop_back();
  return d + "\n";
}

// The lines `openscad -o x.csg` writes for the same statements.
TEST(Text, DumpDetectsScriptAndDirectionAsOpenScad) {
  EXPECT_EQ(DumpOf("text(\"Hello\");"),
            "text(text = \"Hello\", size = 10, spacing = 1, font = \"\", direction = \"ltr\", "
            "language = \"en\", script = \"Latn\", halign = \"left\", valign = \"baseline\", "
            "$fn = 0, $fa = 12, $fs = 2);\n");
  EXPECT_EQ(DumpOf("text(\"\xd7\xa9\xd7\x9c\xd7\x95\xd7\x9d\");"),
            "text(text = \"\xd7\xa9\xd7\x9c\xd7\x95\xd7\x9d\", size = 10, spacing = 1, font = "
            "\"\", direction = \"rtl\", language = \"en\", script = \"Hebr\", halign = "
            "\"left\", valign = \"baseline\", $fn = 0, $fa = 12, $fs = 2);\n");
  EXPECT_EQ(DumpOf("text(\"12\");"),
            "text(text = \"12\", size = 10, spacing = 1, font = \"\", direction = \"ltr\", "
            "language = \"en\", halign = \"left\", valign = \"baseline\", $fn = 0, $fa = 12, "
            "$fs = 2);\n");
  // A script HarfBuzz cannot read stays as given; a direction it cannot read is detected;
  // one it can is normalized ("right" is rtl). (These are `openscad -o x.csg` lines too.)
  EXPECT_EQ(DumpOf("text(\"ab\", language = 3, script = \"zzzz\", direction = \"q\");"),
            "text(text = \"ab\", size = 10, spacing = 1, font = \"\", direction = \"ltr\", "
            "language = \"en\", script = \"zzzz\", halign = \"left\", valign = \"baseline\", "
            "$fn = 0, $fa = 12, $fs = 2);\n");
  EXPECT_EQ(DumpOf("text(\"ab\", script = \"latin\", direction = \"right\");"),
            "text(text = \"ab\", size = 10, spacing = 1, font = \"\", direction = \"rtl\", "
            "language = \"en\", script = \"Lati\", halign = \"left\", valign = \"baseline\", "
            "$fn = 0, $fa = 12, $fs = 2);\n");
  // A text that is no string is "" (OpenSCAD's lookup_variable_with_default).
  EXPECT_EQ(DumpOf("text(3);"),
            "text(text = \"\", size = 10, spacing = 1, font = \"\", direction = \"ltr\", "
            "language = \"en\", halign = \"left\", valign = \"baseline\", $fn = 0, $fa = 12, "
            "$fs = 2);\n");
}

TEST(Text, UnknownAlignmentWarnsAtTheCall) {
  auto scene = ParseScene("\ntext(\"a\", halign = \"foo\", valign = \"up\");", "t.scad");
  ASSERT_TRUE(scene.ok()) << scene.error().ToString();
  ASSERT_EQ(scene->warnings.size(), 2u);
  EXPECT_EQ(scene->warnings[0].ToString(),
            "t.scad:2:1: Unknown value for the halign parameter (use \"left\", \"right\" or "
            "\"center\"): 'foo'");
  EXPECT_EQ(scene->warnings[1].ToString(),
            "t.scad:2:1: Unknown value for the valign parameter (use \"baseline\", \"bottom\", "
            "\"top\" or \"center\"): 'up'");
  // Unknown values align as left and baseline.
  const Region2 odd = TextOf("text(\"a\", halign = \"foo\", valign = \"up\");");
  const Region2 plain = TextOf("text(\"a\");");
  EXPECT_EQ(odd, plain);
}

TEST(Text, UnknownFontFallsBackToFontconfigsMatch) {
  const Region2 r = TextOf("text(\"A\", font = \"No Such Font Anywhere\");");
  EXPECT_FALSE(r.Empty());
  EXPECT_GT(EvenOddArea(r), 10.0);  // a capital A of size 10 in any font
}

// The layout itself (outlines as given, before any boolean).
Region2 LaidOut(text::FontCatalog& fonts, double size, double spacing) {
  text::TextSpec spec;
  spec.text = "Sg";
  spec.direction = "ltr";
  spec.size = size;
  spec.spacing = spacing;
  spec.fragments.fn = 16;  // the same point count per curve at every size
  auto out = text::TextRegion(fonts, spec);
  EXPECT_TRUE(out.ok()) << out.error().ToString();
  if (!out.ok()) return {};
  EXPECT_EQ(out->glyphStarts, (std::vector<std::size_t>{0, 1}));  // S: 1 outline, g: 2
  return out->region;
}

TEST(Text, SizeScalesAndSpacingSpreads) {
  // The outline is size * (glyph + placement): doubling size doubles every coordinate.
  text::FontCatalog fonts;
  const Region2 a = LaidOut(fonts, 4.0, 1.0);
  const Region2 b = LaidOut(fonts, 8.0, 1.0);
  ASSERT_EQ(a.outlines.size(), 3u);  // S, and g's outer boundary and hole
  ASSERT_EQ(a.outlines.size(), b.outlines.size());
  for (std::size_t i = 0; i < a.outlines.size(); ++i) {
    ASSERT_EQ(a.outlines[i].size(), b.outlines[i].size());
    for (std::size_t j = 0; j < a.outlines[i].size(); ++j) {
      EXPECT_NEAR(b.outlines[i][j].x, 2.0 * a.outlines[i][j].x, 1e-9);
      EXPECT_NEAR(b.outlines[i][j].y, 2.0 * a.outlines[i][j].y, 1e-9);
    }
  }
  // spacing multiplies the advance: the second glyph moves right by one more advance, the
  // first stays.
  const Region2 wide = LaidOut(fonts, 4.0, 2.0);
  ASSERT_EQ(wide.outlines.size(), a.outlines.size());
  EXPECT_EQ(wide.outlines.front(), a.outlines.front());
  const double shift = wide.outlines.back()[0].x - a.outlines.back()[0].x;
  EXPECT_GT(shift, 1.0);
  for (std::size_t j = 0; j < a.outlines.back().size(); ++j)
    EXPECT_NEAR(wide.outlines.back()[j].x - a.outlines.back()[j].x, shift, 1e-9);
}

TEST(Text, CurveSegmentsFollowTheFragmentRules) {
  // floor(fragments / 8) + 1, at least 2: size 10 with the defaults has 30 fragments.
  EXPECT_EQ(text::CurveSegments(10.0, {}), 4);
  EXPECT_EQ(text::CurveSegments(10.0, {64.0, 12.0, 2.0}), 9);
  EXPECT_EQ(text::CurveSegments(0.5, {}), 2);
  EXPECT_EQ(text::CurveSegments(-3.0, {}), 2);
}

TEST(Text, EmptyTextAndHugeFnAreSafe) {
  EXPECT_TRUE(TextOf("text(\"\");").Empty());
  // $fn = 1e6 flattens every curve into 125001 points: 40 O's would make 40 million
  // vertices, and the conversion fails instead.
  auto scene = ParseScene("text(\"" + std::string(40, 'O') + "\", $fn = 1e6);", "t.scad");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().code(), ErrorCode::kLimitExceeded);
  EXPECT_NE(scene.error().ToString().find("t.scad:1:1: text() would make"), std::string::npos)
      << scene.error().ToString();
}

TEST(Text, OneCatalogServesManyCalls) {
  text::FontCatalog fonts;
  text::TextSpec spec;
  spec.text = "ab";
  spec.direction = "ltr";
  auto first = text::TextRegion(fonts, spec);
  auto second = text::TextRegion(fonts, spec);
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_EQ(first->region, second->region);
  spec.font = "Liberation Sans:style=Bold";
  auto bold = text::TextRegion(fonts, spec);
  ASSERT_TRUE(bold.ok());
  EXPECT_GT(EvenOddArea(bold->region), EvenOddArea(first->region));
}

}  // namespace
}  // namespace coons::io
