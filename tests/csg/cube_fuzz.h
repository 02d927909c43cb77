#pragma once
// Random unions and differences of transformed cubes through the exact engine, each step
// checked: a valid closed manifold whose volume matches a Monte-Carlo estimate of the same
// set expression (every cube is convex, so a sample point's membership is exact). Shared by
// the short ctest run and the long bench/fuzz program.

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "coons/csg/boolean_engine.h"
#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"

namespace coons::test {

struct FuzzCube {
  kernel::Mesh mesh;
  bool subtract = false;
};

inline bool InsideConvex(const kernel::Mesh& m, const kernel::Vec3& p) {
  for (std::size_t t = 0; t < m.TriangleCount(); ++t)
    if (glm::dot(p - m.positions[m.triangles[t][0]], m.FaceNormal(t)) > 0) return false;
  return true;
}

/// What the random cubes look like.
enum class FuzzMode {
  /// Sizes and offsets with components of magnitude in [0.1, 10] (log-uniform), any rotation:
  /// generic position.
  kGeneric,
  /// Sizes and offsets in multiples of 0.5 and rotations from the cube's symmetry group,
  /// composed in doubles (so that most are permutations of the axes only up to the last bits),
  /// evaluated through csg::Evaluate (exact transforms, snapping, rounding repair; a warning
  /// fails the step): faces that coincide or nearly coincide everywhere, the case
  /// near-coplanar snapping is for.
  kNearCoplanar,
  /// kNearCoplanar cubes, all turned by one generic rotation afterwards: the same
  /// coincidences and near-coincidences, on faces no axis snapping can help with (the
  /// engine's near-coplanar snapping alone stands between them and slivers).
  kNearCoplanarTilted,
};

/// Draws a kNearCoplanar cube: `size` and `offset` in multiples of 0.5, `rotation` a product
/// of two symmetry rotations of the cube, composed in doubles.
inline void NearCoplanarCube(std::mt19937_64& rng, kernel::Vec3& size, kernel::Vec3& offset,
                             kernel::Transform& rotation) {
  std::uniform_int_distribution<int> half(1, 6), shift(-4, 4), pick(0, 6);
  size = {0.5 * half(rng), 0.5 * half(rng), 0.5 * half(rng)};
  offset = {0.5 * shift(rng), 0.5 * shift(rng), 0.5 * shift(rng)};
  const kernel::Vec3 axes[] = {{1, 1, 1}, {-1, 1, 1}, {1, 1, 0}, {0, 1, -1},
                               {1, 0, 0}, {0, 0, 1},  {1, 0, 1}};
  const double turns[] = {120, 240, 180, 180, 90, 270, 180};
  rotation = kernel::Transform{};
  for (int r = 0; r < 2; ++r) {
    const int i = pick(rng);
    rotation = kernel::Transform::RotateAxis(turns[i], axes[i]) * rotation;
  }
}

/// Runs `steps` operations from `seed`; returns "" on success, else what failed and where.
/// `snapTolerance`: the exact engine's (ExactEngineOptions), for the near-coplanar modes.
/// `lastTree`, if set, receives the tree of the last step run (near-coplanar modes), for a
/// closer look at a failure.
inline std::string FuzzCubes(int steps, std::uint64_t seed, int samples = 20000,
                             FuzzMode mode = FuzzMode::kGeneric, double snapTolerance = 1e-12,
                             csg::NodePtr* lastTree = nullptr) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto component = [&]() {
    double m = 0.1 * std::pow(100.0, unit(rng));
    return unit(rng) < 0.5 ? -m : m;
  };
  auto engine = csg::MakeExactEngine();
  std::vector<FuzzCube> cubes;
  csg::SolidPtr acc;
  csg::NodePtr tree;
  auto cache = std::make_shared<csg::EvalCache>();
  for (int k = 0; k < steps; ++k) {
    std::ostringstream where;
    where << "seed " << seed << " step " << k << ": ";
    FuzzCube c;
    kernel::Vec3 size, offset;
    kernel::Transform rotation;
    if (mode == FuzzMode::kGeneric) {
      size = {std::abs(component()), std::abs(component()), std::abs(component())};
      kernel::Vec3 angles(360 * unit(rng), 360 * unit(rng), 360 * unit(rng));
      offset = {component() * 0.2, component() * 0.2, component() * 0.2};
      rotation = kernel::Transform::RotateEuler(angles);
    } else {
      NearCoplanarCube(rng, size, offset, rotation);
    }
    kernel::Transform xf = kernel::Transform::Translate(offset) * rotation;
    if (mode == FuzzMode::kNearCoplanarTilted)
      xf = kernel::Transform::RotateAxis(23.0, {0.3, -0.5, 0.81}) * xf;
    c.mesh = tessellate::CubeMesh({size, true})->Transformed(xf);
    c.subtract = k > 0 && unit(rng) < 0.4;
    c.mesh.SetSourceId(static_cast<std::uint32_t>(k));
    Result<kernel::Mesh> mesh = kernel::Mesh{};
    if (mode == FuzzMode::kGeneric) {
      Result<csg::SolidPtr> solid = engine->FromMesh(c.mesh);
      if (!solid.ok()) return where.str() + solid.error().ToString();
      if (!acc) {
        acc = *solid;
      } else {
        auto next = engine->Boolean(
            c.subtract ? csg::BooleanOp::kDifference : csg::BooleanOp::kUnion, {acc, *solid});
        if (!next.ok()) return where.str() + next.error().ToString();
        acc = *next;
      }
      mesh = engine->ToMesh(acc);
    } else {
      // Through csg::Evaluate, as users get it (exact transforms, rounding repair); the
      // shared cache evaluates the previous steps' subtree once.
      csg::NodePtr cube = csg::Transformed(xf, {csg::Cube(size, true)});
      tree = !tree ? cube : c.subtract ? csg::Difference({tree, cube}) : csg::Union({tree, cube});
      if (lastTree) *lastTree = tree;
      csg::EvaluateOptions options;
      options.cache = cache;
      options.exact.snapTolerance = snapTolerance;
      auto model = csg::Evaluate(tree, options);
      if (!model.ok()) return where.str() + model.error().ToString();
      if (!model->warnings.empty()) return where.str() + model->warnings[0].ToString();
      mesh = std::move(model->mesh);
    }
    cubes.push_back(std::move(c));
    if (!mesh.ok()) return where.str() + mesh.error().ToString();
    kernel::MeshReport r = kernel::CheckMesh(*mesh);
    if (!r.Valid()) return where.str() + r.Summary();
    kernel::AABB box = kernel::Bounds(*mesh);
    if (box.Empty()) continue;
    int hits = 0;
    std::uniform_real_distribution<double> ux(box.min.x, box.max.x), uy(box.min.y, box.max.y),
        uz(box.min.z, box.max.z);
    for (int s = 0; s < samples; ++s) {
      kernel::Vec3 p(ux(rng), uy(rng), uz(rng));
      bool in = false;
      for (const FuzzCube& q : cubes)
        in = q.subtract ? in && !InsideConvex(q.mesh, p) : in || InsideConvex(q.mesh, p);
      hits += in;
    }
    const double boxVolume = box.Size().x * box.Size().y * box.Size().z;
    const double frac = double(hits) / samples;
    const double sigma =
        boxVolume * std::sqrt(std::max(frac * (1 - frac), 1.0 / samples) / samples);
    const double volume = kernel::SignedVolume(*mesh);
    if (std::abs(volume - boxVolume * frac) > 5 * sigma) {
      where << "volume " << volume << " but Monte-Carlo " << boxVolume * frac << " +- " << sigma;
      return where.str();
    }
  }
  return "";
}

}  // namespace coons::test
