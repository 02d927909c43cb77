#include "bsp_boolean.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/transform.h"
#include "kernel/test_meshes.h"

namespace coons::csg {
namespace {

using kernel::BspPolygon;
using kernel::Mesh;
using kernel::MeshCheckOptions;
using kernel::MeshReport;
using kernel::Transform;
using kernel::Vec3;

Mesh BoxMesh(const Vec3& lo, const Vec3& hi) { return test::Box(lo, hi); }

Mesh SphereMesh(double r, int slices, int stacks, const Vec3& c = Vec3(0)) {
  return test::PoleSphere(r, slices, stacks, c);
}

double AreaOfSource(const Mesh& m, std::uint32_t id) {
  double a = 0;
  for (std::size_t t = 0; t < m.TriangleCount(); ++t)
    if (m.SourceId(t) == id) {
      const auto& tr = m.triangles[t];
      a += 0.5 * glm::length(glm::cross(m.positions[tr[1]] - m.positions[tr[0]],
                                        m.positions[tr[2]] - m.positions[tr[0]]));
    }
  return a;
}

Mesh Bool(const Mesh& a, const Mesh& b, BooleanOp op) {
  auto r = BspBoolean(a, b, op);
  EXPECT_TRUE(r.ok()) << r.error().message();
  return r.ok() ? std::move(r).value() : Mesh{};
}

void ExpectRel(double got, double want, double rel = 1e-9) {
  EXPECT_NEAR(got, want, rel * std::abs(want)) << "relative error " << (got - want) / want;
}

// The result is closed, 2-manifold, consistently oriented and outward.
void ExpectClosedSolid(const Mesh& m) {
  MeshCheckOptions o;
  o.selfIntersections = false;
  MeshReport r = CheckMesh(m, o);
  EXPECT_TRUE(r.Closed() && r.VertexManifold() && r.Oriented() && r.Outward()) << r.Summary();
}

TEST(BspBooleanTest, RejectsBadInput) {
  Mesh a = BoxMesh(Vec3(0), Vec3(1)), b = BoxMesh(Vec3(0.5), Vec3(2));
  Mesh nanB = b;
  nanB.positions[5].x = INFINITY;
  auto r = BspBoolean(a, nanB, BooleanOp::kUnion);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message().find("operand B vertex 5"), std::string::npos)
      << r.error().message();
  Mesh badA = a;
  badA.sourceIds = {1, 2};
  auto s = BspBoolean(badA, b, BooleanOp::kDifference);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("operand A"), std::string::npos);
  for (double eps : {0.0, -1.0, 0.5, std::nan("")}) {
    BspBooleanOptions o;
    o.planeEpsilon = eps;
    auto e = BspBoolean(a, b, BooleanOp::kIntersection, o);
    ASSERT_FALSE(e.ok());
    EXPECT_NE(e.error().message().find("planeEpsilon"), std::string::npos);
  }
}

TEST(BspBooleanTest, EmptyOperands) {
  Mesh a = BoxMesh(Vec3(0), Vec3(1));
  EXPECT_EQ(SignedVolume(Bool(a, Mesh{}, BooleanOp::kUnion)), 1.0);
  EXPECT_EQ(SignedVolume(Bool(Mesh{}, a, BooleanOp::kUnion)), 1.0);
  EXPECT_EQ(SignedVolume(Bool(a, Mesh{}, BooleanOp::kDifference)), 1.0);
  EXPECT_TRUE(Bool(Mesh{}, a, BooleanOp::kDifference).Empty());
  EXPECT_TRUE(Bool(a, Mesh{}, BooleanOp::kIntersection).Empty());
  EXPECT_TRUE(Bool(Mesh{}, a, BooleanOp::kIntersection).Empty());
  EXPECT_TRUE(Bool(Mesh{}, Mesh{}, BooleanOp::kUnion).Empty());
}

TEST(BspBooleanTest, OverlappingBoxesExactVolumesAreasAndSources) {
  Mesh a = BoxMesh(Vec3(0), Vec3(2));
  a.SetSourceId(1);
  Mesh b = BoxMesh(Vec3(1), Vec3(3));
  b.SetSourceId(2);
  Mesh u = Bool(a, b, BooleanOp::kUnion);
  Mesh d = Bool(a, b, BooleanOp::kDifference);
  Mesh i = Bool(a, b, BooleanOp::kIntersection);
  ExpectRel(SignedVolume(u), 15.0);
  ExpectRel(SignedVolume(d), 7.0);
  ExpectRel(SignedVolume(i), 1.0);
  for (const Mesh* m : {&u, &d, &i}) {
    ExpectClosedSolid(*m);
    MeshReport rep = CheckMesh(*m);
    EXPECT_TRUE(rep.Valid()) << rep.Summary();
    EXPECT_EQ(Genus(*m), 0);
    ASSERT_EQ(m->sourceIds.size(), m->triangles.size());
  }
  // Each box keeps the part of its surface outside the other (24 - 3); the difference has
  // A's outside part and B's inside part; the intersection is a unit cube, half from each.
  ExpectRel(AreaOfSource(u, 1), 21.0);
  ExpectRel(AreaOfSource(u, 2), 21.0);
  ExpectRel(AreaOfSource(d, 1), 21.0);
  ExpectRel(AreaOfSource(d, 2), 3.0);
  ExpectRel(AreaOfSource(i, 1), 3.0);
  ExpectRel(AreaOfSource(i, 2), 3.0);
}

TEST(BspBooleanTest, GenericAxisAlignedBoxesMatchAnalyticVolumes) {
  const Vec3 alo(0.1, -0.23, 0.37), ahi(1.71, 1.05, 1.9);
  const Vec3 blo(0.83, 0.41, -0.6), bhi(2.2, 1.77, 1.13);
  Mesh a = BoxMesh(alo, ahi), b = BoxMesh(blo, bhi);
  const Vec3 ea = ahi - alo, eb = bhi - blo;
  const Vec3 ei = glm::min(ahi, bhi) - glm::max(alo, blo);
  const double va = ea.x * ea.y * ea.z, vb = eb.x * eb.y * eb.z, vi = ei.x * ei.y * ei.z;
  ExpectRel(SignedVolume(Bool(a, b, BooleanOp::kUnion)), va + vb - vi);
  ExpectRel(SignedVolume(Bool(a, b, BooleanOp::kDifference)), va - vi);
  ExpectRel(SignedVolume(Bool(b, a, BooleanOp::kDifference)), vb - vi);
  ExpectRel(SignedVolume(Bool(a, b, BooleanOp::kIntersection)), vi);
  ExpectClosedSolid(Bool(a, b, BooleanOp::kUnion));
  ExpectClosedSolid(Bool(a, b, BooleanOp::kDifference));
}

TEST(BspBooleanTest, RotatedCubesSatisfyInclusionExclusion) {
  Mesh a = BoxMesh(Vec3(-1), Vec3(1));
  Mesh b = BoxMesh(Vec3(-1), Vec3(1))
               .Transformed(Transform::Translate(Vec3(0.61, 0.37, 0.23)) *
                            Transform::RotateEuler(Vec3(17, 29, 41)));
  const double va = SignedVolume(a), vb = SignedVolume(b);
  Mesh u = Bool(a, b, BooleanOp::kUnion);
  Mesh d = Bool(a, b, BooleanOp::kDifference);
  Mesh i = Bool(a, b, BooleanOp::kIntersection);
  const double vu = SignedVolume(u), vd = SignedVolume(d), vi = SignedVolume(i);
  EXPECT_GT(vi, 1.0);
  EXPECT_LT(vi, 8.0);
  ExpectRel(vu + vi, va + vb);
  ExpectRel(vd + vi, va);
  for (const Mesh* m : {&u, &d, &i}) ExpectClosedSolid(*m);
}

TEST(BspBooleanTest, TessellatedSpheres) {
  Mesh s = SphereMesh(1.0, 32, 16);
  s.SetSourceId(7);
  const double vs = SignedVolume(s);
  // A box around the sphere: the intersection is the polyhedral sphere itself, the
  // difference is the box minus it, the union is the box.
  Mesh box = BoxMesh(Vec3(-1.5, -1.6, -1.7), Vec3(1.8, 1.9, 2.0));
  box.SetSourceId(8);
  const double vb = SignedVolume(box);
  Mesh i = Bool(s, box, BooleanOp::kIntersection);
  ExpectRel(SignedVolume(i), vs);
  ExpectRel(AreaOfSource(i, 7), SurfaceArea(s));
  ExpectRel(SignedVolume(Bool(box, s, BooleanOp::kDifference)), vb - vs);
  ExpectRel(SignedVolume(Bool(box, s, BooleanOp::kUnion)), vb);
  ExpectClosedSolid(Bool(box, s, BooleanOp::kDifference));

  // Two generic overlapping spheres: inclusion-exclusion.
  Mesh t = SphereMesh(0.8, 24, 12)
               .Transformed(Transform::Translate(Vec3(0.9, 0.31, 0.17)) *
                            Transform::RotateEuler(Vec3(11, 23, 7)));
  t.SetSourceId(9);
  const double vt = SignedVolume(t);
  Mesh u = Bool(s, t, BooleanOp::kUnion);
  Mesh d = Bool(s, t, BooleanOp::kDifference);
  Mesh n = Bool(s, t, BooleanOp::kIntersection);
  const double vu = SignedVolume(u), vd = SignedVolume(d), vn = SignedVolume(n);
  EXPECT_GT(vn, 0.1);
  ExpectRel(vu + vn, vs + vt);
  ExpectRel(vd + vn, vs);
  for (const Mesh* m : {&u, &d, &n}) {
    ExpectClosedSolid(*m);
    MeshReport full = CheckMesh(*m);
    EXPECT_EQ(full.selfIntersectionCount, 0u) << full.Summary();
    EXPECT_EQ(full.degenerateCount, 0u) << full.Summary();
    for (std::size_t k = 0; k < m->TriangleCount(); ++k) {
      ASSERT_TRUE(m->SourceId(k) == 7 || m->SourceId(k) == 9) << m->SourceId(k);
    }
  }
  // Area bookkeeping: the union and the intersection partition both surfaces.
  ExpectRel(AreaOfSource(u, 7) + AreaOfSource(n, 7), SurfaceArea(s));
  ExpectRel(AreaOfSource(u, 9) + AreaOfSource(n, 9), SurfaceArea(t));
}

TEST(BspBooleanTest, CoplanarFacesAreResolved) {
  // Not generic: shared face planes, touching faces, identical operands, a flush face.
  struct Case {
    Vec3 alo, ahi, blo, bhi;
    double vu, vd, vi;
  };
  const Case cases[] = {
      {Vec3(0), Vec3(2), Vec3(1, 0, 0), Vec3(3, 2, 2), 12, 4, 4},
      {Vec3(0), Vec3(2), Vec3(2, 0, 0), Vec3(4, 2, 2), 16, 8, 0},
      {Vec3(0), Vec3(2), Vec3(0), Vec3(2), 8, 0, 8},
      {Vec3(0), Vec3(2), Vec3(0.5, 0.5, 0.5), Vec3(1.5, 1.5, 2), 8, 6.5, 1.5},
  };
  for (const Case& c : cases) {
    Mesh a = BoxMesh(c.alo, c.ahi), b = BoxMesh(c.blo, c.bhi);
    const BooleanOp ops[3] = {BooleanOp::kUnion, BooleanOp::kDifference, BooleanOp::kIntersection};
    const double want[3] = {c.vu, c.vd, c.vi};
    for (int k = 0; k < 3; ++k) {
      Mesh m = Bool(a, b, ops[k]);
      if (want[k] == 0.0) {
        EXPECT_TRUE(m.Empty()) << ToString(ops[k]) << " has " << m.TriangleCount();
        continue;
      }
      EXPECT_NEAR(SignedVolume(m), want[k], 1e-12) << ToString(ops[k]);
      MeshReport r = CheckMesh(m);
      EXPECT_TRUE(r.Valid()) << ToString(ops[k]) << ": " << r.Summary();
    }
  }
}

TEST(BspBooleanTest, BoundsShortcutChangesNothing) {
  Mesh s = SphereMesh(1.0, 24, 12);
  Mesh t = SphereMesh(0.6, 16, 8, Vec3(0.9, 0.3, 0.2));
  Mesh box = BoxMesh(Vec3(0.5, -0.2, -0.3), Vec3(2.5, 0.4, 0.35));
  BspBooleanOptions plain;
  plain.useBounds = false;
  for (const Mesh* other : {&t, &box})
    for (BooleanOp op : {BooleanOp::kUnion, BooleanOp::kDifference, BooleanOp::kIntersection}) {
      auto fast = BspBoolean(s, *other, op);
      auto slow = BspBoolean(s, *other, op, plain);
      ASSERT_TRUE(fast.ok() && slow.ok());
      EXPECT_EQ(fast->positions, slow->positions) << ToString(op);
      EXPECT_EQ(fast->triangles, slow->triangles) << ToString(op);
      EXPECT_EQ(fast->sourceIds, slow->sourceIds) << ToString(op);
    }
}

TEST(BspBooleanTest, ScoredSplitPlanesGiveTheSameSolids) {
  Mesh s = SphereMesh(1.0, 24, 12);
  Mesh t = SphereMesh(0.7, 20, 10, Vec3(0.6, 0.35, -0.2));
  BspBooleanOptions scored;
  scored.splitCandidates = 12;
  for (BooleanOp op : {BooleanOp::kUnion, BooleanOp::kDifference, BooleanOp::kIntersection}) {
    auto a = BspBoolean(s, t, op);
    auto b = BspBoolean(s, t, op, scored);
    ASSERT_TRUE(a.ok() && b.ok());
    ExpectRel(SignedVolume(*b), SignedVolume(*a), 1e-12);
    ExpectRel(SurfaceArea(*b), SurfaceArea(*a), 1e-12);
    ExpectClosedSolid(*b);
  }
  scored.splitCandidates = 0;
  auto e = BspBoolean(s, t, BooleanOp::kUnion, scored);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message().find("splitCandidates (0)"), std::string::npos);
}

// Minimal OBJ reader for the shared test meshes (v and f lines; polygons fanned).
Mesh ReadObj(const std::string& path) { return test::ReadSimpleObj(path); }

TEST(BspBooleanTest, NonConvexSharedMesh) {
  const std::string path = std::string(COONS_SHARED_DIR) + "/data/meshes/spot_triangulated.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  Mesh a = ReadObj(path);
  a.SetSourceId(1);
  Mesh b = a.Transformed(Transform::Translate(Vec3(0.13, 0.07, 0.05)) *
                         Transform::RotateEuler(Vec3(7, 11, 13)));
  b.SetSourceId(2);
  const double va = SignedVolume(a), vb = SignedVolume(b);
  BspBooleanOptions o;
  o.splitCandidates = 8;
  auto u = BspBoolean(a, b, BooleanOp::kUnion, o);
  auto d = BspBoolean(a, b, BooleanOp::kDifference, o);
  auto i = BspBoolean(a, b, BooleanOp::kIntersection, o);
  ASSERT_TRUE(u.ok() && d.ok() && i.ok());
  EXPECT_GT(SignedVolume(*i), 0.5 * va);
  ExpectRel(SignedVolume(*u) + SignedVolume(*i), va + vb);
  ExpectRel(SignedVolume(*d) + SignedVolume(*i), va);
  for (const Mesh* m : {&*u, &*d, &*i}) ExpectClosedSolid(*m);
  ExpectRel(AreaOfSource(*u, 1) + AreaOfSource(*i, 1), SurfaceArea(a));
}

TEST(BspBooleanTest, Deterministic) {
  Mesh s = SphereMesh(1.0, 20, 10);
  Mesh t = SphereMesh(0.7, 16, 8, Vec3(0.6, 0.2, 0.1));
  Mesh r1 = Bool(s, t, BooleanOp::kDifference);
  Mesh r2 = Bool(s, t, BooleanOp::kDifference);
  EXPECT_EQ(r1.positions, r2.positions);
  EXPECT_EQ(r1.triangles, r2.triangles);
  EXPECT_EQ(r1.sourceIds, r2.sourceIds);
}

TEST(BspBooleanTest, PolygonsToMeshRemovesTJunctions) {
  // A unit square on top of two half squares: the top's edge has the halves' shared corner
  // in its middle. After fixing, the edge is split and the pentagon fans around its centroid.
  std::vector<BspPolygon> ps(3);
  ps[0].vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  ps[1].vertices = {Vec3(0, 1, 0), Vec3(0.5, 1, 0), Vec3(0.5, 2, 0), Vec3(0, 2, 0)};
  ps[2].vertices = {Vec3(0.5, 1, 0), Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(0.5, 2, 0)};
  for (auto& p : ps) p.plane = {Vec3(0, 0, 1), 0.0};
  Mesh fixed = PolygonsToMesh(ps, 1e-9, true);
  Mesh raw = PolygonsToMesh(ps, 1e-9, false);
  EXPECT_EQ(raw.TriangleCount(), 6u);
  EXPECT_EQ(fixed.TriangleCount(), 9u);  // the pentagon is fanned around its centroid
  EXPECT_NEAR(SurfaceArea(fixed), 2.0, 1e-15);
  // With the fix the only boundary is the outline (7 edges); without, the T adds 3.
  EXPECT_EQ(CheckMesh(fixed).boundaryEdgeCount, 7u);
  EXPECT_EQ(CheckMesh(raw).boundaryEdgeCount, 10u);
  EXPECT_EQ(CheckMesh(fixed).degenerateCount, 0u);
}

}  // namespace
}  // namespace coons::csg
