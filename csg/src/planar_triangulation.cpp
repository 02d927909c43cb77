// Triangulation of planar polygons with holes in exact arithmetic, for the exact engine's
// coplanar merging and its conversion of Nef polyhedra to meshes.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Projection_traits_xy_3.h>
#include <CGAL/Projection_traits_xz_3.h>
#include <CGAL/Projection_traits_yz_3.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <list>

#include "exact_mesh.h"

namespace coons::csg::exact {
namespace {

using Tri = std::array<std::uint32_t, 3>;
constexpr std::uint32_t kSteiner = UINT32_MAX;
// A vertex's index into the points; vertices the triangulation makes itself (Steiner points
// where constraints cross) keep kSteiner.
struct Id {
  std::uint32_t v = kSteiner;
};

// The triangulation in the projection given by Traits (a coordinate plane the polygon's
// plane is not perpendicular to, so that the projection is one to one).
template <typename Traits>
std::optional<std::vector<Tri>> Triangulate(const std::vector<Point>& points,
                                            const std::vector<std::vector<std::uint32_t>>& loops) {
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<Id, Traits>;
  using Fbi = CGAL::Triangulation_face_base_with_info_2<int, Traits>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<Traits, Fbi>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  // Exact intersections: loops that cross get a Steiner vertex instead of undefined behaviour,
  // and the caller hears of it.
  using CDT =
      CGAL::Constrained_Delaunay_triangulation_2<Traits, Tds, CGAL::Exact_intersections_tag>;
  CDT cdt;
  for (const auto& loop : loops) {
    std::vector<typename CDT::Vertex_handle> vh;
    for (std::uint32_t v : loop) {
      auto h = cdt.insert(points[v]);
      h->info().v = v;
      vh.push_back(h);
    }
    for (std::size_t i = 0; i < vh.size(); ++i) {
      if (vh[i] != vh[(i + 1) % vh.size()]) cdt.insert_constraint(vh[i], vh[(i + 1) % vh.size()]);
    }
  }
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (v->info().v == kSteiner) return std::nullopt;
  // Nesting depth across constrained edges: odd depth is inside. Unlike a flood from one
  // constrained edge, this finds every piece of a face that its holes cut apart (a hole that
  // touches the outer boundary twice).
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::list<typename CDT::Edge> border;
  auto flood = [&](typename CDT::Face_handle start, int depth) {
    std::list<typename CDT::Face_handle> queue{start};
    while (!queue.empty()) {
      auto fh = queue.front();
      queue.pop_front();
      if (fh->info() != -1) continue;
      fh->info() = depth;
      for (int i = 0; i < 3; ++i) {
        auto n = fh->neighbor(i);
        if (n->info() != -1) continue;
        if (cdt.is_constrained(typename CDT::Edge(fh, i)))
          border.emplace_back(fh, i);
        else
          queue.push_back(n);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    auto e = border.front();
    border.pop_front();
    auto n = e.first->neighbor(e.second);
    if (n->info() == -1) flood(n, e.first->info() + 1);
  }
  std::vector<Tri> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() % 2 == 1)
      out.push_back({f->vertex(0)->info().v, f->vertex(1)->info().v, f->vertex(2)->info().v});
  return out;
}

}  // namespace

std::optional<std::vector<std::array<std::uint32_t, 3>>> TriangulatePlanarLoops(
    const std::vector<Point>& points, const std::vector<std::vector<std::uint32_t>>& loops,
    const K::Vector_3& normal) {
  const auto ax = CGAL::abs(normal.x()), ay = CGAL::abs(normal.y()), az = CGAL::abs(normal.z());
  std::optional<std::vector<Tri>> tris;
  if (az >= ax && az >= ay)
    tris = Triangulate<CGAL::Projection_traits_xy_3<K>>(points, loops);
  else if (ay >= ax)
    tris = Triangulate<CGAL::Projection_traits_xz_3<K>>(points, loops);
  else
    tris = Triangulate<CGAL::Projection_traits_yz_3<K>>(points, loops);
  if (!tris) return std::nullopt;
  for (Tri& t : *tris) {
    const K::Vector_3 tn = CGAL::normal(points[t[0]], points[t[1]], points[t[2]]);
    if (CGAL::is_negative(tn * normal)) std::swap(t[1], t[2]);
  }
  return tris;
}

}  // namespace coons::csg::exact
