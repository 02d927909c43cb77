#include "minkowski.h"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <string>
#include <unordered_map>

#include "coons/kernel/convex_hull.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/predicates.h"

namespace coons::csg::detail {

namespace {

// Whether the closed mesh bounds a convex solid: one component whose every edge is convex
// (the far vertex of the triangle across it is not strictly above the triangle's plane, by
// exact orient3d). A connected closed surface that is locally convex everywhere bounds a
// convex body (Tietze's theorem), so no point-against-face test is needed.
bool IsConvex(const kernel::Mesh& m) {
  if (kernel::ConnectedComponents(m) != 1) return false;
  std::unordered_map<std::uint64_t, std::uint32_t> halfEdges;
  halfEdges.reserve(3 * m.triangles.size());
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; };
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    for (int e = 0; e < 3; ++e)
      if (!halfEdges.emplace(key(m.triangles[t][e], m.triangles[t][(e + 1) % 3]), t).second)
        return false;  // not edge-manifold
  for (const kernel::Triangle& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[e], b = t[(e + 1) % 3];
      const auto it = halfEdges.find(key(b, a));
      if (it == halfEdges.end()) return false;
      const kernel::Triangle& u = m.triangles[it->second];
      std::uint32_t far = u[0];
      for (std::uint32_t v : u)
        if (v != a && v != b) far = v;
      if (kernel::Orient3d(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]],
                           m.positions[far]) == kernel::Sign::kPositive)
        return false;
    }
  return true;
}

// The operand's boundary as convex planar pieces for the hull sums: each triangle, paired
// with a coplanar neighbour when the two make a convex quadrilateral (a box's faces are one
// piece each, halving the union's operands).
std::vector<std::vector<kernel::Vec3>> BoundaryPieces(const kernel::Mesh& m) {
  std::unordered_map<std::uint64_t, std::uint32_t> halfEdges;
  halfEdges.reserve(3 * m.triangles.size());
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; };
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    for (int e = 0; e < 3; ++e)
      halfEdges.emplace(key(m.triangles[t][e], m.triangles[t][(e + 1) % 3]), t);
  std::vector<bool> used(m.triangles.size(), false);
  std::vector<std::vector<kernel::Vec3>> pieces;
  const auto& p = m.positions;
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
    if (used[t]) continue;
    used[t] = true;
    const kernel::Triangle& v = m.triangles[t];
    std::vector<kernel::Vec3> piece = {p[v[0]], p[v[1]], p[v[2]]};
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = v[e], b = v[(e + 1) % 3], c = v[(e + 2) % 3];
      const auto it = halfEdges.find(key(b, a));
      if (it == halfEdges.end() || used[it->second]) continue;
      const kernel::Triangle& u = m.triangles[it->second];
      std::uint32_t d = u[0];
      for (std::uint32_t w : u)
        if (w != a && w != b) d = w;
      if (kernel::Orient3d(p[a], p[b], p[c], p[d]) != kernel::Sign::kZero) continue;
      // Convex when a and b are not strictly on one side of the diagonal c-d (in the plane's
      // projection that keeps its area).
      const kernel::Vec3 n = glm::abs(glm::cross(p[b] - p[a], p[c] - p[a]));
      const int axis = n.x >= n.y && n.x >= n.z ? 0 : (n.y >= n.z ? 1 : 2);
      const kernel::Sign sa = kernel::OrientProjected(p[c], p[d], p[a], axis);
      const kernel::Sign sb = kernel::OrientProjected(p[c], p[d], p[b], axis);
      if (sa != kernel::Sign::kZero && sa == sb) continue;
      used[it->second] = true;
      piece.push_back(p[d]);
      break;
    }
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

// Tessellated round solids (spheres, cylinders) are convex only up to the rounding of their
// vertices: a quad split along a diagonal can fold by 1e-16. Such an operand counts as convex
// when its hull adds at most this fraction to its volume; summing its hull instead changes
// the result by as little.
constexpr double kConvexVolumeTolerance = 1e-9;

bool NearlyConvex(const kernel::Mesh& m) {
  if (kernel::ConnectedComponents(m) != 1) return false;
  const Result<kernel::Mesh> hull = kernel::ConvexHull3(m.positions);
  if (!hull.ok() || hull->Empty()) return false;
  const double volume = kernel::SignedVolume(m), hullVolume = kernel::SignedVolume(*hull);
  return volume > 0.0 && hullVolume - volume <= kConvexVolumeTolerance * hullVolume;
}

// Whether two vertices share a position: the solid touches itself there (its parts meet
// along an edge or at a corner, kept apart in the mesh).
bool TouchesItself(const kernel::Mesh& m) {
  std::vector<kernel::Vec3> p = m.positions;
  std::sort(p.begin(), p.end(), [](const kernel::Vec3& a, const kernel::Vec3& b) {
    return a.x < b.x || (a.x == b.x && (a.y < b.y || (a.y == b.y && a.z < b.z)));
  });
  return std::adjacent_find(p.begin(), p.end()) != p.end();
}

// The hull of {a + b}: a convex (or flat, then empty) solid.
Result<kernel::Mesh> SumHull(std::span<const kernel::Vec3> a, std::span<const kernel::Vec3> b,
                             std::vector<kernel::Vec3>& scratch) {
  scratch.clear();
  scratch.reserve(a.size() * b.size());
  for (const kernel::Vec3& p : a)
    for (const kernel::Vec3& q : b) scratch.push_back(p + q);
  return kernel::ConvexHull3WithoutSlivers(scratch);
}

// The corners of a convex operand: the vertices of its hull.
Result<std::vector<kernel::Vec3>> Corners(const kernel::Mesh& m) {
  COONS_ASSIGN_OR_RETURN(kernel::Mesh hull, kernel::ConvexHull3(m.positions));
  return std::move(hull.positions);
}

// The point count of a vertex-sum hull, refused past this (a bound on memory, 400 MB of points,
// not a limit models of OpenSCAD's kind meet: two 300-vertex spheres give 90,000).
constexpr std::size_t kMaxSumPoints = std::size_t{1} << 24;

Status CheckSumSize(std::size_t a, std::size_t b) {
  if (a != 0 && b > kMaxSumPoints / a)
    return MakeError(ErrorCode::kInvalidArgument,
                     "minkowski: " + std::to_string(a) + " x " + std::to_string(b) +
                         " vertex sums exceed the limit of " + std::to_string(kMaxSumPoints));
  return Status();
}

}  // namespace

Result<kernel::Mesh> MinkowskiSum(const std::vector<kernel::Mesh>& operands,
                                  const UniteMeshes& unite) {
  // Convex operands are summed first into one convex body C (the hull of the vertex sums of
  // their corners). A non-convex solid A then gives A + C = (boundary(A) + C) u (A + c) for any
  // c in C: a point a + c' whose a + c is outside A meets the boundary of A on the way from
  // c to c' (C is convex). boundary(A) + C is the union of the convex hulls of each convex
  // boundary piece plus C. A second non-convex operand would need a convex decomposition.
  std::vector<const kernel::Mesh*> nonConvex;
  std::vector<kernel::Vec3> convex{kernel::Vec3(0.0)}, scratch;
  bool anyConvex = false;
  for (std::size_t i = 0; i < operands.size(); ++i) {
    const kernel::Mesh& m = operands[i];
    if (!kernel::IsClosed(m))
      return MakeError(ErrorCode::kGeometry,
                       "minkowski: operand " + std::to_string(i) + " is not a closed solid");
    if (!IsConvex(m) && !NearlyConvex(m)) {
      nonConvex.push_back(&m);
      continue;
    }
    COONS_ASSIGN_OR_RETURN(std::vector<kernel::Vec3> corners, Corners(m));
    COONS_RETURN_IF_ERROR(CheckSumSize(convex.size(), corners.size()));
    COONS_ASSIGN_OR_RETURN(kernel::Mesh sum, SumHull(convex, corners, scratch));
    convex = anyConvex ? std::move(sum.positions) : std::move(corners);
    anyConvex = true;
  }
  if (nonConvex.size() > 1)
    return MakeError(ErrorCode::kUnsupported,
                     "minkowski of " + std::to_string(nonConvex.size()) +
                         " non-convex solids is not supported yet (one non-convex operand "
                         "with any number of convex ones is)");
  if (nonConvex.empty()) return kernel::ConvexHull3WithoutSlivers(convex);
  const kernel::Mesh& a = *nonConvex[0];
  if (!anyConvex) return a;
  // The union below takes the operand itself; the engine needs it 2-manifold.
  if (!kernel::IsEdgeManifold(a) || !kernel::IsVertexManifold(a) || TouchesItself(a))
    return MakeError(ErrorCode::kUnsupported,
                     "minkowski of a non-convex solid that touches itself along an edge or at a "
                     "vertex is not supported yet");
  COONS_RETURN_IF_ERROR(CheckSumSize(4 * a.triangles.size(), convex.size()));
  std::vector<kernel::Mesh> pieces;
  pieces.reserve(a.triangles.size() + 1);
  pieces.push_back(a.Transformed(kernel::Transform::Translate(convex[0])));
  for (const std::vector<kernel::Vec3>& corners : BoundaryPieces(a)) {
    COONS_ASSIGN_OR_RETURN(kernel::Mesh piece, SumHull(corners, convex, scratch));
    if (!piece.Empty()) pieces.push_back(std::move(piece));
  }
  const std::size_t count = pieces.size();
  // The pieces overlap along many coplanar faces, which the exact engine cannot always
  // corefine (CGAL then throws): a limit of this route, not a fault of the model.
  auto refused = [&](const std::string& why) -> Error {
    return MakeError(ErrorCode::kUnsupported,
                     "minkowski of this non-convex solid is not supported yet: the union of its " +
                         std::to_string(count) + " convex pieces failed (" + why + ")");
  };
  try {
    Result<kernel::Mesh> sum = unite(std::move(pieces));
    if (!sum.ok() && sum.error().code() == ErrorCode::kInternal)
      return refused(sum.error().message());
    return sum;
  } catch (const std::exception& e) {
    return refused(e.what());
  }
}

}  // namespace coons::csg::detail
