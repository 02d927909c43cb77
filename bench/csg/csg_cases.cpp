#include "csg_cases.h"

#include <cmath>
#include <memory>

#include "coons/io/mesh_readers.h"
#include "coons/kernel/error.h"
#include "coons/tessellate/primitives.h"
#include "csg/menger_sponge.h"

namespace coons::bench {
namespace {

using kernel::Mesh;
using kernel::Vec3;
using MeshPtr = std::shared_ptr<const Mesh>;

// Rounds every coordinate to float32, as manifold-bench.mjs does when it hands a
// Float32Array to manifold's Mesh constructor.
void RoundToFloat(Mesh& m) {
  for (Vec3& p : m.positions)
    p = Vec3(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
}

// manifold's Manifold.sphere(1, N) as written by export-inputs.mjs. The file holds float32
// values printed with 9 digits; rounding the parsed double to float recovers the float32 value
// exactly.
Result<MeshPtr> ManifoldSphere(const std::string& dir, int n) {
  const std::string path = dir + "/manifold_sphere_" + std::to_string(n) + ".obj";
  Result<Mesh> m = io::ReadObj(path);
  if (!m.ok()) {
    return MakeError(ErrorCode::kIo, "cannot read manifold's exported sphere " + path +
                                         " (run `node export-inputs.mjs` in the peers copy): " +
                                         m.error().message());
  }
  RoundToFloat(*m);
  return std::make_shared<const Mesh>(std::move(m).value());
}

// OpenSCAD-style UV sphere ($fn = n) centred at c, rounded to float32 after translation (the
// order of cases.mjs uvSphere() followed by Float32Array.from).
Result<MeshPtr> UvSphereFloat32(double radius, int n, const Vec3& c) {
  tessellate::SphereSpec spec;
  spec.radius = radius;
  spec.fragments.fn = n;
  COONS_ASSIGN_OR_RETURN(Mesh m, tessellate::SphereMesh(spec));
  for (Vec3& p : m.positions) p = c + p;
  RoundToFloat(m);
  return std::make_shared<const Mesh>(std::move(m));
}

csg::NodePtr Leaf(MeshPtr m, const std::string& name) { return csg::FromMesh(std::move(m), name); }

csg::NodePtr Boolean(const std::string& op, std::vector<csg::NodePtr> children) {
  return op == "union" ? csg::Union(std::move(children)) : csg::Difference(std::move(children));
}

void AddSphereCases(std::vector<CsgCase>& out) {
  for (int n : {64, 128, 256, 512}) {
    for (const std::string op : {"union", "difference"}) {
      CsgCase c;
      c.name = "sphere_" + op + "_" + std::to_string(n);
      c.route = "exported";
      c.params = {{"circularSegments", n}, {"radius", 1}, {"offset", {0.5, 0, 0}}};
      c.build = [n, op](const std::string& dir) -> Result<BuiltCase> {
        COONS_ASSIGN_OR_RETURN(MeshPtr s, ManifoldSphere(dir, n));
        BuiltCase b;
        b.root = Boolean(op, {Leaf(s, "manifold_sphere"),
                              csg::Translate(Vec3(0.5, 0, 0), {Leaf(s, "manifold_sphere")})});
        b.inputTris = {s->TriangleCount(), s->TriangleCount()};
        return b;
      };
      out.push_back(std::move(c));
    }
  }
  for (int n : {64, 128}) {
    for (const std::string op : {"union", "difference"}) {
      CsgCase c;
      c.name = "sphere_" + op + "_uv_" + std::to_string(n);
      c.route = "uv-float32";
      c.params = {{"uvSphereFragments", n}, {"radius", 1}, {"offset", {0.5, 0, 0}}};
      c.build = [n, op](const std::string&) -> Result<BuiltCase> {
        COONS_ASSIGN_OR_RETURN(MeshPtr a, UvSphereFloat32(1.0, n, Vec3(0.0)));
        COONS_ASSIGN_OR_RETURN(MeshPtr s, UvSphereFloat32(1.0, n, Vec3(0.5, 0, 0)));
        BuiltCase b;
        b.root = Boolean(op, {Leaf(a, "uv_sphere"), Leaf(s, "uv_sphere")});
        b.inputTris = {a->TriangleCount(), s->TriangleCount()};
        return b;
      };
      out.push_back(std::move(c));
    }
  }
}

// cases.mjs mengerBars(): k outer, then i, then j, then axis X, Y, Z.
void AddMengerCases(std::vector<CsgCase>& out) {
  for (int level = 1; level <= 4; ++level) {
    CsgCase c;
    c.name = "menger_" + std::to_string(level);
    c.route = "api";
    long bars = 0;
    for (int k = 1, n = 1; k <= level; ++k, n *= 9) bars += 3L * n;
    c.params = {{"level", level}, {"bars", bars}};
    c.exact = {{"volume", std::pow(20.0 / 27.0, level)},
               {"area", 2 * std::pow(20.0 / 9.0, level) + 4 * std::pow(8.0 / 9.0, level)}};
    c.build = [level](const std::string&) -> Result<BuiltCase> {
      BuiltCase b;
      b.root = test::MengerSponge(level);
      b.inputTris.assign(b.root->children().size(), 12);  // the cube and the bars
      return b;
    };
    out.push_back(std::move(c));
  }
}

void AddSwissCheeseCases(std::vector<CsgCase>& out) {
  for (int m : {1000, 100}) {
    CsgCase c;
    c.name = m == 1000 ? "swiss_cheese" : "swiss_cheese_100";
    c.route = "exported";
    c.params = {{"spheres", m}, {"radius", 0.08}, {"circularSegments", 16}, {"seed", 12345}};
    c.build = [m](const std::string& dir) -> Result<BuiltCase> {
      COONS_ASSIGN_OR_RETURN(MeshPtr unit, ManifoldSphere(dir, 16));
      BuiltCase b;
      std::vector<csg::NodePtr> children{csg::Cube(Vec3(2.0), true)};
      b.inputTris.push_back(12);
      for (const Vec3& centre : SwissCheeseCentres(m)) {
        children.push_back(
            csg::Translate(centre, {csg::Scale(Vec3(0.08), {Leaf(unit, "manifold_sphere")})}));
        b.inputTris.push_back(unit->TriangleCount());
      }
      b.root = csg::Difference(std::move(children));
      return b;
    };
    out.push_back(std::move(c));
  }
  CsgCase c;
  c.name = "swiss_cheese_uv_100";
  c.route = "uv-float32";
  c.params = {{"spheres", 100}, {"radius", 0.08}, {"uvSphereFragments", 16}, {"seed", 12345}};
  c.build = [](const std::string&) -> Result<BuiltCase> {
    BuiltCase b;
    std::vector<csg::NodePtr> children{csg::Cube(Vec3(2.0), true)};
    b.inputTris.push_back(12);
    for (const Vec3& centre : SwissCheeseCentres(100)) {
      COONS_ASSIGN_OR_RETURN(MeshPtr s, UvSphereFloat32(0.08, 16, centre));
      children.push_back(Leaf(s, "uv_sphere"));
      b.inputTris.push_back(s->TriangleCount());
    }
    b.root = csg::Difference(std::move(children));
    return b;
  };
  out.push_back(std::move(c));
}

// manifold: Manifold.cube(1.2, true).rotate([0, 0, 10]).translate([i, j, k]).
void AddManyUnionCases(std::vector<CsgCase>& out) {
  for (int g : {3, 5, 10}) {
    CsgCase c;
    c.name = g == 10 ? "many_union" : "many_union_g" + std::to_string(g);
    c.route = "api";
    c.params = {{"grid", {g, g, g}}, {"edge", 1.2}, {"pitch", 1.0}, {"rotZdeg", 10}};
    c.build = [g](const std::string&) -> Result<BuiltCase> {
      BuiltCase b;
      const csg::NodePtr cube = csg::Rotate(Vec3(0, 0, 10), {csg::Cube(Vec3(1.2), true)});
      std::vector<csg::NodePtr> children;
      for (int i = 0; i < g; ++i)
        for (int j = 0; j < g; ++j)
          for (int k = 0; k < g; ++k) {
            children.push_back(csg::Translate(Vec3(i, j, k), {cube}));
            b.inputTris.push_back(12);
          }
      b.root = csg::Union(std::move(children));
      return b;
    };
    out.push_back(std::move(c));
  }
}

}  // namespace

std::vector<Vec3> SwissCheeseCentres(int count) {
  // 1664525 * state < 2^53, so the double arithmetic of cases.mjs is exact; so is this.
  std::uint64_t state = 12345;
  auto next = [&state] {
    state = (1664525ULL * state + 1013904223ULL) % 4294967296ULL;
    return static_cast<double>(state) / 4294967296.0;
  };
  std::vector<Vec3> out;
  for (int m = 0; m < count; ++m) {
    const double x = -1 + 2 * next();
    const double y = -1 + 2 * next();
    const double z = -1 + 2 * next();
    out.emplace_back(x, y, z);
  }
  return out;
}

std::vector<CsgCase> AllCases() {
  std::vector<CsgCase> out;
  AddSphereCases(out);
  AddMengerCases(out);
  AddSwissCheeseCases(out);
  AddManyUnionCases(out);
  return out;
}

}  // namespace coons::bench
