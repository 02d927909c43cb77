#include "bsp_boolean.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <unordered_map>

#include "coons/kernel/format.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/weld.h"

namespace coons::csg {

using kernel::AABB;
using kernel::BspPolygon;
using kernel::BspTree;
using kernel::Mesh;
using kernel::Vec3;

namespace {

Status ValidateOperand(const Mesh& m, const char* name) {
  if (!m.IndicesValid())
    return MakeError(ErrorCode::kInvalidArgument,
                     std::string("bsp boolean: operand ") + name +
                         " has out-of-range triangle indices or a sourceIds size that does not "
                         "match the triangle count");
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(m.positions[i][k]))
        return MakeError(ErrorCode::kInvalidArgument,
                         std::string("bsp boolean: operand ") + name + " vertex " +
                             std::to_string(i) + " has a non-finite coordinate (" +
                             kernel::FormatNumber(m.positions[i][k]) + ")");
  return {};
}

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t x : c) h = (h ^ static_cast<std::uint64_t>(x)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

// Greedy clustering in input order (deterministic): each point joins the first earlier
// representative within eps.
class Welder {
 public:
  Welder(double eps, double maxAbs) : eps_(eps), cell_(std::max(eps, maxAbs * 1e-15)) {}
  std::uint32_t Add(const Vec3& p) {
    std::uint32_t match = 0;
    if (AnyInCellsAround(p, [&](std::uint32_t j) {
          if (!(glm::length(points_[j] - p) <= eps_)) return false;
          match = j;
          return true;
        }))
      return Best(match, p);
    const auto id = static_cast<std::uint32_t>(points_.size());
    points_.push_back(p);
    grid_[KeyOf(p)].push_back(id);
    return id;
  }
  const std::vector<Vec3>& Points() const { return points_; }

 private:
  using Key = std::array<std::int64_t, 3>;
  Key KeyOf(const Vec3& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x / cell_)),
            static_cast<std::int64_t>(std::floor(p.y / cell_)),
            static_cast<std::int64_t>(std::floor(p.z / cell_))};
  }
  // The first match found in cell order may not be the earliest representative; keep the
  // smallest index among those within eps so the clustering does not depend on hash order.
  std::uint32_t Best(std::uint32_t first, const Vec3& p) const {
    std::uint32_t best = first;
    AnyInCellsAround(p, [&](std::uint32_t j) {
      if (j < best && glm::length(points_[j] - p) <= eps_) best = j;
      return false;
    });
    return best;
  }
  // Offers the points of the 27 cells around p's to `stop`, cell by cell, until it returns
  // true; returns whether it did.
  template <typename Stop>
  bool AnyInCellsAround(const Vec3& p, Stop&& stop) const {
    const Key c = KeyOf(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid_.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid_.end()) continue;
          for (std::uint32_t j : it->second)
            if (stop(j)) return true;
        }
    return false;
  }

  double eps_, cell_;
  std::vector<Vec3> points_;
  std::unordered_map<Key, std::vector<std::uint32_t>, CellHash> grid_;
};

// Triangulates a convex (up to epsilon) polygon. Without collinear vertices, ears are clipped
// best shape first. A vertex inserted into an edge (a T-junction fix) is collinear with its
// neighbours; clipping around it can leave a zero-area remainder, so such polygons are fanned
// around their centroid instead, which is strictly inside and never makes a zero-area
// triangle. Triangles thinner than epsilon are dropped (slivers).
void Triangulate(const std::vector<std::uint32_t>& poly, std::vector<Vec3>& pts, const Vec3& normal,
                 double eps, std::uint32_t sourceId, Mesh& out) {
  const std::size_t n0 = poly.size();
  auto thin = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double twiceArea = glm::dot(glm::cross(b - a, c - b), normal);
    const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    return !(twiceArea > eps * longest);
  };
  bool collinear = false;
  for (std::size_t i = 0; i < n0 && !collinear; ++i)
    collinear = thin(pts[poly[(i + n0 - 1) % n0]], pts[poly[i]], pts[poly[(i + 1) % n0]]);
  if (collinear && n0 > 3) {
    Vec3 c(0.0);
    for (std::uint32_t v : poly) c += pts[v];
    c /= static_cast<double>(n0);
    const auto ci = static_cast<std::uint32_t>(pts.size());
    pts.push_back(c);
    for (std::size_t i = 0; i < n0; ++i) {
      const std::uint32_t a = poly[i], b = poly[(i + 1) % n0];
      if (thin(c, pts[a], pts[b])) continue;
      out.triangles.push_back({ci, a, b});
      out.sourceIds.push_back(sourceId);
    }
    return;
  }
  std::vector<std::uint32_t> p = poly;
  while (p.size() >= 3) {
    const std::size_t n = p.size();
    double bestQ = 0.0;
    std::size_t best = n;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& a = pts[p[(i + n - 1) % n]];
      const Vec3& b = pts[p[i]];
      const Vec3& c = pts[p[(i + 1) % n]];
      if (thin(a, b, c)) continue;
      const double twiceArea = glm::dot(glm::cross(b - a, c - b), normal);
      const double q =
          twiceArea / (glm::dot(b - a, b - a) + glm::dot(c - b, c - b) + glm::dot(a - c, a - c));
      if (q > bestQ) {
        bestQ = q;
        best = i;
      }
    }
    if (best == n) return;  // what is left has no area: a sliver below epsilon, dropped
    out.triangles.push_back({p[(best + n - 1) % n], p[best], p[(best + 1) % n]});
    out.sourceIds.push_back(sourceId);
    p.erase(p.begin() + static_cast<std::ptrdiff_t>(best));
  }
}

}  // namespace

Mesh PolygonsToMesh(const std::vector<BspPolygon>& polygons, double epsilon, bool fixTJunctions) {
  double maxAbs = 0.0;
  for (const BspPolygon& p : polygons)
    for (const Vec3& v : p.vertices)
      maxAbs = std::max({maxAbs, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  Welder welder(epsilon, maxAbs);
  std::vector<std::vector<std::uint32_t>> polys;
  std::vector<std::size_t> polySource;  // index into `polygons`
  for (std::size_t pi = 0; pi < polygons.size(); ++pi) {
    std::vector<std::uint32_t> ids;
    for (const Vec3& v : polygons[pi].vertices) {
      const std::uint32_t id = welder.Add(v);
      if (ids.empty() || ids.back() != id) ids.push_back(id);
    }
    while (ids.size() > 1 && ids.front() == ids.back()) ids.pop_back();
    if (ids.size() < 3) continue;
    polys.push_back(std::move(ids));
    polySource.push_back(pi);
  }
  std::vector<Vec3> pts = welder.Points();

  if (fixTJunctions && !pts.empty()) {
    std::vector<std::uint32_t> byX(pts.size());
    std::iota(byX.begin(), byX.end(), 0u);
    std::sort(byX.begin(), byX.end(), [&](std::uint32_t a, std::uint32_t b) {
      return pts[a].x != pts[b].x ? pts[a].x < pts[b].x : a < b;
    });
    for (auto& poly : polys) {
      std::vector<std::uint32_t> fixed;
      for (std::size_t e = 0; e < poly.size(); ++e) {
        const std::uint32_t ia = poly[e], ib = poly[(e + 1) % poly.size()];
        fixed.push_back(ia);
        const Vec3 a = pts[ia], d = pts[ib] - a;
        const double len2 = glm::dot(d, d);
        if (!(len2 > 0.0)) continue;
        const double lo = std::min(a.x, pts[ib].x) - epsilon;
        const double hi = std::max(a.x, pts[ib].x) + epsilon;
        auto it = std::lower_bound(byX.begin(), byX.end(), lo,
                                   [&](std::uint32_t v, double x) { return pts[v].x < x; });
        std::vector<std::pair<double, std::uint32_t>> on;
        for (; it != byX.end() && pts[*it].x <= hi; ++it) {
          const std::uint32_t v = *it;
          if (v == ia || v == ib) continue;
          const double t = glm::dot(pts[v] - a, d) / len2;
          if (!(t > 0.0 && t < 1.0)) continue;
          if (glm::length(a + t * d - pts[v]) <= epsilon) on.emplace_back(t, v);
        }
        std::sort(on.begin(), on.end());
        for (const auto& [t, v] : on) fixed.push_back(v);
      }
      poly = std::move(fixed);
    }
  }

  Mesh mesh;
  for (std::size_t k = 0; k < polys.size(); ++k) {
    const BspPolygon& src = polygons[polySource[k]];
    Triangulate(polys[k], pts, src.plane.normal, epsilon, src.sourceId, mesh);
  }
  mesh.positions = std::move(pts);
  kernel::WeldOptions wo;
  wo.tolerance = 0.0;
  auto welded = WeldVertices(mesh, wo);
  return welded.ok() ? std::move(welded).value() : mesh;
}

Result<Mesh> BspBoolean(const Mesh& a, const Mesh& b, BooleanOp op,
                        const BspBooleanOptions& options) {
  if (!std::isfinite(options.planeEpsilon) || !(options.planeEpsilon > 0.0) ||
      options.planeEpsilon > 1e-3)
    return MakeError(ErrorCode::kInvalidArgument, "bsp boolean: planeEpsilon (" +
                                                      kernel::FormatNumber(options.planeEpsilon) +
                                                      ") must be in (0, 1e-3]");
  if (options.splitCandidates < 1 || options.splitCandidates > 64)
    return MakeError(ErrorCode::kInvalidArgument, "bsp boolean: splitCandidates (" +
                                                      std::to_string(options.splitCandidates) +
                                                      ") must be in 1..64");
  COONS_RETURN_IF_ERROR(ValidateOperand(a, "A"));
  COONS_RETURN_IF_ERROR(ValidateOperand(b, "B"));
  AABB box = Bounds(a);
  box.Extend(Bounds(b));
  const double eps = options.planeEpsilon * std::max(box.Diagonal(), 1e-300);
  // An empty tree cannot represent its own complement (all of space), so the cases with an
  // empty operand are answered directly.
  if (a.Empty() || b.Empty()) {
    const Mesh* keep = nullptr;
    switch (op) {
      case BooleanOp::kUnion:
        keep = a.Empty() ? &b : &a;
        break;
      case BooleanOp::kDifference:
        keep = &a;
        break;
      case BooleanOp::kIntersection:
        keep = nullptr;
        break;
    }
    if (keep == nullptr || keep->Empty()) return Mesh{};
    return PolygonsToMesh(MeshToPolygons(*keep), eps, options.fixTJunctions);
  }
  COONS_ASSIGN_OR_RETURN(BspTree ta,
                         BspTree::FromPolygons(MeshToPolygons(a), eps, options.splitCandidates));
  COONS_ASSIGN_OR_RETURN(BspTree tb,
                         BspTree::FromPolygons(MeshToPolygons(b), eps, options.splitCandidates));
  // Operands are closed surfaces (the method's precondition), so each solid lies in its
  // operand's bounding box: polygons far from the other operand skip the descent.
  if (options.useBounds) {
    ta.SetSolidBounds(Bounds(a));
    tb.SetSolidBounds(Bounds(b));
  }
  // csg.js finishes with A.Insert(B.Polygons()) to get one tree for further operations; only
  // the polygons are wanted here, and inserting would just cut B's polygons by A's planes.
  bool flip = false;
  switch (op) {
    case BooleanOp::kUnion:
      ta.ClipTo(tb);
      tb.ClipTo(ta);
      tb.Invert();
      tb.ClipTo(ta);
      tb.Invert();
      break;
    case BooleanOp::kDifference:
      ta.Invert();
      ta.ClipTo(tb);
      tb.ClipTo(ta);
      tb.Invert();
      tb.ClipTo(ta);
      tb.Invert();
      flip = true;
      break;
    case BooleanOp::kIntersection:
      ta.Invert();
      tb.ClipTo(ta);
      tb.Invert();
      ta.ClipTo(tb);
      tb.ClipTo(ta);
      flip = true;
      break;
  }
  std::vector<BspPolygon> result = ta.Polygons();
  for (BspPolygon& p : tb.Polygons()) result.push_back(std::move(p));
  if (flip) {
    for (BspPolygon& p : result) {
      std::reverse(p.vertices.begin(), p.vertices.end());
      p.plane = p.plane.Flipped();
    }
  }
  return PolygonsToMesh(result, eps, options.fixTJunctions);
}

}  // namespace coons::csg
