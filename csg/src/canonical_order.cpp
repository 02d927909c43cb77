// Canonical element order for the exact engine's meshes. CGAL's corefinement and Nef
// polyhedra number their output in an order that depends on heap addresses (corefinement's
// box intersection breaks ties between equal box coordinates by box address, and compares
// the two meshes' addresses to choose their roles), so the same operands could come back
// numbered differently from run to run. Everything after them (coplanar merging, snapping,
// rounding repair) makes order-dependent choices, such as the diagonal of a rectangle, so
// that the result's geometry followed the heap layout. Renumbering by position makes the
// input of those steps, and so the whole evaluation, a function of the geometry alone.
#include <CGAL/Kernel/global_functions.h>

#include <algorithm>
#include <numeric>

#include "exact_mesh.h"

namespace coons::csg::exact {
namespace {

// Points compare by exact lexicographic order (interval filtered, so that only near-equal
// coordinates cost an exact evaluation).
bool PointLess(const Point& a, const Point& b) { return CGAL::compare_xyz(a, b) == CGAL::SMALLER; }

// The same order, with each point's interval approximation read once: most comparisons are
// decided by disjoint intervals, or by equal doubles where both coordinates are exact
// doubles, without the rounding-mode switch of a filtered predicate.
struct IntervalKey {
  double lo[3], hi[3];
};

IntervalKey KeyOf(const Point& p) {
  const auto& a = p.approx();
  return {{a.x().inf(), a.y().inf(), a.z().inf()}, {a.x().sup(), a.y().sup(), a.z().sup()}};
}

bool KeyedLess(const Point& a, const IntervalKey& ka, const Point& b, const IntervalKey& kb) {
  for (int i = 0; i < 3; ++i) {
    if (ka.hi[i] < kb.lo[i]) return true;
    if (kb.hi[i] < ka.lo[i]) return false;
    if (ka.lo[i] == ka.hi[i] && kb.lo[i] == kb.hi[i]) continue;  // equal exact doubles
    // Overlapping intervals: this coordinate and the rest are decided exactly.
    return PointLess(a, b);
  }
  return false;
}

bool SequenceLess(const std::vector<Point>& a, const std::vector<Point>& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), PointLess);
}

}  // namespace

std::vector<std::uint32_t> CanonicalVertexOrder(
    const std::vector<Point>& points,
    const std::function<std::vector<Point>(std::uint32_t)>& neighbours) {
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::vector<IntervalKey> keys;
  keys.reserve(points.size());
  for (const Point& p : points) keys.push_back(KeyOf(p));
  std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) {
    return KeyedLess(points[i], keys[i], points[j], keys[j]);
  });
  // Coincident vertices (copies where parts touch) are told apart by their neighbours'
  // positions; the original index decides only between copies whose neighbourhoods are also
  // equal, which no valid closed 2-manifold has.
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() &&
           !KeyedLess(points[order[i]], keys[order[i]], points[order[j]], keys[order[j]]))
      ++j;
    if (j - i > 1) {
      std::vector<std::pair<std::vector<Point>, std::uint32_t>> keyed;
      for (std::size_t k = i; k < j; ++k) {
        std::vector<Point> ring = neighbours(order[k]);
        std::sort(ring.begin(), ring.end(), PointLess);
        keyed.emplace_back(std::move(ring), order[k]);
      }
      std::sort(keyed.begin(), keyed.end(), [](const auto& x, const auto& y) {
        if (SequenceLess(x.first, y.first)) return true;
        if (SequenceLess(y.first, x.first)) return false;
        return x.second < y.second;
      });
      for (std::size_t k = i; k < j; ++k) order[k] = keyed[k - i].second;
    }
    i = j;
  }
  return order;
}

void CanonicalSoupOrder(std::vector<Point>& points,
                        std::vector<std::vector<std::size_t>>& polygons) {
  std::vector<std::vector<std::uint32_t>> adjacent(points.size());
  for (const auto& poly : polygons)
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const std::size_t p = poly[k], q = poly[(k + 1) % poly.size()];
      adjacent[p].push_back(static_cast<std::uint32_t>(q));
      adjacent[q].push_back(static_cast<std::uint32_t>(p));
    }
  const std::vector<std::uint32_t> order = CanonicalVertexOrder(points, [&](std::uint32_t i) {
    std::vector<Point> ring;
    for (std::uint32_t j : adjacent[i]) ring.push_back(points[j]);
    return ring;
  });
  std::vector<std::uint32_t> rank(points.size());
  std::vector<Point> sorted;
  sorted.reserve(points.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) {
    rank[order[k]] = k;
    sorted.push_back(points[order[k]]);
  }
  points = std::move(sorted);
  for (auto& poly : polygons) {
    for (std::size_t& v : poly) v = rank[v];
    std::rotate(poly.begin(), std::min_element(poly.begin(), poly.end()), poly.end());
  }
  std::sort(polygons.begin(), polygons.end());
}

void CanonicalOrder(SM& mesh) {
  if (mesh.has_garbage()) mesh.collect_garbage();
  const std::uint32_t nv = static_cast<std::uint32_t>(mesh.number_of_vertices());
  std::vector<Point> points(nv);
  for (VertexIndex v : mesh.vertices()) points[v] = mesh.point(v);
  const std::vector<std::uint32_t> order = CanonicalVertexOrder(points, [&](std::uint32_t i) {
    std::vector<Point> ring;
    VertexIndex v(i);
    if (mesh.halfedge(v) == SM::null_halfedge()) return ring;
    for (VertexIndex w : CGAL::vertices_around_target(mesh.halfedge(v), mesh))
      ring.push_back(mesh.point(w));
    return ring;
  });
  std::vector<std::uint32_t> rank(nv);
  for (std::uint32_t k = 0; k < nv; ++k) rank[order[k]] = k;

  struct Face {
    std::vector<std::size_t> verts;
    FaceIndex from;
  };
  std::vector<Face> faces;
  faces.reserve(mesh.number_of_faces());
  for (FaceIndex f : mesh.faces()) {
    Face face{{}, f};
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      face.verts.push_back(rank[v]);
    std::rotate(face.verts.begin(), std::min_element(face.verts.begin(), face.verts.end()),
                face.verts.end());
    faces.push_back(std::move(face));
  }
  std::sort(faces.begin(), faces.end(),
            [](const Face& a, const Face& b) { return a.verts < b.verts; });

  SM out;
  for (std::uint32_t k = 0; k < nv; ++k) out.add_vertex(points[order[k]]);
  std::vector<FaceIndex> made;
  made.reserve(faces.size());
  for (const Face& face : faces) {
    std::vector<VertexIndex> loop;
    for (std::size_t v : face.verts) loop.push_back(VertexIndex(static_cast<std::uint32_t>(v)));
    FaceIndex g = out.add_face(loop);
    // The faces formed a valid surface mesh, so re-adding them in another order cannot fail;
    // keep the input if it somehow does.
    if (g == SM::null_face()) return;
    made.push_back(g);
  }
  auto copy = [&](const char* name, auto zero) {
    using T = decltype(zero);
    auto [from, found] = mesh.property_map<FaceIndex, T>(name);
    if (!found) return;
    auto to = out.add_property_map<FaceIndex, T>(name, zero).first;
    for (std::size_t k = 0; k < faces.size(); ++k) to[made[k]] = from[faces[k].from];
  };
  copy(kSourceProperty, std::uint32_t{0});
  copy(kPlaneProperty, kNoPlane);
  copy(kFreshProperty, std::uint8_t{0});
  mesh = std::move(out);
}

}  // namespace coons::csg::exact
