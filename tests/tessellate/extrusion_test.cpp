#include "coons/tessellate/extrusion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/shapes.h"

namespace coons::tessellate {
namespace {

using kernel::Mesh;
using kernel::Outline2;
using kernel::Region2;
using kernel::Vec2;
using kernel::Vec3;

// An OFF file OpenSCAD 2021.01 wrote for a scene of data/extrusion/scenes.tsv
// (make_refs.sh regenerates them): its vertices and its volume (faces fanned).
struct OffMesh {
  std::vector<Vec3> vertices;
  double volume = 0.0;
};
OffMesh ReadOff(const std::string& name) {
  std::ifstream in(std::string(COONS_SOURCE_DIR) + "/tests/tessellate/data/extrusion/" + name +
                   ".off");
  std::string magic;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> magic >> nv >> nf >> ne;
  OffMesh m;
  m.vertices.resize(nv);
  for (Vec3& p : m.vertices) in >> p.x >> p.y >> p.z;
  // OpenSCAD's caps of a partial rotate_extrude are rotated copies of the profile, a rounding
  // apart from the last ring: count such vertices once.
  std::vector<Vec3> distinct;
  for (const Vec3& p : m.vertices)
    if (std::find(distinct.begin(), distinct.end(), p) == distinct.end()) distinct.push_back(p);
  for (std::size_t f = 0; f < nf; ++f) {
    std::size_t k = 0;
    in >> k;
    std::vector<std::size_t> idx(k);
    for (std::size_t& i : idx) in >> i;
    for (std::size_t i = 1; i + 1 < k; ++i)
      m.volume +=
          glm::dot(m.vertices[idx[0]], glm::cross(m.vertices[idx[i]], m.vertices[idx[i + 1]])) /
          6.0;
  }
  if (!in) distinct.clear();
  m.vertices = std::move(distinct);
  return m;
}

// Same vertex count, and every vertex of each near one of the other (OpenSCAD prints 6
// significant digits).
void ExpectSameVertices(const Mesh& m, const std::vector<Vec3>& ref, double tol = 1e-4) {
  ASSERT_FALSE(ref.empty());
  EXPECT_EQ(m.VertexCount(), ref.size());
  auto nearest = [](const std::vector<Vec3>& set, const Vec3& p) {
    double best = INFINITY;
    for (const Vec3& q : set) best = std::min(best, glm::length(p - q));
    return best;
  };
  for (const Vec3& r : ref)
    EXPECT_LE(nearest(m.positions, r), tol)
        << "no vertex near (" << r.x << ", " << r.y << ", " << r.z << ")";
  for (const Vec3& p : m.positions)
    EXPECT_LE(nearest(ref, p), tol)
        << "OpenSCAD has no vertex near (" << p.x << ", " << p.y << ", " << p.z << ")";
}

void ExpectValid(const Mesh& m) {
  const kernel::MeshReport r = kernel::CheckMesh(m);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_GT(m.TriangleCount(), 0u);
}

Region2 Translated(Region2 r, double x, double y) {
  for (Outline2& o : r.outlines)
    for (Vec2& p : o) p += Vec2(x, y);
  return r;
}

// The region of `outer` with `hole` cut out (hole inside outer), sanitized by construction.
Region2 WithHole(Region2 outer, Region2 hole) {
  for (Outline2& o : hole.outlines) {
    std::reverse(o.begin(), o.end());
    outer.outlines.push_back(o);
  }
  return outer;
}

Fragments Fn(double fn) { return Fragments{fn, 12.0, 2.0}; }

// Regular n-gon of circumradius r: its area.
double NgonArea(int n, double r) { return 0.5 * n * r * r * std::sin(2 * kernel::kPi / n); }

struct Case {
  const char* name;  // data/extrusion/<name>.off, scene in scenes.tsv
  Mesh mesh;
};

Mesh Linear(const Region2& r, LinearExtrudeSpec s) {
  auto m = LinearExtrudeMesh(r, s);
  EXPECT_TRUE(m.ok()) << m.error().ToString();
  return m.ok() ? *m : Mesh{};
}
Mesh Rotate(const Region2& r, RotateExtrudeSpec s) {
  auto m = RotateExtrudeMesh(r, s);
  EXPECT_TRUE(m.ok()) << m.error().ToString();
  return m.ok() ? *m : Mesh{};
}

void ExpectLikeOpenScad(const char* name, const Mesh& m) {
  SCOPED_TRACE(name);
  const OffMesh ref = ReadOff(name);
  ExpectSameVertices(m, ref.vertices);
  ExpectValid(m);
  EXPECT_NEAR(kernel::SignedVolume(m), ref.volume, 1e-4 * std::fabs(ref.volume) + 1e-4);
}

TEST(LinearExtrude, PrismIsAreaTimesHeight) {
  LinearExtrudeSpec s;
  s.height = 5;
  const Mesh m = Linear(SquareRegion({10, 10}, true), s);
  ExpectLikeOpenScad("le_square", m);
  EXPECT_NEAR(kernel::SignedVolume(m), 500.0, 1e-9);
  EXPECT_EQ(m.TriangleCount(), 12u);
}

TEST(LinearExtrude, TwistWithSlicesMatchesOpenScad) {
  LinearExtrudeSpec s;
  s.height = 10;
  s.twist = 90;
  s.slices = 6;
  const Region2 r = Translated(SquareRegion({4, 3}, false), 2, 0);
  const Mesh m = Linear(r, s);
  ExpectLikeOpenScad("le_twist_slices", m);
  // Clockwise seen from above: the top is the profile turned by -90 degrees.
  const kernel::AABB box = kernel::Bounds(m);
  EXPECT_NEAR(box.min.y, -6.0, 1e-12);
  // The continuous twisted prism has volume A h (every section is the profile turned): the
  // slices' ruled quads tend to it as slices grow.
  double lastError = INFINITY;
  for (std::uint32_t n : {24u, 96u, 384u}) {
    s.slices = n;
    const Mesh fine = Linear(r, s);
    ExpectValid(fine);
    const double error = std::fabs(kernel::SignedVolume(fine) - 120.0);
    EXPECT_LT(error, lastError);
    lastError = error;
  }
  EXPECT_LT(lastError, 0.005 * 120);
}

TEST(LinearExtrude, SliceRuleIsOpenScads) {
  LinearExtrudeSpec s;
  s.height = 20;
  s.twist = 180;
  const Region2 bar = SquareRegion({6, 2}, true);
  // Defaults: min(ceil(180/12), ceil(helix length / 2)) = 15 slices; 4 (15 + 1) vertices.
  EXPECT_EQ(LinearExtrudeSlices(bar, s), 12u);
  ExpectLikeOpenScad("le_twist_auto", Linear(bar, s));
  // $fn = 16 over 120 degrees: ceil(120 / 360 * 16) = 6.
  LinearExtrudeSpec f;
  f.height = 20;
  f.twist = -120;
  f.fragments = Fn(16);
  const Region2 oct = Translated(CircleRegion(3, Fn(8)), 1, 0);
  EXPECT_EQ(LinearExtrudeSlices(oct, f), 6u);
  ExpectLikeOpenScad("le_twist_fn", Linear(oct, f));
  // No twist, uniform scale: one slice.
  LinearExtrudeSpec plain;
  plain.scale = Vec2(0.5);
  EXPECT_EQ(LinearExtrudeSlices(bar, plain), 1u);
}

TEST(LinearExtrude, ScaleZeroIsAnApex) {
  LinearExtrudeSpec s;
  s.height = 6;
  s.scale = Vec2(0.0);
  const Mesh m = Linear(CircleRegion(4, Fn(10)), s);
  ExpectLikeOpenScad("le_apex", m);
  EXPECT_NEAR(kernel::SignedVolume(m), NgonArea(10, 4) * 6 / 3, 1e-9);
}

TEST(LinearExtrude, EachOutlineHasItsOwnApex) {
  // Outer and hole cones meet at one point: one apex vertex each, so both stay manifold.
  LinearExtrudeSpec s;
  s.height = 5;
  s.twist = 90;
  s.scale = Vec2(0.0);
  const Region2 r = WithHole(SquareRegion({10, 10}, true), CircleRegion(2, Fn(8)));
  const Mesh m = Linear(r, s);
  ExpectValid(m);
  EXPECT_EQ(m.VertexCount(), 12u * LinearExtrudeSlices(r, s) + 2u);
  s.slices = 400;
  EXPECT_NEAR(kernel::SignedVolume(Linear(r, s)), (100 - NgonArea(8, 2)) * 5 / 3, 0.01 * 150);
}

TEST(LinearExtrude, TwistToAnApexMatchesOpenScad) {
  LinearExtrudeSpec s;
  s.height = 10;
  s.twist = 270;
  s.scale = Vec2(0.0);
  s.slices = 9;
  ExpectLikeOpenScad("le_twist_apex", Linear(SquareRegion({4, 4}, true), s));
}

TEST(LinearExtrude, FrustumVolume) {
  LinearExtrudeSpec s;
  s.height = 8;
  s.center = true;
  s.scale = Vec2(0.5);
  s.fragments = Fn(20);
  const Mesh m = Linear(CircleRegion(5, Fn(20)), s);
  ExpectLikeOpenScad("le_frustum", m);
  const double a1 = NgonArea(20, 5), a2 = a1 / 4;
  EXPECT_NEAR(kernel::SignedVolume(m), 8.0 / 3 * (a1 + a2 + std::sqrt(a1 * a2)), 1e-9);
  EXPECT_NEAR(kernel::Bounds(m).min.z, -4.0, 1e-12);
  EXPECT_NEAR(kernel::Bounds(m).max.z, 4.0, 1e-12);
}

TEST(LinearExtrude, NonUniformScale) {
  LinearExtrudeSpec s;
  s.height = 5;
  s.scale = Vec2(2, 0.5);
  const Mesh m = Linear(SquareRegion({2, 2}, true), s);
  ExpectLikeOpenScad("le_scale_xy", m);
  // Section area 4 (1 + t)(1 - t/2): its integral over the height.
  EXPECT_NEAR(kernel::SignedVolume(m), 4 * 5 * (1 + 0.25 - 1.0 / 6), 1e-9);
  // One axis to 0: a wedge whose top is a segment, 4 * 4 / 2.
  LinearExtrudeSpec w;
  w.height = 4;
  w.scale = Vec2(0, 1);
  const Mesh wedge = Linear(SquareRegion({2, 2}, true), w);
  ExpectLikeOpenScad("le_scale_x0", wedge);
  EXPECT_NEAR(kernel::SignedVolume(wedge), 8.0, 1e-9);
  // A circle folded onto a segment, with and without twist: the fold's two sides meet.
  LinearExtrudeSpec fold;
  fold.height = 3;
  fold.scale = Vec2(1.5, 0);
  ExpectValid(Linear(CircleRegion(2, Fn(17)), fold));
  fold.twist = 90;
  ExpectValid(Linear(Translated(CircleRegion(2, Fn(17)), 1, 0.5), fold));
}

TEST(LinearExtrude, ConicalTwistMatchesOpenScad) {
  LinearExtrudeSpec s;
  s.height = 12;
  s.twist = 200;
  s.scale = Vec2(0.4);
  ExpectLikeOpenScad("le_conical_twist", Linear(SquareRegion({5, 3}, true), s));
}

TEST(LinearExtrude, HolesAndSeveralOutlines) {
  LinearExtrudeSpec s;
  s.height = 3;
  s.twist = 45;
  s.slices = 3;
  const Region2 r = WithHole(SquareRegion({10, 10}, true), CircleRegion(3, Fn(12)));
  const Mesh m = Linear(r, s);
  ExpectLikeOpenScad("le_hole", m);
  s.slices = 300;
  EXPECT_NEAR(kernel::SignedVolume(Linear(r, s)), (100 - NgonArea(12, 3)) * 3, 0.005 * 219);
  LinearExtrudeSpec two;
  two.height = 2;
  Region2 both = Translated(SquareRegion({2, 2}, false), 5, 0);
  both.outlines.push_back(Translated(SquareRegion({1, 3}, false), -7, -1).outlines[0]);
  const Mesh m2 = Linear(both, two);
  ExpectLikeOpenScad("le_two", m2);
  EXPECT_NEAR(kernel::SignedVolume(m2), 14.0, 1e-9);
}

TEST(LinearExtrude, OutlinesTouchingAtAVertex) {
  // A hole touching the outer boundary at (5, 0), a square touching at (10, 10): each wedge at
  // the shared points gets its own vertices, so the solid is 2-manifold.
  Region2 r{{{{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}}}, true};
  r.outlines.push_back({{5, 0}, {3, 4}, {7, 4}});
  r.outlines.push_back({{10, 10}, {12, 10}, {12, 12}, {10, 12}});
  LinearExtrudeSpec s;
  s.height = 2;
  const Mesh m = Linear(r, s);
  ExpectValid(m);
  EXPECT_NEAR(kernel::SignedVolume(m), (100 - 8 + 4) * 2, 1e-9);
  s.twist = 30;
  s.scale = Vec2(0.5);
  ExpectValid(Linear(r, s));
  RotateExtrudeSpec rs;
  rs.angle = 120;
  rs.fragments = Fn(12);
  const Mesh t = Rotate(Translated(r, 1, 0), rs);
  ExpectValid(t);
  rs.angle = 360;
  ExpectValid(Rotate(Translated(r, 1, 0), rs));
}

TEST(LinearExtrude, DirectionShearsAndEmptyCases) {
  LinearExtrudeSpec s;
  s.height = 2;
  s.direction = glm::normalize(Vec3(1, 0, 1));
  const Mesh m = Linear(SquareRegion({1, 1}, false), s);
  ExpectValid(m);
  // A sheared prism: base area times the vertical height sqrt(2).
  EXPECT_NEAR(kernel::SignedVolume(m), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(kernel::Bounds(m).max.x, 1 + std::sqrt(2.0), 1e-12);
  LinearExtrudeSpec flat;
  flat.height = 0;
  EXPECT_TRUE(Linear(SquareRegion({1, 1}, false), flat).Empty());
  EXPECT_TRUE(Linear(Region2{{}, true}, LinearExtrudeSpec{}).Empty());
}

TEST(LinearExtrude, LimitsAreCheckedBeforeBuilding) {
  LinearExtrudeSpec s;
  s.slices = 1000000000;
  auto m = LinearExtrudeMesh(SquareRegion({1, 1}, false), s);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code(), ErrorCode::kLimitExceeded);
  s.slices = 100;
  m = LinearExtrudeMesh(SquareRegion({1, 1}, false), s, 500);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code(), ErrorCode::kLimitExceeded);
  // Twist with a huge $fn saturates instead of overflowing, then hits the limit.
  LinearExtrudeSpec f;
  f.twist = 3600;
  f.fragments = Fn(1e300);
  EXPECT_EQ(LinearExtrudeSlices(SquareRegion({1, 1}, false), f), 4294967295u);
  EXPECT_EQ(LinearExtrudeMesh(SquareRegion({1, 1}, false), f).error().code(),
            ErrorCode::kLimitExceeded);
}

TEST(LinearExtrude, ValidateNamesTheRule) {
  LinearExtrudeSpec s;
  s.height = -1;
  EXPECT_EQ(Validate(s).error().message(), "linear_extrude height must be >= 0 (got -1)");
  s.height = 1;
  s.scale = Vec2(-1, 1);
  EXPECT_EQ(Validate(s).error().code(), ErrorCode::kInvalidArgument);
  s.scale = Vec2(1);
  s.fragments.fs = 0;
  EXPECT_EQ(Validate(s).error().message(), "linear_extrude $fs must be > 0 (got 0)");
  RotateExtrudeSpec r;
  r.angle = 400;
  EXPECT_EQ(Validate(r).error().message(), "rotate_extrude angle must be in [-360, 360] (got 400)");
}

// Random star-shaped profiles with holes, random twist, scale and slices: every solid valid.
TEST(LinearExtrude, RandomProfilesGiveValidSolids) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 24; ++trial) {
    SCOPED_TRACE(trial);
    Outline2 star;
    const int n = 5 + trial * 3;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kernel::kPi * i / n, r = 4 + 4 * unit(rng);
      star.push_back({r * std::cos(a) + 1, r * std::sin(a)});
    }
    Region2 r{{star}, true};
    if (trial % 2) r = WithHole(r, Translated(CircleRegion(1 + unit(rng), Fn(5 + trial)), 1, 0));
    LinearExtrudeSpec s;
    s.height = 1 + 10 * unit(rng);
    s.twist = 720 * unit(rng) - 360;
    s.slices = 0;  // OpenSCAD's rule: at most 12 degrees a slice here
    s.scale = trial % 3 == 0 ? Vec2(0.0) : Vec2(0.2 + 2 * unit(rng), 0.2 + 2 * unit(rng));
    s.center = trial % 4 == 1;
    ExpectValid(Linear(r, s));
  }
}

// rotate_extrude of a polygon is n sin(angle / n) A xc (xc its centroid's distance from the
// axis): the flat quads of each fragment cut the circle by chords. Pappus' 2 pi xc A is the
// limit.
double RevolvedVolume(int n, double angleDeg, double area, double xc) {
  return n * std::sin(angleDeg / n * kernel::kPi / 180) * area * xc;
}

RotateExtrudeSpec Full(double fn) {
  RotateExtrudeSpec s;
  s.start = 180;  // OpenSCAD 2021.01 starts a full turn on the -x axis
  s.fragments = Fn(fn);
  return s;
}

TEST(RotateExtrude, TorusIsPappus) {
  const Mesh m = Rotate(Translated(CircleRegion(1, Fn(12)), 5, 0), Full(24));
  ExpectLikeOpenScad("re_torus", m);
  const double a = NgonArea(12, 1);
  EXPECT_NEAR(kernel::SignedVolume(m), RevolvedVolume(24, 360, a, 5), 1e-9);
  EXPECT_NEAR(kernel::SignedVolume(m), 2 * kernel::kPi * 5 * a, 0.012 * 2 * kernel::kPi * 5 * a);
  EXPECT_EQ(kernel::Genus(m), 1);
}

TEST(RotateExtrude, PartialAndNegativeAngles) {
  RotateExtrudeSpec s;
  s.angle = 90;
  s.fragments = Fn(16);
  const Mesh m = Rotate(Translated(SquareRegion({3, 2}, false), 2, 0), s);
  ExpectLikeOpenScad("re_partial", m);
  EXPECT_EQ(RotateExtrudeFragments(SquareRegion({5, 1}, false), s), 4u);
  EXPECT_NEAR(kernel::SignedVolume(m), RevolvedVolume(4, 90, 6, 3.5), 1e-9);
  RotateExtrudeSpec neg;
  neg.angle = -135;
  const Mesh n = Rotate(Translated(SquareRegion({2, 2}, false), 3, 1), neg);
  ExpectLikeOpenScad("re_negative", n);
  EXPECT_NEAR(kernel::SignedVolume(n), RevolvedVolume(6, 135, 4, 4), 1e-9);
  EXPECT_LT(kernel::Bounds(n).min.y, -4.0);  // swept clockwise
}

TEST(RotateExtrude, ProfileOnTheAxis) {
  const Mesh m = Rotate(SquareRegion({3, 4}, false), Full(20));
  ExpectLikeOpenScad("re_axis", m);
  EXPECT_NEAR(kernel::SignedVolume(m), RevolvedVolume(20, 360, 12, 1.5), 1e-9);
  RotateExtrudeSpec s;
  s.angle = 200;
  s.fragments = Fn(12);
  const Mesh p = Rotate(SquareRegion({3, 4}, false), s);
  ExpectLikeOpenScad("re_axis_partial", p);
  EXPECT_NEAR(kernel::SignedVolume(p), RevolvedVolume(6, 200, 12, 1.5), 1e-9);
  // A profile touching the axis at one vertex: two cones tip to tip, one vertex each.
  const Mesh t = Rotate(Translated(CircleRegion(1, Fn(4)), 1, 0), Full(8));
  ExpectValid(t);
  EXPECT_NEAR(kernel::SignedVolume(t), RevolvedVolume(8, 360, 2, 1), 1e-9);
  RotateExtrudeSpec q = Full(8);
  q.angle = 90;
  q.start = 0;
  ExpectValid(Rotate(Translated(CircleRegion(1, Fn(4)), 1, 0), q));
}

TEST(RotateExtrude, NegativeXIsTurnedAndMixedSignsFail) {
  const Mesh m = Rotate(Translated(CircleRegion(2, Fn(8)), -6, 0), Full(10));
  ExpectLikeOpenScad("re_negx", m);
  EXPECT_NEAR(kernel::SignedVolume(m), RevolvedVolume(10, 360, NgonArea(8, 2), 6), 1e-9);
  auto bad = RotateExtrudeMesh(Translated(SquareRegion({3, 3}, false), -1, 0), Full(10));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message(),
            "all points for rotate_extrude() must have the same X coordinate sign (range is "
            "-1.00 -> 2.00)");
}

TEST(RotateExtrude, HoleWithEndCaps) {
  RotateExtrudeSpec s;
  s.angle = 270;
  s.fragments = Fn(12);
  const Region2 r = Translated(WithHole(SquareRegion({4, 4}, true), CircleRegion(1, Fn(6))), 4, 0);
  const Mesh m = Rotate(r, s);
  ExpectLikeOpenScad("re_hole", m);
  EXPECT_NEAR(kernel::SignedVolume(m), RevolvedVolume(9, 270, 16 - NgonArea(6, 1), 4), 1e-9);
}

TEST(RotateExtrude, RandomProfilesGiveValidSolids) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 16; ++trial) {
    SCOPED_TRACE(trial);
    Outline2 star;
    const int n = 5 + trial * 2;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kernel::kPi * i / n, r = 2 + 2 * unit(rng);
      star.push_back({r * std::cos(a), r * std::sin(a)});
    }
    // Left of the axis on odd trials; touching it (at its leftmost or rightmost vertex) on
    // trials 0, 1, 4, 5, ...
    double minX = INFINITY, maxX = -INFINITY;
    for (const Vec2& p : star) {
      minX = std::min(minX, p.x);
      maxX = std::max(maxX, p.x);
    }
    const bool left = trial % 2 == 1, touch = trial % 4 < 2;
    const double shift = touch ? (left ? -maxX : -minX) : (left ? -5.0 : 5.0);
    Region2 r = Translated(Region2{{star}, true}, shift, 0);
    if (trial % 3 == 0 && !touch) r = WithHole(r, Translated(CircleRegion(1, Fn(6)), shift, 0));
    RotateExtrudeSpec s;
    s.angle = trial % 5 == 0 ? 360 : 720 * unit(rng) - 360;
    s.start = 360 * unit(rng);
    s.fragments = Fn(3 + trial);
    ExpectValid(Rotate(r, s));
  }
}

TEST(RotateExtrude, LimitsAndEmpty) {
  auto m = RotateExtrudeMesh(Translated(SquareRegion({1, 1}, false), 1, 0), Full(1e6), 1000);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code(), ErrorCode::kLimitExceeded);
  RotateExtrudeSpec zero;
  zero.angle = 0;
  EXPECT_TRUE(Rotate(SquareRegion({1, 1}, false), zero).Empty());
}

}  // namespace
}  // namespace coons::tessellate
