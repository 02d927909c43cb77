#include "coons/kernel/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "coons/kernel/predicates.h"
#include "hull_facets.h"

namespace coons::kernel {

Outline2 ConvexHull2(std::span<const Vec2> points) {
  std::vector<Vec2> p(points.begin(), points.end());
  std::sort(p.begin(), p.end(),
            [](const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return {};
  // Andrew's monotone chain: a turn that is not strictly left (collinear included) is popped,
  // so collinear points never become vertices.
  Outline2 hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Orient2d(hull[k - 2], hull[k - 1], p[i]) != Sign::kPositive) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Orient2d(hull[k - 2], hull[k - 1], p[i]) != Sign::kPositive) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  if (hull.size() < 3) return {};
  return hull;
}

namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

// A hull triangle during construction: counter-clockwise vertices seen from outside, the
// face across each edge (edge i runs v[i] -> v[i + 1]), the floating-point plane of the
// exact Orient3d filter (as PlaneSide's), and its conflict list (the points strictly above
// it, with their coordinates so that passing them on reads memory in order), with the
// farthest of them.
struct Conflict {
  Vec3 p;
  std::uint32_t index;
};

struct Face {
  std::uint32_t v[3];
  std::uint32_t adj[3];
  Vec3 normal, magnitude;
  std::vector<Conflict> conflicts;
  std::uint32_t farthest = kNone;
  double farthestDet = 0.0;
  bool alive = true;
  std::uint32_t mark = 0;
};

class QuickHull {
 public:
  explicit QuickHull(std::span<const Vec3> p) : p_(p) {}

  // The hull's triangles (alive faces) or false when the points are all coplanar.
  bool Run();
  const std::vector<Face>& faces() const { return faces_; }

 private:
  bool Simplex(std::uint32_t s[4]) const;
  std::uint32_t NewFace(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  // Whether point i is strictly above face f (the exact sign); det is the filter's value.
  bool Above(const Face& f, const Vec3& q, double& det) const;
  void Assign(const Conflict& c, const std::uint32_t* faces, std::size_t count);
  // Adds point apex, strictly above face f0, passing the visible faces' points on.
  void AddPoint(std::uint32_t f0, std::uint32_t apex);
  // The input's extreme points along 26 directions, the simplex's first.
  std::vector<std::uint32_t> Extremes() const;
  // Passes every point to the first of `faces` it is strictly above.
  void AssignAll(const std::vector<std::uint32_t>& faces);

  std::span<const Vec3> p_;
  std::vector<Face> faces_;
  std::vector<std::uint32_t> free_, stack_;
  // Scratch of AddPoint, kept to reuse their storage.
  std::vector<std::uint32_t> visible_, newFaces_, horizonFrom_, horizonEdge_;
  std::vector<std::uint32_t> startFace_, endFace_;
  std::uint32_t markCounter_ = 0;
};

std::uint32_t QuickHull::NewFace(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  std::uint32_t id;
  if (!free_.empty()) {
    id = free_.back();
    free_.pop_back();
  } else {
    id = static_cast<std::uint32_t>(faces_.size());
    faces_.emplace_back();
  }
  Face& f = faces_[id];
  f.conflicts.clear();  // keeps the storage of the slot's previous face
  f.farthest = kNone;
  f.farthestDet = 0.0;
  f.alive = true;
  f.mark = 0;
  f.v[0] = a, f.v[1] = b, f.v[2] = c;
  const Vec3 w = p_[b] - p_[a], t = p_[c] - p_[a];
  const Vec3 pp(w.y * t.z, w.z * t.x, w.x * t.y), qq(w.z * t.y, w.x * t.z, w.y * t.x);
  f.normal = pp - qq;
  f.magnitude = glm::abs(pp) + glm::abs(qq);
  return id;
}

bool QuickHull::Above(const Face& f, const Vec3& q, double& det) const {
  // PlaneSide::TryFast on the stored plane, the exact Orient3d when it cannot decide.
  const Vec3& a = p_[f.v[0]];
  const Vec3 u = q - a;
  det = u.x * f.normal.x + u.y * f.normal.y + u.z * f.normal.z;
  const Vec3 au = glm::abs(u);
  const double permanent = au.x * f.magnitude.x + au.y * f.magnitude.y + au.z * f.magnitude.z;
  const double bound = internal::kOrient3dBound * permanent +
                       64.0 * internal::kPredicateTiny * (au.x + au.y + au.z + 1.0);
  if (det > bound) return true;
  if (-det > bound) return false;
  return internal::Orient3dExact(a, p_[f.v[1]], p_[f.v[2]], q) == Sign::kPositive;
}

void QuickHull::Assign(const Conflict& c, const std::uint32_t* faces, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) {
    Face& f = faces_[faces[k]];
    double det;
    if (!Above(f, c.p, det)) continue;
    f.conflicts.push_back(c);
    if (f.farthest == kNone || det > f.farthestDet) f.farthest = c.index, f.farthestDet = det;
    return;
  }
  // Not strictly above any face: inside or on the hull, never a vertex.
}

bool QuickHull::Simplex(std::uint32_t s[4]) const {
  const std::uint32_t n = static_cast<std::uint32_t>(p_.size());
  if (n < 4) return false;
  // Extremes along x, then the farthest from the line and the plane (floating point picks,
  // exact checks, an exact scan when the picks are degenerate).
  std::uint32_t lo = 0, hi = 0;
  for (std::uint32_t i = 1; i < n; ++i) {
    if (p_[i].x < p_[lo].x || (p_[i].x == p_[lo].x && p_[i].y < p_[lo].y)) lo = i;
    if (p_[i].x > p_[hi].x || (p_[i].x == p_[hi].x && p_[i].y > p_[hi].y)) hi = i;
  }
  if (p_[lo] == p_[hi]) {
    hi = kNone;
    for (std::uint32_t i = 0; i < n && hi == kNone; ++i)
      if (p_[i] != p_[lo]) hi = i;
    if (hi == kNone) return false;
  }
  const Vec3 a = p_[lo], d = p_[hi] - a;
  std::uint32_t c = kNone;
  double best = -1.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec3 cr = glm::cross(d, p_[i] - a);
    const double v = glm::dot(cr, cr);
    if (v > best) best = v, c = i;
  }
  if (Collinear(a, p_[hi], p_[c])) {
    c = kNone;
    for (std::uint32_t i = 0; i < n && c == kNone; ++i)
      if (!Collinear(a, p_[hi], p_[i])) c = i;
    if (c == kNone) return false;
  }
  const PlaneSide side(a, p_[hi], p_[c]);
  std::uint32_t e = kNone;
  best = -1.0;
  const Vec3 nrm = glm::cross(d, p_[c] - a);
  for (std::uint32_t i = 0; i < n; ++i) {
    const double v = std::fabs(glm::dot(nrm, p_[i] - a));
    if (v > best) best = v, e = i;
  }
  if (side(p_[e]) == Sign::kZero) {
    e = kNone;
    for (std::uint32_t i = 0; i < n && e == kNone; ++i)
      if (side(p_[i]) != Sign::kZero) e = i;
    if (e == kNone) return false;
  }
  s[0] = lo, s[1] = hi, s[2] = c, s[3] = e;
  // Outward faces need the fourth point below the first face.
  if (side(p_[e]) == Sign::kPositive) std::swap(s[1], s[2]);
  return true;
}

bool QuickHull::Run() {
  std::uint32_t s[4];
  if (!Simplex(s)) return false;
  // Faces 0..3: (0 1 2), (0 3 1), (1 3 2), (2 3 0), each counter-clockwise from outside.
  const std::uint32_t f0 = NewFace(s[0], s[1], s[2]);
  const std::uint32_t f1 = NewFace(s[0], s[3], s[1]);
  const std::uint32_t f2 = NewFace(s[1], s[3], s[2]);
  const std::uint32_t f3 = NewFace(s[2], s[3], s[0]);
  auto link = [&](std::uint32_t f, std::uint32_t a0, std::uint32_t a1, std::uint32_t a2) {
    faces_[f].adj[0] = a0, faces_[f].adj[1] = a1, faces_[f].adj[2] = a2;
  };
  link(f0, f1, f2, f3);  // edges 0-1, 1-2, 2-0
  link(f1, f3, f2, f0);  // edges 0-3, 3-1, 1-0
  link(f2, f1, f3, f0);  // edges 1-3, 3-2, 2-1
  link(f3, f2, f1, f0);  // edges 2-3, 3-0, 0-2
  startFace_.assign(p_.size(), kNone);
  endFace_.assign(p_.size(), kNone);
  // The hull of the extremes along 26 directions first (Akl-Toussaint): most points of a solid
  // point cloud fall inside it and are dropped in one pass, before any conflict list exists.
  for (std::uint32_t e : Extremes())
    for (std::uint32_t f = 0; f < faces_.size(); ++f) {
      double det;
      if (faces_[f].alive && Above(faces_[f], p_[e], det)) {
        AddPoint(f, e);
        break;
      }
    }
  std::vector<std::uint32_t> initial;
  for (std::uint32_t f = 0; f < faces_.size(); ++f)
    if (faces_[f].alive) initial.push_back(f);
  AssignAll(initial);
  for (std::uint32_t f : initial)
    if (!faces_[f].conflicts.empty()) stack_.push_back(f);
  while (!stack_.empty()) {
    const std::uint32_t f = stack_.back();
    stack_.pop_back();
    if (faces_[f].alive && !faces_[f].conflicts.empty()) AddPoint(f, faces_[f].farthest);
  }
  return true;
}

void QuickHull::AssignAll(const std::vector<std::uint32_t>& faces) {
  // Most points of a solid cloud are inside these faces. One bound per face, for the largest
  // |point - corner| over the input's box, lets a plain (vectorised) loop certify that a point
  // is below every face; the other points take the exact route of Assign. Vertices and their
  // duplicates are above no face, so every point can be passed.
  Vec3 lo = p_[0], hi = p_[0];
  for (const Vec3& q : p_) lo = glm::min(lo, q), hi = glm::max(hi, q);
  const std::size_t m = faces.size();
  std::vector<double> ax(m), ay(m), az(m), nx(m), ny(m), nz(m), bound(m);
  for (std::size_t k = 0; k < m; ++k) {
    const Face& f = faces_[faces[k]];
    const Vec3& a = p_[f.v[0]];
    const Vec3 e = glm::max(hi - a, a - lo);
    ax[k] = a.x, ay[k] = a.y, az[k] = a.z, nx[k] = f.normal.x, ny[k] = f.normal.y,
    nz[k] = f.normal.z;
    bound[k] = internal::kOrient3dBound * glm::dot(e, f.magnitude) +
               64.0 * internal::kPredicateTiny * (e.x + e.y + e.z + 1.0);
  }
  for (std::uint32_t i = 0; i < p_.size(); ++i) {
    const Vec3 q = p_[i];
    int inside = 1;
    for (std::size_t k = 0; k < m; ++k) {
      const double det = (q.x - ax[k]) * nx[k] + (q.y - ay[k]) * ny[k] + (q.z - az[k]) * nz[k];
      inside &= det < -bound[k];
    }
    if (!inside) Assign({q, i}, faces.data(), m);
  }
}

std::vector<std::uint32_t> QuickHull::Extremes() const {
  // 13 directions (axes, face and corner diagonals), a minimum and a maximum along each.
  constexpr int kDirs = 13;
  Vec3 dirs[kDirs];
  int k = 0;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x > 0 || (x == 0 && (y > 0 || (y == 0 && z > 0)))) dirs[k++] = Vec3(x, y, z);
  std::uint32_t lo[kDirs] = {}, hi[kDirs] = {};
  double loV[kDirs], hiV[kDirs];
  for (int d = 0; d < kDirs; ++d) loV[d] = hiV[d] = glm::dot(dirs[d], p_[0]);
  for (std::uint32_t i = 1; i < p_.size(); ++i)
    for (int d = 0; d < kDirs; ++d) {
      const double v = glm::dot(dirs[d], p_[i]);
      if (v < loV[d]) loV[d] = v, lo[d] = i;
      if (v > hiV[d]) hiV[d] = v, hi[d] = i;
    }
  std::vector<std::uint32_t> out(lo, lo + kDirs);
  out.insert(out.end(), hi, hi + kDirs);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void QuickHull::AddPoint(std::uint32_t f0, std::uint32_t apex) {
  markCounter_ += 2;
  const std::uint32_t visibleMark = markCounter_, hiddenMark = markCounter_ + 1;
  // The faces apex is strictly above: a disk around f0, found across edges. Each face is
  // tested once; an edge from a visible face to a hidden one is on the horizon.
  visible_.assign(1, f0);
  faces_[f0].mark = visibleMark;
  horizonFrom_.clear();
  horizonEdge_.clear();
  for (std::size_t k = 0; k < visible_.size(); ++k) {
    const std::uint32_t f = visible_[k];
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t g = faces_[f].adj[e];
      Face& gf = faces_[g];
      if (gf.mark == visibleMark) continue;
      double det;
      if (gf.mark != hiddenMark) {
        if (Above(gf, p_[apex], det)) {
          gf.mark = visibleMark;
          visible_.push_back(g);
          continue;
        }
        gf.mark = hiddenMark;
      }
      horizonFrom_.push_back(f);
      horizonEdge_.push_back(static_cast<std::uint32_t>(e));
    }
  }
  newFaces_.clear();
  for (std::size_t k = 0; k < horizonFrom_.size(); ++k) {
    const Face& f = faces_[horizonFrom_[k]];
    const int e = static_cast<int>(horizonEdge_[k]);
    const std::uint32_t g = f.adj[e];
    const std::uint32_t a = f.v[e], b = f.v[(e + 1) % 3];
    const std::uint32_t nf = NewFace(a, b, apex);
    Face& n = faces_[nf];
    n.adj[0] = g;
    Face& gf = faces_[g];
    for (int j = 0; j < 3; ++j)
      if (gf.adj[j] == horizonFrom_[k] && gf.v[j] == b) gf.adj[j] = nf;
    startFace_[a] = nf;
    endFace_[b] = nf;
    newFaces_.push_back(nf);
  }
  for (std::uint32_t nf : newFaces_) {
    Face& n = faces_[nf];
    n.adj[1] = startFace_[n.v[1]];  // edge b -> apex: the new face starting at b
    n.adj[2] = endFace_[n.v[0]];    // edge apex -> a: the new face ending at a
  }
  // The visible faces' points go to the new faces (or inside); the slots are reused later.
  for (std::uint32_t f : visible_) {
    Face& vf = faces_[f];
    vf.alive = false;
    for (const Conflict& c : vf.conflicts)
      if (c.index != apex) Assign(c, newFaces_.data(), newFaces_.size());
    vf.conflicts.clear();
  }
  for (std::uint32_t f : visible_) free_.push_back(f);
  for (std::uint32_t nf : newFaces_)
    if (!faces_[nf].conflicts.empty()) stack_.push_back(nf);
}

}  // namespace

Result<Mesh> ConvexHull3(std::span<const Vec3> points) {
  if (points.size() >= UINT32_MAX)
    return MakeError(ErrorCode::kInvalidArgument,
                     "hull: " + std::to_string(points.size()) + " points exceed the 2^32 limit");
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y) || !std::isfinite(points[i].z))
      return MakeError(ErrorCode::kInvalidArgument,
                       "hull: point " + std::to_string(i) + " is not finite");
  QuickHull qh(points);
  if (!qh.Run()) return Mesh{};
  std::vector<Triangle> tris;
  std::vector<Triangle> adj;
  for (const Face& f : qh.faces())
    if (f.alive) tris.push_back({f.v[0], f.v[1], f.v[2]});
  // Face ids to triangle ids for the adjacency.
  std::vector<std::uint32_t> slot(qh.faces().size(), UINT32_MAX);
  for (std::uint32_t i = 0, t = 0; i < qh.faces().size(); ++i)
    if (qh.faces()[i].alive) slot[i] = t++;
  for (const Face& f : qh.faces())
    if (f.alive) adj.push_back({slot[f.adj[0]], slot[f.adj[1]], slot[f.adj[2]]});
  return internal::MergeHullFacets(points, tris, adj);
}

Result<Mesh> ConvexHull3WithoutSlivers(std::span<const Vec3> points, double areaTolerance) {
  COONS_ASSIGN_OR_RETURN(Mesh hull, ConvexHull3(points));
  // Each round drops at least one corner (every sliver's widest-angle corner at once), so the
  // loop ends within the corner count, after a few rounds in practice.
  std::vector<bool> drop;
  while (!hull.Empty()) {
    Vec3 lo = hull.positions[0], hi = lo;
    for (const Vec3& p : hull.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const double diag2 = glm::dot(hi - lo, hi - lo);
    drop.assign(hull.positions.size(), false);
    bool any = false;
    for (const Triangle& t : hull.triangles) {
      const Vec3 &a = hull.positions[t[0]], &b = hull.positions[t[1]], &c = hull.positions[t[2]];
      if (glm::length(glm::cross(b - a, c - a)) > 2.0 * areaTolerance * diag2) continue;
      // The corner opposite the longest edge lies nearest the line of the other two.
      const double ea = glm::dot(c - b, c - b), eb = glm::dot(a - c, a - c),
                   ec = glm::dot(b - a, b - a);
      drop[ea >= eb && ea >= ec ? t[0] : (eb >= ec ? t[1] : t[2])] = true;
      any = true;
    }
    if (!any) break;
    std::vector<Vec3> rest;
    rest.reserve(hull.positions.size());
    for (std::uint32_t i = 0; i < hull.positions.size(); ++i)
      if (!drop[i]) rest.push_back(hull.positions[i]);
    COONS_ASSIGN_OR_RETURN(hull, ConvexHull3(rest));
  }
  return hull;
}

}  // namespace coons::kernel
