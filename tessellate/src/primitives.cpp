#include "coons/tessellate/primitives.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>

#include "coons/kernel/format.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/polygon_triangulation.h"
#include "coons/tessellate/shapes.h"

namespace coons::tessellate {
namespace {

using kernel::Mesh;
using kernel::Vec3;

using kernel::FormatNumber;

Status NonNegative(const char* what, double v) {
  if (std::isnan(v) || std::isinf(v) || v < 0.0)
    return MakeError(ErrorCode::kInvalidArgument,
                     std::string(what) + " must be finite and >= 0 (got " + FormatNumber(v) + ")");
  return {};
}

Status CheckFragments(const Fragments& f) {
  if (!(f.fa > 0.0) || !std::isfinite(f.fa))
    return MakeError(ErrorCode::kInvalidArgument,
                     "$fa must be > 0 (got " + FormatNumber(f.fa) + ")");
  if (!(f.fs > 0.0) || !std::isfinite(f.fs))
    return MakeError(ErrorCode::kInvalidArgument,
                     "$fs must be > 0 (got " + FormatNumber(f.fs) + ")");
  if (std::isnan(f.fn) || f.fn < 0.0)
    return MakeError(ErrorCode::kInvalidArgument,
                     "$fn must be >= 0 (got " + FormatNumber(f.fn) + ")");
  return {};
}

// Circle points at angles 360 j / n, with OpenSCAD's degree-exact trigonometry.
void Circle(double r, int n, double z, std::vector<Vec3>& out) {
  for (const kernel::Vec2& p : CirclePoints(r, n)) out.emplace_back(p, z);
}

void Fan(std::uint32_t first, int n, bool reverse, Mesh& m) {
  for (int j = 1; j + 1 < n; ++j) {
    std::uint32_t a = first, b = first + j, c = first + j + 1;
    if (reverse) std::swap(b, c);
    m.triangles.push_back({a, b, c});
  }
}

// Makes neighbouring triangles agree in winding (breadth-first from each component's first
// triangle). Non-orientable or non-manifold configurations are left as they are.
void OrientConsistently(Mesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> edgeFaces;
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
      edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  auto hasDirected = [&](std::uint32_t t, std::uint32_t a, std::uint32_t b) {
    for (int k = 0; k < 3; ++k)
      if (m.triangles[t][k] == a && m.triangles[t][(k + 1) % 3] == b) return true;
    return false;
  };
  std::vector<char> seen(m.triangles.size(), 0);
  for (std::uint32_t start = 0; start < m.triangles.size(); ++start) {
    if (seen[start]) continue;
    seen[start] = 1;
    std::queue<std::uint32_t> q;
    q.push(start);
    while (!q.empty()) {
      std::uint32_t t = q.front();
      q.pop();
      for (int k = 0; k < 3; ++k) {
        std::uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
        const auto& faces = edgeFaces[{std::min(a, b), std::max(a, b)}];
        if (faces.size() != 2) continue;
        std::uint32_t u = faces[0] == t ? faces[1] : faces[0];
        if (seen[u]) continue;
        seen[u] = 1;
        if (hasDirected(u, a, b)) std::swap(m.triangles[u][1], m.triangles[u][2]);
        q.push(u);
      }
    }
  }
}

// Refuses a mesh whose vertex indices would not fit in 32 bits.
Status CheckIndexable(const char* what, int fragments, const MeshSize& size) {
  if (size.vertices <= UINT32_MAX) return {};
  return MakeError(ErrorCode::kUnsupported,
                   std::string(what) + " with " + std::to_string(fragments) +
                       " fragments would have " + std::to_string(size.vertices) +
                       " vertices, more than 32-bit mesh indices address");
}

}  // namespace

MeshSize EstimateMeshSize(const CubeSpec& s) {
  if (s.size.x == 0.0 || s.size.y == 0.0 || s.size.z == 0.0) return {};
  return {8, 12};
}

MeshSize EstimateMeshSize(const SphereSpec& s) {
  if (s.radius == 0.0) return {};
  const std::uint64_t n = static_cast<std::uint64_t>(FragmentCount(s.radius, s.fragments));
  const std::uint64_t rings = (n + 1) / 2;
  // Two fan caps of n - 2 triangles, and two triangles per segment between adjacent rings.
  return {rings * n, 2 * (n - 2) + 2 * n * (rings - 1)};
}

MeshSize EstimateMeshSize(const CylinderSpec& s) {
  if (s.height == 0.0 || (s.r1 == 0.0 && s.r2 == 0.0)) return {};
  const std::uint64_t n =
      static_cast<std::uint64_t>(FragmentCount(std::max(s.r1, s.r2), s.fragments));
  MeshSize size;
  // Per end: a ring with a fan cap and one side triangle per segment, or a lone apex.
  for (double r : {s.r1, s.r2}) {
    size.vertices += r > 0.0 ? n : 1;
    if (r > 0.0) size.triangles += (n - 2) + n;
  }
  return size;
}

MeshSize EstimateMeshSize(const PolyhedronSpec& s) {
  MeshSize size{s.points.size(), 0};
  for (const auto& face : s.faces)
    if (face.size() >= 3) size.triangles += face.size() - 2;
  return size;
}

MeshSize EstimateMeshSize(const TorusSpec& s) {
  if (s.minorRadius == 0.0) return {};
  const std::uint64_t n =
      static_cast<std::uint64_t>(FragmentCount(s.majorRadius + s.minorRadius, s.fragments));
  const std::uint64_t k = static_cast<std::uint64_t>(FragmentCount(s.minorRadius, s.fragments));
  return {n * k, 2 * n * k};
}

Status Validate(const CubeSpec& s) {
  COONS_RETURN_IF_ERROR(NonNegative("cube size x", s.size.x));
  COONS_RETURN_IF_ERROR(NonNegative("cube size y", s.size.y));
  return NonNegative("cube size z", s.size.z);
}

Status Validate(const SphereSpec& s) {
  COONS_RETURN_IF_ERROR(NonNegative("sphere radius", s.radius));
  return CheckFragments(s.fragments);
}

Status Validate(const CylinderSpec& s) {
  COONS_RETURN_IF_ERROR(NonNegative("cylinder height", s.height));
  COONS_RETURN_IF_ERROR(NonNegative("cylinder r1", s.r1));
  COONS_RETURN_IF_ERROR(NonNegative("cylinder r2", s.r2));
  return CheckFragments(s.fragments);
}

Status Validate(const PolyhedronSpec& s) {
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Vec3& p = s.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return MakeError(ErrorCode::kInvalidArgument,
                       "polyhedron point " + std::to_string(i) + " is not finite (got [" +
                           FormatNumber(p.x) + ", " + FormatNumber(p.y) + ", " + FormatNumber(p.z) +
                           "])");
  }
  for (std::size_t f = 0; f < s.faces.size(); ++f)
    for (std::uint32_t v : s.faces[f])
      if (v >= s.points.size())
        return MakeError(ErrorCode::kInvalidArgument,
                         "polyhedron face " + std::to_string(f) + " has point index " +
                             std::to_string(v) + " out of range (" +
                             std::to_string(s.points.size()) + " points)");
  return {};
}

Status Validate(const TorusSpec& s) {
  COONS_RETURN_IF_ERROR(NonNegative("torus major radius", s.majorRadius));
  COONS_RETURN_IF_ERROR(NonNegative("torus minor radius", s.minorRadius));
  if (s.minorRadius > 0.0 && !(s.minorRadius < s.majorRadius))
    return MakeError(ErrorCode::kInvalidArgument,
                     "torus minor radius (" + FormatNumber(s.minorRadius) +
                         ") must be < major radius (" + FormatNumber(s.majorRadius) + ")");
  return CheckFragments(s.fragments);
}

Result<Mesh> TorusMesh(const TorusSpec& s) {
  COONS_RETURN_IF_ERROR(Validate(s));
  Mesh m;
  if (s.minorRadius == 0.0) return m;
  const int n = FragmentCount(s.majorRadius + s.minorRadius, s.fragments);
  const int k = FragmentCount(s.minorRadius, s.fragments);
  COONS_RETURN_IF_ERROR(CheckIndexable("torus", std::max(n, k), EstimateMeshSize(s)));
  for (int i = 0; i < n; ++i) {
    const double theta = 360.0 * i / n;
    for (int j = 0; j < k; ++j) {
      const double phi = 360.0 * j / k;
      const double rr = s.majorRadius + s.minorRadius * kernel::CosDegrees(phi);
      m.positions.emplace_back(rr * kernel::CosDegrees(theta), rr * kernel::SinDegrees(theta),
                               s.minorRadius * kernel::SinDegrees(phi));
    }
  }
  // Unsigned: n * k may pass INT_MAX (CheckIndexable allows up to UINT32_MAX).
  auto at = [n, k](int i, int j) {
    return static_cast<std::uint32_t>(i % n) * static_cast<std::uint32_t>(k) +
           static_cast<std::uint32_t>(j % k);
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

Result<Mesh> CubeMesh(const CubeSpec& s) {
  COONS_RETURN_IF_ERROR(Validate(s));
  Mesh m;
  if (s.size.x == 0.0 || s.size.y == 0.0 || s.size.z == 0.0) return m;
  Vec3 lo = s.center ? -0.5 * s.size : Vec3(0.0);
  Vec3 hi = lo + s.size;
  for (int i = 0; i < 8; ++i)
    m.positions.emplace_back((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
  // Each face as a CCW quad seen from outside, split along its first diagonal.
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

Result<Mesh> SphereMesh(const SphereSpec& s) {
  COONS_RETURN_IF_ERROR(Validate(s));
  Mesh m;
  if (s.radius == 0.0) return m;
  const int n = FragmentCount(s.radius, s.fragments);
  COONS_RETURN_IF_ERROR(CheckIndexable("sphere", n, EstimateMeshSize(s)));
  const int rings = (n + 1) / 2;
  for (int i = 0; i < rings; ++i) {
    double phi = 180.0 * (i + 0.5) / rings;
    Circle(s.radius * kernel::SinDegrees(phi), n, s.radius * kernel::CosDegrees(phi), m.positions);
  }
  auto at = [n](int ring, int j) {
    return static_cast<std::uint32_t>(ring) * static_cast<std::uint32_t>(n) +
           static_cast<std::uint32_t>(j % n);
  };
  Fan(0, n, false, m);  // top cap faces +z
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  const std::uint32_t lastRing =
      static_cast<std::uint32_t>(rings - 1) * static_cast<std::uint32_t>(n);
  Fan(lastRing, n, true, m);  // bottom cap faces -z
  return m;
}

Result<Mesh> CylinderMesh(const CylinderSpec& s) {
  COONS_RETURN_IF_ERROR(Validate(s));
  Mesh m;
  if (s.height == 0.0 || (s.r1 == 0.0 && s.r2 == 0.0)) return m;
  const int n = FragmentCount(std::max(s.r1, s.r2), s.fragments);
  const double z1 = s.center ? -s.height / 2 : 0.0, z2 = s.center ? s.height / 2 : s.height;
  // Bottom ring (or apex) first, then top ring (or apex).
  std::uint32_t bottom = 0, top;
  if (s.r1 > 0.0)
    Circle(s.r1, n, z1, m.positions);
  else
    m.positions.emplace_back(0.0, 0.0, z1);
  top = static_cast<std::uint32_t>(m.positions.size());
  if (s.r2 > 0.0)
    Circle(s.r2, n, z2, m.positions);
  else
    m.positions.emplace_back(0.0, 0.0, z2);
  auto b = [&](int j) { return s.r1 > 0.0 ? bottom + static_cast<std::uint32_t>(j % n) : bottom; };
  auto t = [&](int j) { return s.r2 > 0.0 ? top + static_cast<std::uint32_t>(j % n) : top; };
  if (s.r1 > 0.0) Fan(bottom, n, true, m);
  for (int j = 0; j < n; ++j) {
    if (s.r1 > 0.0) m.triangles.push_back({b(j), b(j + 1), t(j + 1)});
    if (s.r2 > 0.0) m.triangles.push_back({b(j), t(j + 1), t(j)});
  }
  if (s.r2 > 0.0) Fan(top, n, false, m);
  return m;
}

Result<Mesh> PolyhedronMesh(const PolyhedronSpec& s) {
  COONS_RETURN_IF_ERROR(Validate(s));
  Mesh m;
  m.positions = s.points;
  for (const auto& face : s.faces) {
    std::vector<std::uint32_t> loop(face.rbegin(), face.rend());
    for (const kernel::Triangle& t : TriangulatePolygon(m.positions, loop))
      m.triangles.push_back(t);
  }
  if (m.triangles.empty()) return m;
  if (!kernel::IsConsistentlyOriented(m)) OrientConsistently(m);
  if (kernel::IsClosed(m) && kernel::IsConsistentlyOriented(m) && kernel::SignedVolume(m) < 0.0)
    m.Flip();
  return m;
}

}  // namespace coons::tessellate
