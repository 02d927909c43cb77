// Near-coplanar snapping for the exact engine. Operands that are meant to share a face but
// come out of a transform a few ulps apart (a cube rotated 120 degrees about its diagonal is a
// permutation of the axes only up to the last bits of sin, cos and 1/sqrt 3) have an exact
// boolean full of slivers thinner than a double can resolve; rounded, they fold into
// zero-area and self-intersecting triangles. Moving the second operand's vertices onto the
// first operand's planes, by less than the tolerance, makes the faces exactly coplanar, a
// configuration corefinement handles exactly. This is the fuzzy-boolean idea (OCCT's fuzzy
// value, Manifold's epsilon), applied once, before the exact operation, so that everything
// after it stays exact.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "coons/kernel/disjoint_sets.h"
#include "coons/kernel/math.h"
#include "exact_mesh.h"

namespace coons::csg::exact {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

std::array<VertexIndex, 3> Corners(const SM& mesh, FaceIndex f) {
  HalfedgeIndex h = mesh.halfedge(f);
  return {mesh.source(h), mesh.target(h), mesh.target(mesh.next(h))};
}

// The double nearest to each coordinate, and whether the point is exactly that double (a
// leaf of the lazy kernel, as every input vertex is): such points take Epick's exact
// predicates on doubles, which never touch the lazy kernel's exact (GMP) values.
struct Approx {
  kernel::Vec3 p;
  bool exact = false;
};

Approx ApproxOf(const Point& p) {
  const auto& a = p.approx();
  Approx r;
  r.p = ApproxPoint(p);
  r.exact = a.x().is_point() && a.y().is_point() && a.z().is_point();
  return r;
}

// Normals of planes matched as the same plane agree to this (as unit vectors); normals
// closer than kDistinct are taken for one plane when constraints are chosen, so that no
// vertex goes onto the ill-conditioned line where two almost parallel planes meet.
constexpr double kSameNormal = 1e-9;
constexpr double kDistinct = 1e-6;
// A triangle serves as a plane only if it is at least this many tolerances high: the normal
// of a thin sliver, computed from rounded coordinates, is too far off.
constexpr double kMinHeight = 1e6;

// Twice the area divided by the longest edge: the triangle's smallest height.
double Height(const kernel::Vec3& a, const kernel::Vec3& b, const kernel::Vec3& c) {
  const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  return longest > 0.0 ? glm::length(glm::cross(b - a, c - a)) / longest : 0.0;
}

// A plane of the fixed mesh that a moving vertex lies within the tolerance of.
struct Candidate {
  VertexIndex vertex;
  FaceIndex face;
};

class Snapper {
 public:
  Snapper(SM& moving, const SM& fixed, double tolerance)
      : moving_(moving), fixed_(fixed), tolerance_(tolerance) {
    movingApprox_.resize(moving.num_vertices());
    for (VertexIndex v : moving.vertices()) movingApprox_[v.idx()] = ApproxOf(moving.point(v));
    fixedApprox_.resize(fixed.num_vertices());
    for (VertexIndex v : fixed.vertices()) fixedApprox_[v.idx()] = ApproxOf(fixed.point(v));
  }

  std::size_t Run() {
    std::vector<Candidate> candidates = FindCandidates();
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
      return x.vertex != y.vertex ? x.vertex < y.vertex : x.face < y.face;
    });
    candidates.erase(std::unique(candidates.begin(), candidates.end(),
                                 [](const Candidate& x, const Candidate& y) {
                                   return x.vertex == y.vertex && x.face == y.face;
                                 }),
                     candidates.end());
    const std::unordered_map<std::uint32_t, VertexIndex> twins = FixedTwins(candidates);
    std::vector<std::pair<VertexIndex, Point>> moved;
    for (std::size_t i = 0; i < candidates.size();) {
      std::size_t j = i;
      std::vector<FaceIndex> faces;
      const VertexIndex v = candidates[i].vertex;
      while (j < candidates.size() && candidates[j].vertex == v)
        faces.push_back(candidates[j++].face);
      i = j;
      // A fixed vertex this close is where the vertex belongs: the planes through it that
      // the moving vertex's own faces do not share would otherwise leave the two an ulp
      // apart, with a sliver edge between them.
      if (auto t = twins.find(v.idx()); t != twins.end()) {
        if (!(fixed_.point(t->second) == moving_.point(v)))
          moved.emplace_back(v, fixed_.point(t->second));
        continue;
      }
      if (auto q = Snap(v, faces)) moved.emplace_back(v, std::move(*q));
    }
    return Apply(moved);
  }

  // For each candidate vertex, the nearest fixed vertex within the tolerance, if any.
  std::unordered_map<std::uint32_t, VertexIndex> FixedTwins(
      const std::vector<Candidate>& candidates) const {
    std::unordered_map<std::uint32_t, VertexIndex> out;
    if (candidates.empty()) return out;
    const double cell = 2.0 * tolerance_;
    auto key = [&](const kernel::Vec3& p, int dx, int dy, int dz) {
      const auto ix = static_cast<std::uint64_t>(std::llround(std::floor(p.x / cell)) + dx),
                 iy = static_cast<std::uint64_t>(std::llround(std::floor(p.y / cell)) + dy),
                 iz = static_cast<std::uint64_t>(std::llround(std::floor(p.z / cell)) + dz);
      return (ix * 0x9E3779B97F4A7C15ull) ^ (iy * 0xC2B2AE3D27D4EB4Full) ^
             (iz * 0x165667B19E3779F9ull);
    };
    std::unordered_map<std::uint64_t, std::vector<VertexIndex>> grid;
    CGAL::Bbox_3 reach;
    for (const Candidate& c : candidates) {
      const kernel::Vec3& p = movingApprox_[c.vertex.idx()].p;
      grid[key(p, 0, 0, 0)].push_back(c.vertex);
      reach += CGAL::Bbox_3(p.x - cell, p.y - cell, p.z - cell, p.x + cell, p.y + cell, p.z + cell);
    }
    std::unordered_map<std::uint32_t, double> best;
    for (VertexIndex f : fixed_.vertices()) {
      const kernel::Vec3& p = fixedApprox_[f.idx()].p;
      if (p.x < reach.xmin() || p.x > reach.xmax() || p.y < reach.ymin() || p.y > reach.ymax() ||
          p.z < reach.zmin() || p.z > reach.zmax())
        continue;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            auto it = grid.find(key(p, dx, dy, dz));
            if (it == grid.end()) continue;
            for (VertexIndex v : it->second) {
              const double d = glm::length(movingApprox_[v.idx()].p - p);
              if (d > tolerance_) continue;
              auto [b, inserted] = best.try_emplace(v.idx(), d);
              if (inserted || d < b->second) {
                b->second = d;
                out[v.idx()] = f;
              }
            }
          }
    }
    return out;
  }

 private:
  // Exact coplanarity of four points, on doubles where they are doubles.
  bool Coplanar(const SM& m, const std::vector<Approx>& approx, VertexIndex a, VertexIndex b,
                VertexIndex c, VertexIndex d) const {
    const Approx &pa = approx[a.idx()], &pb = approx[b.idx()], &pc = approx[c.idx()],
                 &pd = approx[d.idx()];
    if (pa.exact && pb.exact && pc.exact && pd.exact) {
      auto P = [](const kernel::Vec3& p) { return Epick::Point_3(p.x, p.y, p.z); };
      return CGAL::orientation(P(pa.p), P(pb.p), P(pc.p), P(pd.p)) == CGAL::COPLANAR;
    }
    return CGAL::orientation(m.point(a), m.point(b), m.point(c), m.point(d)) == CGAL::COPLANAR;
  }

  // The moving mesh's planar faces: edge-adjacent triangles that are exactly coplanar. A
  // planar face snaps as a whole and onto one plane, so that it stays planar (snapping only
  // the triangles that overlap some fixed face, or different triangles onto different ones of
  // nearly equal fixed planes, would crease it by an ulp).
  std::vector<std::uint32_t> MovingGroups() const {
    kernel::DisjointSets sets(moving_.num_faces());
    const SourceMap planes = Planes(moving_);
    for (auto e : moving_.edges()) {
      const HalfedgeIndex h = moving_.halfedge(e), o = moving_.opposite(h);
      const FaceIndex f = moving_.face(h), g = moving_.face(o);
      if (f == SM::null_face() || g == SM::null_face()) continue;
      const kernel::Vec3 nf = FaceNormal(moving_, movingApprox_, f),
                         ng = FaceNormal(moving_, movingApprox_, g);
      if (!(glm::dot(nf, ng) > 0.0) || glm::length(glm::cross(nf, ng)) > kDistinct) continue;
      // Pieces of one input face (same plane id) are coplanar without a test.
      const bool samePlane = planes[f] == planes[g] && planes[f] != kNoPlane;
      if (!samePlane && !Coplanar(moving_, movingApprox_, moving_.source(h), moving_.target(h),
                                  moving_.target(moving_.next(h)), moving_.target(moving_.next(o))))
        continue;
      sets.Join(g.idx(), f.idx());
    }
    return sets.Roots();
  }

  static kernel::Vec3 FaceNormal(const SM& m, const std::vector<Approx>& approx, FaceIndex f) {
    const auto c = Corners(m, f);
    return UnitNormal(approx[c[0].idx()].p, approx[c[1].idx()].p, approx[c[2].idx()].p);
  }

  // A plane with a canonical orientation (largest normal component positive), so that
  // opposite faces of one plane compare equal.
  struct ApproxPlane {
    kernel::Vec3 n;
    double d = 0.0;
  };
  static ApproxPlane Canonical(kernel::Vec3 n, const kernel::Vec3& a) {
    const int axis = std::abs(n.x) >= std::abs(n.y) && std::abs(n.x) >= std::abs(n.z) ? 0
                     : std::abs(n.y) >= std::abs(n.z)                                 ? 1
                                                                                      : 2;
    if (n[axis] < 0.0) n = -n;
    return {n, glm::dot(n, a)};
  }

  // The moving mesh's planar faces (MovingGroups), by group: their vertices, and the highest
  // triangle of each, which gives the face's normal.
  struct PlanarFaces {
    std::unordered_map<std::uint32_t, std::vector<VertexIndex>> vertices;
    std::unordered_map<std::uint32_t, std::pair<FaceIndex, double>> highest;  // face, height
  };
  PlanarFaces MovingFaces() const {
    const std::vector<std::uint32_t> group = MovingGroups();
    PlanarFaces faces;
    for (FaceIndex f : moving_.faces()) {
      const auto c = Corners(moving_, f);
      const double h = Height(movingApprox_[c[0].idx()].p, movingApprox_[c[1].idx()].p,
                              movingApprox_[c[2].idx()].p);
      auto [it, inserted] = faces.highest.try_emplace(group[f.idx()], f, h);
      if (!inserted && h > it->second.second) it->second = {f, h};
      for (VertexIndex v : c) faces.vertices[group[f.idx()]].push_back(v);
    }
    return faces;
  }

  // The canonical plane of a moving face, from its triangle `rep`.
  ApproxPlane MovingPlane(FaceIndex rep) const {
    const kernel::Vec3 n = FaceNormal(moving_, movingApprox_, rep);
    return Canonical(n, movingApprox_[Corners(moving_, rep)[0].idx()].p);
  }

  // Hash cells of planes, by normal direction in cells of 1e-7 and by offset. A lookup
  // visits every cell within kSameNormal of the normal, so normals that close always meet.
  // Copies of one mesh (swiss cheese's spheres, many rotated cubes) share their normals, and
  // without the offset every face would be checked against the planes of every copy. Two
  // triangles of one plane have offsets within kSameNormal times the distance from the
  // origin (their normals may differ that much) plus the tolerance; offset cells are twice
  // that wide and a lookup visits every cell within it.
  class PlaneCells {
   public:
    PlaneCells(double scale, double tolerance)
        : reach_(2.0 * (kSameNormal * scale + tolerance)), dCell_(2.0 * reach_) {}
    // The cell of plane p.
    std::uint64_t Key(const ApproxPlane& p) const {
      return WithOffset(CellKey(std::llround(p.n.x / kCell), std::llround(p.n.y / kCell),
                                std::llround(p.n.z / kCell)),
                        OffsetCell(p.d));
    }
    // Calls visit(key) for every cell a plane matching p can fall in (mostly one or two).
    template <typename Visit>
    void ForEachNear(const ApproxPlane& p, Visit&& visit) const {
      auto lo = [&](double c) { return std::llround((c - kSameNormal) / kCell); };
      auto hi = [&](double c) { return std::llround((c + kSameNormal) / kCell); };
      const std::int64_t d0 = OffsetCell(p.d - reach_), d1 = OffsetCell(p.d + reach_);
      for (std::int64_t x = lo(p.n.x); x <= hi(p.n.x); ++x)
        for (std::int64_t y = lo(p.n.y); y <= hi(p.n.y); ++y)
          for (std::int64_t z = lo(p.n.z); z <= hi(p.n.z); ++z)
            for (std::int64_t d = d0; d <= d1; ++d) visit(WithOffset(CellKey(x, y, z), d));
    }

   private:
    static constexpr double kCell = 1e-7;
    static std::uint64_t CellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
      return (static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull) ^
             (static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full) ^
             (static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ull);
    }
    static std::uint64_t WithOffset(std::uint64_t key, std::int64_t d) {
      return key ^ (static_cast<std::uint64_t>(d) * 0xD6E8FEB86659FD93ull);
    }
    std::int64_t OffsetCell(double d) const {
      return static_cast<std::int64_t>(std::floor(d / dCell_));
    }
    double reach_, dCell_;
  };

  // A fixed triangle serving as a plane.
  struct FixedPlane {
    ApproxPlane plane;
    FaceIndex face;
    kernel::Vec3 centroid;
  };
  using FixedCells = std::unordered_map<std::uint64_t, std::vector<FixedPlane>>;

  // The fixed triangles in the cells the moving faces can match: only those are hashed, so
  // that an operand with no plane in common costs one pass over the fixed faces.
  FixedCells IndexFixedPlanes(const PlanarFaces& faces, const PlaneCells& cellsOf) const {
    std::unordered_set<std::uint64_t> wanted;
    for (const auto& [g, face] : faces.highest) {
      if (face.second < kMinHeight * tolerance_) continue;
      cellsOf.ForEachNear(MovingPlane(face.first), [&](std::uint64_t key) { wanted.insert(key); });
    }
    FixedCells cells;
    for (FaceIndex f : fixed_.faces()) {
      const auto c = Corners(fixed_, f);
      const kernel::Vec3 &a = fixedApprox_[c[0].idx()].p, &b = fixedApprox_[c[1].idx()].p,
                         &d = fixedApprox_[c[2].idx()].p;
      if (Height(a, b, d) < kMinHeight * tolerance_) continue;
      const kernel::Vec3 n = UnitNormal(a, b, d);
      const ApproxPlane p = Canonical(n, a);
      const std::uint64_t key = cellsOf.Key(p);
      if (wanted.count(key)) cells[key].push_back({p, f, (a + b + d) / 3.0});
    }
    return cells;
  }

  // Fixed triangles near the moving face with vertices `verts` and plane mp, grouped into
  // planes (normal within kSameNormal, offset within the tolerance).
  struct Match {
    ApproxPlane plane;
    std::vector<const FixedPlane*> faces;
  };
  std::vector<Match> MatchingPlanes(const std::vector<VertexIndex>& verts, const ApproxPlane& mp,
                                    const FixedCells& cells, const PlaneCells& cellsOf) const {
    std::vector<Match> matches;
    cellsOf.ForEachNear(mp, [&](std::uint64_t key) {
      auto it = cells.find(key);
      if (it == cells.end()) return;
      for (const FixedPlane& fp : it->second) {
        if (glm::length(glm::cross(fp.plane.n, mp.n)) > kSameNormal) continue;
        bool near = true;
        for (VertexIndex v : verts)
          near = near && std::abs(glm::dot(fp.plane.n, movingApprox_[v.idx()].p) - fp.plane.d) <=
                             tolerance_;
        if (!near) continue;
        auto m = std::find_if(matches.begin(), matches.end(), [&](const Match& k) {
          return glm::length(glm::cross(k.plane.n, fp.plane.n)) <= kSameNormal &&
                 std::abs(k.plane.d - fp.plane.d) <= tolerance_;
        });
        if (m == matches.end()) {
          matches.push_back({fp.plane, {}});
          m = matches.end() - 1;
        }
        m->faces.push_back(&fp);
      }
    });
    return matches;
  }

  // The fixed triangle of plane m that the face's vertices go onto: of the nearest few to
  // the face's centroid, one whose plane holds them all already (an identical copy), else
  // the nearest. Only a few are tried, so that big coplanar regions stay cheap.
  const FixedPlane* ChooseTriangle(Match& m, const std::vector<VertexIndex>& verts,
                                   const kernel::Vec3& centroid) const {
    std::sort(m.faces.begin(), m.faces.end(), [&](const FixedPlane* x, const FixedPlane* y) {
      const double dx = glm::length(x->centroid - centroid),
                   dy = glm::length(y->centroid - centroid);
      return dx != dy ? dx < dy : x->face < y->face;
    });
    for (std::size_t k = 0; k < std::min<std::size_t>(m.faces.size(), 8); ++k) {
      bool holds = true;
      for (VertexIndex v : verts) holds = holds && OnPlaneOf(v, m.faces[k]->face);
      if (holds) return m.faces[k];
    }
    return m.faces.front();
  }

  // Candidates: for every planar face of the moving mesh lying within the tolerance of the
  // plane of a fixed triangle (all of the face's vertices that close, the planes' normals
  // within kSameNormal), one fixed triangle per such plane for all of the face's vertices: one
  // whose plane holds them all already if there is one, else the one nearest the face. Planes are
  // matched wherever they are, not only where the faces overlap: two fixed faces an ulp apart
  // would otherwise stay apart until a moving face bridging them could coincide with neither.
  std::vector<Candidate> FindCandidates() const {
    PlanarFaces faces = MovingFaces();
    double scale = 0.0;
    for (const std::vector<Approx>* approx : {&movingApprox_, &fixedApprox_})
      for (const Approx& a : *approx)
        scale = std::max({scale, std::abs(a.p.x), std::abs(a.p.y), std::abs(a.p.z)});
    const PlaneCells cellsOf(scale, tolerance_);
    const FixedCells cells = IndexFixedPlanes(faces, cellsOf);
    std::vector<Candidate> out;
    for (auto& [g, verts] : faces.vertices) {
      std::sort(verts.begin(), verts.end());
      verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
      const auto [rep, height] = faces.highest.at(g);
      if (height < kMinHeight * tolerance_) continue;
      kernel::Vec3 centroid(0.0);
      for (VertexIndex v : verts) centroid += movingApprox_[v.idx()].p;
      centroid /= static_cast<double>(verts.size());
      for (Match& m : MatchingPlanes(verts, MovingPlane(rep), cells, cellsOf)) {
        const FixedPlane* chosen = ChooseTriangle(m, verts, centroid);
        for (VertexIndex v : verts) out.push_back({v, chosen->face});
      }
    }
    return out;
  }

  bool OnPlaneOf(VertexIndex v, FaceIndex f) const {
    const auto c = Corners(fixed_, f);
    const Approx& q = movingApprox_[v.idx()];
    const Approx &a = fixedApprox_[c[0].idx()], &b = fixedApprox_[c[1].idx()],
                 &d = fixedApprox_[c[2].idx()];
    if (q.exact && a.exact && b.exact && d.exact) {
      auto P = [](const kernel::Vec3& p) { return Epick::Point_3(p.x, p.y, p.z); };
      return CGAL::orientation(P(a.p), P(b.p), P(d.p), P(q.p)) == CGAL::COPLANAR;
    }
    return CGAL::orientation(fixed_.point(c[0]), fixed_.point(c[1]), fixed_.point(c[2]),
                             moving_.point(v)) == CGAL::COPLANAR;
  }

  // Whether unit normal `n` is independent of those in `normals` (at most three in all).
  static bool Independent(const std::vector<kernel::Vec3>& normals, const kernel::Vec3& n) {
    constexpr double kEps = kDistinct;
    switch (normals.size()) {
      case 0:
        return true;
      case 1:
        return glm::length(glm::cross(normals[0], n)) > kEps;
      case 2:
        return std::abs(glm::dot(glm::cross(normals[0], normals[1]), n)) > kEps;
      default:
        return false;
    }
  }

  static kernel::Vec3 UnitNormal(const kernel::Vec3& a, const kernel::Vec3& b,
                                 const kernel::Vec3& c) {
    kernel::Vec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    return len > 0.0 ? n / len : kernel::Vec3(0.0);
  }

  // The exact point where `v` goes, or nullopt if it stays. It goes onto the (up to three
  // independent) fixed planes it is near. Where those leave freedom, it also stays on the
  // planes of its own incident faces, provided they are few enough to be kept all: moving the
  // four corners of a planar face onto different edges of the fixed mesh would otherwise bend
  // that face by a few ulps, and nothing could merge it again.
  std::optional<Point> Snap(VertexIndex v, const std::vector<FaceIndex>& faces) const {
    // Nearly parallel fixed faces (a quad of a tessellated sphere is two triangles an ulp off
    // coplanar) form one class and give one plane: one that `v` is on already if there is
    // one, else the face nearest to `v`.
    struct Class {
      kernel::Vec3 normal;
      FaceIndex face;
      double distance;
      bool on;
    };
    std::vector<Class> classes;
    const kernel::Vec3 pa = movingApprox_[v.idx()].p;
    for (FaceIndex f : faces) {
      const auto c = Corners(fixed_, f);
      const kernel::Vec3 &a = fixedApprox_[c[0].idx()].p, &b = fixedApprox_[c[1].idx()].p,
                         &d = fixedApprox_[c[2].idx()].p;
      const kernel::Vec3 n = UnitNormal(a, b, d);
      const double distance = glm::length((a + b + d) / 3.0 - pa);
      auto it = std::find_if(classes.begin(), classes.end(), [&](const Class& k) {
        return glm::length(glm::cross(k.normal, n)) <= kDistinct;
      });
      if (it == classes.end()) {
        classes.push_back({n, f, distance, OnPlaneOf(v, f)});
      } else if (!it->on) {
        const bool on = OnPlaneOf(v, f);
        if (on || distance < it->distance) *it = {it->normal, f, distance, on};
      }
    }
    std::vector<FaceIndex> chosen;
    std::vector<kernel::Vec3> normals;
    bool on = true;
    for (const Class& k : classes) {
      if (!Independent(normals, k.normal)) continue;
      chosen.push_back(k.face);
      normals.push_back(k.normal);
      on = on && k.on;
    }
    if (on) return std::nullopt;

    std::vector<K::Plane_3> planes;
    for (FaceIndex f : chosen) {
      const auto c = Corners(fixed_, f);
      planes.emplace_back(fixed_.point(c[0]), fixed_.point(c[1]), fixed_.point(c[2]));
    }
    // The own faces' distinct planes other than those being snapped (parallel to a fixed one).
    std::vector<K::Plane_3> own;
    std::vector<kernel::Vec3> ownNormals, all = normals;
    bool keepOwn = true;
    for (FaceIndex f : CGAL::faces_around_target(moving_.halfedge(v), moving_)) {
      if (f == SM::null_face()) continue;
      const auto c = Corners(moving_, f);
      const kernel::Vec3 &a = movingApprox_[c[0].idx()].p, &b = movingApprox_[c[1].idx()].p,
                         &d = movingApprox_[c[2].idx()].p;
      if (Height(a, b, d) < kMinHeight * tolerance_) continue;  // its normal is unreliable
      kernel::Vec3 n = UnitNormal(a, b, d);
      auto parallel = [&](const kernel::Vec3& m) {
        return glm::length(glm::cross(m, n)) <= kDistinct;
      };
      if (std::any_of(normals.begin(), normals.end(), parallel) ||
          std::any_of(ownNormals.begin(), ownNormals.end(), parallel))
        continue;
      if (!Independent(all, n)) {
        keepOwn = false;
        break;
      }
      own.emplace_back(moving_.point(c[0]), moving_.point(c[1]), moving_.point(c[2]));
      ownNormals.push_back(n);
      all.push_back(n);
    }
    const Point& p = moving_.point(v);
    std::vector<std::vector<K::Plane_3>> attempts;
    if (keepOwn && !own.empty()) {
      attempts.push_back(planes);
      attempts.back().insert(attempts.back().end(), own.begin(), own.end());
    }
    attempts.push_back(planes);
    if (planes.size() > 1) attempts.push_back({planes[0]});
    // Oblique planes meet far from where each alone is near; then fewer planes have to do.
    for (const auto& set : attempts) {
      std::optional<Point> q = Nearest(p, set);
      if (!q) continue;
      // Evaluate exactly before looking at the point: that collapses the construction's
      // lazy DAG into one value, and CGAL 5.5's interval approximation of a three-plane
      // intersection can be far off (seen: 2.5 units for a point on three axis planes)
      // until the exact value replaces it.
      CGAL::exact(*q);
      if (glm::length(ApproxOf(*q).p - pa) <= 4.0 * tolerance_) return q;
    }
    return std::nullopt;
  }

  // The point of the planes' common flat nearest to `p` (1-3 planes, independent).
  static std::optional<Point> Nearest(const Point& p, const std::vector<K::Plane_3>& planes) {
    if (planes.size() == 1) return planes[0].projection(p);
    if (planes.size() == 2) {
      auto line = CGAL::intersection(planes[0], planes[1]);
      if (line)
        if (const auto* l = boost::get<K::Line_3>(&*line)) return l->projection(p);
      return std::nullopt;
    }
    auto corner = CGAL::intersection(planes[0], planes[1], planes[2]);
    if (corner)
      if (const auto* c = boost::get<Point>(&*corner)) return *c;
    return std::nullopt;
  }

  // Moves the vertices, except where a moving triangle would become degenerate (a
  // tessellation finer than the tolerance): those vertices stay where they were.
  std::size_t Apply(const std::vector<std::pair<VertexIndex, Point>>& moved) {
    std::vector<Point> original;
    original.reserve(moved.size());
    for (const auto& [v, q] : moved) {
      original.push_back(moving_.point(v));
      moving_.point(v) = q;
    }
    std::vector<bool> keep(moved.size(), true);
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t i = 0; i < moved.size(); ++i) {
        if (!keep[i]) continue;
        for (FaceIndex f : CGAL::faces_around_target(moving_.halfedge(moved[i].first), moving_)) {
          if (f == SM::null_face()) continue;
          const auto c = Corners(moving_, f);
          if (CGAL::collinear(moving_.point(c[0]), moving_.point(c[1]), moving_.point(c[2]))) {
            keep[i] = false;
            moving_.point(moved[i].first) = original[i];
            changed = true;
            break;
          }
        }
      }
    }
    return static_cast<std::size_t>(std::count(keep.begin(), keep.end(), true));
  }

  SM& moving_;
  const SM& fixed_;
  const double tolerance_;
  std::vector<Approx> movingApprox_, fixedApprox_;
};

}  // namespace

std::size_t SnapNearCoplanar(SM& moving, const SM& fixed, double tolerance) {
  if (!(tolerance > 0.0) || moving.is_empty() || fixed.is_empty()) return 0;
  return Snapper(moving, fixed, tolerance).Run();
}

}  // namespace coons::csg::exact
