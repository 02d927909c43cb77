#include "coons/tessellate/extrusion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "coons/tessellate/region_triangulation.h"

namespace coons::tessellate {
namespace {

using kernel::Vec2;
using kernel::Vec3;

constexpr double kDegToRad = kernel::kPi / 180.0;
// Mesh indices are 32-bit; stay well inside.
constexpr double kMaxElements = 2147483647.0;

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Status CheckFragments(const Fragments& f, const char* what) {
  if (std::isnan(f.fn))
    return MakeError(ErrorCode::kInvalidArgument, std::string(what) + " $fn must be a number");
  if (!(f.fa > 0.0) || !std::isfinite(f.fa))
    return MakeError(ErrorCode::kInvalidArgument,
                     std::string(what) + " $fa must be > 0 (got " + Num(f.fa) + ")");
  if (!(f.fs > 0.0) || !std::isfinite(f.fs))
    return MakeError(ErrorCode::kInvalidArgument,
                     std::string(what) + " $fs must be > 0 (got " + Num(f.fs) + ")");
  return {};
}

// Checks the element counts before anything is allocated.
Status CheckCounts(double vertices, double triangles, std::uint64_t maxTriangles,
                   const std::string& what) {
  if (triangles > static_cast<double>(maxTriangles))
    return MakeError(ErrorCode::kLimitExceeded, what + " would make " + Num(triangles) +
                                                    " triangles, over the limit of " +
                                                    std::to_string(maxTriangles));
  if (vertices > kMaxElements || triangles > kMaxElements)
    return MakeError(ErrorCode::kLimitExceeded, what + " would make " + Num(vertices) +
                                                    " vertices and " + Num(triangles) +
                                                    " triangles, over the mesh limit of 2^31");
  return {};
}

// A count computed in double (ceil of some length ratio), clamped before the conversion.
double ClampCount(double v) {
  if (!(v >= 1.0)) return 1.0;
  return std::min(v, static_cast<double>(std::numeric_limits<std::uint32_t>::max()));
}

// OpenSCAD 2021.01's Calc::get_helix_slices.
double HelixSlices(double r2, double height, double twist, const Fragments& f) {
  twist = std::fabs(twist);
  const double minSlices = std::max(std::ceil(twist / 120.0), 1.0);
  if (std::sqrt(r2) < kGridFine || !std::isfinite(f.fn)) return minSlices;
  if (f.fn > 0.0) return std::max(std::ceil(twist / 360.0 * f.fn), minSlices);
  const double t = twist * kDegToRad;
  const double c = height / t;
  const double arc = t * std::sqrt(r2 + c * c);
  return std::max(std::min(std::ceil(twist / f.fa), std::ceil(arc / f.fs)), minSlices);
}

double ArchimedesLength(double a, double theta) {
  return 0.5 * a * (theta * std::sqrt(1 + theta * theta) + std::asinh(theta));
}

// OpenSCAD 2021.01's Calc::get_conical_helix_slices (uniform scale != 1 with twist): the
// length of the vertex path, an Archimedes spiral section lifted by the height.
double ConicalHelixSlices(double r2, double height, double twist, double scale,
                          const Fragments& f) {
  twist = std::fabs(twist);
  const double r = std::sqrt(r2);
  const double minSlices = std::max(std::ceil(twist / 120.0), 1.0);
  if (r < kGridFine || !std::isfinite(f.fn)) return minSlices;
  if (f.fn > 0.0) return std::max(std::ceil(twist * f.fn / 360), minSlices);
  const double rads = twist * kDegToRad;
  const double angleEnd = scale > 1 ? rads * scale / (scale - 1) : rads / (1 - scale);
  const double angleStart = angleEnd - rads;
  const double a = r / angleEnd;
  const double spiral = ArchimedesLength(a, angleEnd) - ArchimedesLength(a, angleStart);
  const double total = std::sqrt(spiral * spiral + height * height);
  return std::max(std::min(std::ceil(twist / f.fa), std::ceil(total / f.fs)), minSlices);
}

// OpenSCAD 2021.01's Calc::get_diagonal_slices (scale x != y without twist).
double DiagonalSlices(double delta2, double height, const Fragments& f) {
  if (std::sqrt(delta2) < kGridFine || !std::isfinite(f.fn)) return 1.0;
  if (f.fn > 0.0) return std::max(std::trunc(f.fn), 1.0);
  return std::max(std::ceil(std::sqrt(delta2 + height * height) / f.fs), 1.0);
}

// OpenSCAD's sgn_vdiff: -1, 0 or 1 as |a| is shorter than, about equal to (10 ppm) or longer
// than |b|.
int CompareLengths(const Vec2& a, const Vec2& b) {
  const double la = std::sqrt(a.x * a.x + a.y * a.y);
  const double lb = std::sqrt(b.x * b.x + b.y * b.y);
  return 2 * std::fabs(la - lb) * 1e5 > la + lb ? (la < lb ? -1 : 1) : 0;
}

// The profile's vertices numbered outline after outline, as TriangulateRegion numbers them.
struct Numbering {
  std::vector<std::size_t> start;  // first index of each outline
  std::size_t count = 0;
};
Numbering Number(const kernel::Region2& r) {
  Numbering n;
  for (const kernel::Outline2& o : r.outlines) {
    n.start.push_back(n.count);
    n.count += o.size();
  }
  return n;
}

// Appends a triangle unless two corners are the same vertex (a collapsed quad half).
void Emit(kernel::Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (a == b || b == c || c == a) return;
  m.triangles.push_back({a, b, c});
}

}  // namespace

Status Validate(const LinearExtrudeSpec& s) {
  if (!std::isfinite(s.height) || s.height < 0.0)
    return MakeError(ErrorCode::kInvalidArgument,
                     "linear_extrude height must be >= 0 (got " + Num(s.height) + ")");
  if (!std::isfinite(s.twist))
    return MakeError(ErrorCode::kInvalidArgument,
                     "linear_extrude twist must be finite (got " + Num(s.twist) + ")");
  for (int i = 0; i < 2; ++i)
    if (!std::isfinite(s.scale[i]) || s.scale[i] < 0.0)
      return MakeError(ErrorCode::kInvalidArgument, "linear_extrude scale must be >= 0 (got [" +
                                                        Num(s.scale.x) + ", " + Num(s.scale.y) +
                                                        "])");
  const double len = std::sqrt(s.direction.x * s.direction.x + s.direction.y * s.direction.y +
                               s.direction.z * s.direction.z);
  if (!std::isfinite(len) || std::fabs(len - 1.0) > 1e-9)
    return MakeError(
        ErrorCode::kInvalidArgument,
        "linear_extrude direction must be a unit vector (got length " + Num(len) + ")");
  return CheckFragments(s.fragments, "linear_extrude");
}

Status Validate(const RotateExtrudeSpec& s) {
  if (!std::isfinite(s.angle) || std::fabs(s.angle) > 360.0)
    return MakeError(ErrorCode::kInvalidArgument,
                     "rotate_extrude angle must be in [-360, 360] (got " + Num(s.angle) + ")");
  if (!std::isfinite(s.start))
    return MakeError(ErrorCode::kInvalidArgument,
                     "rotate_extrude start must be finite (got " + Num(s.start) + ")");
  return CheckFragments(s.fragments, "rotate_extrude");
}

std::uint32_t LinearExtrudeSlices(const kernel::Region2& profile, const LinearExtrudeSpec& spec) {
  if (spec.slices > 0) return spec.slices;
  const double height = spec.height * spec.direction.z;
  const double sx = spec.scale.x, sy = spec.scale.y;
  double slices = 1.0;
  if (spec.twist != 0.0) {
    double r2 = 0.0;
    for (const kernel::Outline2& o : profile.outlines)
      for (const Vec2& v : o) r2 = std::fmax(r2, v.x * v.x + v.y * v.y);
    // OpenSCAD 2021.01 takes the plain helix for non-uniform scale too.
    slices = (sx == 1.0 && sy == 1.0) || sx != sy
                 ? HelixSlices(r2, height, spec.twist, spec.fragments)
                 : ConicalHelixSlices(r2, height, spec.twist, sx, spec.fragments);
  } else if (sx != sy) {
    double d2 = 0.0;
    for (const kernel::Outline2& o : profile.outlines)
      for (const Vec2& v : o) {
        const Vec2 d = v - v * spec.scale;
        d2 = std::fmax(d2, d.x * d.x + d.y * d.y);
      }
    slices = DiagonalSlices(d2, height, spec.fragments);
  }
  return static_cast<std::uint32_t>(ClampCount(slices));
}

std::uint32_t RotateExtrudeFragments(const kernel::Region2& profile,
                                     const RotateExtrudeSpec& spec) {
  double minX = 0.0, maxX = 0.0;
  for (const kernel::Outline2& o : profile.outlines)
    for (const Vec2& v : o) {
      minX = std::fmin(minX, v.x);
      maxX = std::fmax(maxX, v.x);
    }
  const double n = FragmentCount(maxX - minX, spec.fragments) * std::fabs(spec.angle) / 360;
  return static_cast<std::uint32_t>(ClampCount(std::trunc(n)));
}

namespace {

// One layer's 2D transform: scale after rotation by -twist j/n, as OpenSCAD's
// Scaling(scale) * rotate_degrees(-rot).
struct Layer2 {
  double m00, m01, m10, m11;
  Vec2 Apply(const Vec2& p) const { return {m00 * p.x + m01 * p.y, m10 * p.x + m11 * p.y}; }
};
Layer2 LayerTransform(const LinearExtrudeSpec& s, std::uint32_t j, std::uint32_t n) {
  const double rot = -(s.twist * j / n);
  const double c = kernel::CosDegrees(rot), sn = kernel::SinDegrees(rot);
  const double sx = 1 - (1 - s.scale.x) * j / n;
  const double sy = 1 - (1 - s.scale.y) * j / n;
  return {sx * c, sx * -sn, sy * sn, sy * c};
}

// Splits the top edges of the last slice's triangles at the collapsed top's vertices lying
// inside them (a scale with one zero axis folds the top ring onto a line, where the two
// sides of the fold have different vertices).
void SplitFoldedTop(kernel::Mesh& m, std::size_t firstTriangle, std::uint32_t topBegin,
                    std::uint32_t topEnd) {
  std::vector<kernel::Triangle> tris(
      m.triangles.begin() + static_cast<std::ptrdiff_t>(firstTriangle), m.triangles.end());
  m.triangles.resize(firstTriangle);
  auto isTop = [&](std::uint32_t v) { return v >= topBegin && v < topEnd; };
  for (const kernel::Triangle& t : tris) {
    int k = 0;
    for (; k < 3; ++k)
      if (isTop(t[k]) && isTop(t[(k + 1) % 3])) break;
    if (k == 3) {
      m.triangles.push_back(t);
      continue;
    }
    const std::uint32_t a = t[k], b = t[(k + 1) % 3], u = t[(k + 2) % 3];
    const Vec3 pa = m.positions[a], ab = m.positions[b] - pa;
    const double len2 = glm::dot(ab, ab);
    std::vector<std::pair<double, std::uint32_t>> inner;
    for (std::uint32_t v = topBegin; v < topEnd; ++v) {
      if (v == a || v == b) continue;
      const Vec3 av = m.positions[v] - pa;
      const double along = glm::dot(av, ab);
      if (along <= 0.0 || along >= len2) continue;
      if (glm::length(glm::cross(av, ab)) > 1e-12 * len2) continue;
      inner.push_back({along, v});
    }
    std::sort(inner.begin(), inner.end());
    std::uint32_t from = a;
    for (const auto& [along, v] : inner) {
      Emit(m, u, from, v);
      from = v;
    }
    Emit(m, u, from, b);
  }
}

// The top vertices of outline `o` when a scale axis is 0: the outline collapses onto a point
// (both axes) or a segment, and vertices that land on the same spot (up to the rounding of
// the symmetric points' coordinates) are one vertex.
void CollapsedTop(const kernel::Outline2& o, const Layer2& xf, const Vec3& offset,
                  const Vec2& scale, std::vector<Vec3>& positions, std::uint32_t* top) {
  std::vector<std::pair<double, std::size_t>> along(o.size());
  double extent = 0.0;
  for (std::size_t i = 0; i < o.size(); ++i) {
    const Vec2 p = xf.Apply(o[i]);
    const double c = scale.x == 0.0 && scale.y == 0.0 ? 0.0 : scale.x == 0.0 ? p.y : p.x;
    along[i] = {c, i};
    extent = std::max(extent, std::fabs(c));
  }
  std::sort(along.begin(), along.end());
  std::vector<std::size_t> rep(o.size());
  for (std::size_t s = 0; s < along.size();) {
    std::size_t e = s + 1;
    while (e < along.size() && along[e].first - along[e - 1].first <= 1e-9 * extent) ++e;
    std::size_t first = along[s].second;
    for (std::size_t m = s; m < e; ++m) first = std::min(first, along[m].second);
    for (std::size_t m = s; m < e; ++m) rep[along[m].second] = first;
    s = e;
  }
  for (std::size_t i = 0; i < o.size(); ++i) {
    if (rep[i] != i) continue;
    const Vec2 p = xf.Apply(o[i]);
    top[i] = static_cast<std::uint32_t>(positions.size());
    positions.push_back(Vec3(p.x + offset.x, p.y + offset.y, offset.z));
  }
  for (std::size_t i = 0; i < o.size(); ++i) top[i] = top[rep[i]];
}

}  // namespace

Result<kernel::Mesh> LinearExtrudeMesh(const kernel::Region2& given, const LinearExtrudeSpec& spec,
                                       std::uint64_t maxTriangles) {
  COONS_RETURN_IF_ERROR(Validate(spec));
  kernel::Mesh mesh;
  if (!(spec.height * spec.direction.z > 0.0) || given.Empty()) return mesh;
  if (!given.sanitized)
    return MakeError(ErrorCode::kInvalidArgument,
                     "linear_extrude needs a sanitized profile (simple outlines, CCW outer "
                     "boundaries, CW holes)");
  const kernel::Region2 profile = JoinTouchingOutlines(given);
  const std::uint32_t n = LinearExtrudeSlices(profile, spec);
  const Numbering num = Number(profile);
  const double count = static_cast<double>(num.count);
  const double caps = 2.0 * (count + 2.0 * static_cast<double>(profile.outlines.size()));
  COONS_RETURN_IF_ERROR(CheckCounts(count * (static_cast<double>(n) + 1.0),
                                    2.0 * count * static_cast<double>(n) + caps, maxTriangles,
                                    "linear_extrude of " + std::to_string(num.count) +
                                        " vertices in " + std::to_string(n) + " slices"));
  COONS_ASSIGN_OR_RETURN(std::vector<kernel::Triangle> capTris, TriangulateRegion(profile));

  const Vec3 full = spec.direction * spec.height;
  const Vec3 h1 = spec.center ? -full / 2.0 : Vec3(0.0);
  const Vec3 h2 = spec.center ? full / 2.0 : full;
  const bool collapsed = spec.scale.x == 0.0 || spec.scale.y == 0.0;
  // Layer j's vertex of profile vertex g; the collapsed top merges coincident vertices of
  // one outline (one apex for scale 0).
  std::vector<std::uint32_t> top(num.count);
  mesh.positions.reserve(num.count * (static_cast<std::size_t>(n) + 1));
  for (std::uint32_t j = 0; j <= n; ++j) {
    const Layer2 xf = LayerTransform(spec, j, n);
    const Vec3 offset = h1 + (h2 - h1) * static_cast<double>(j) / static_cast<double>(n);
    for (std::size_t k = 0; k < profile.outlines.size(); ++k) {
      const kernel::Outline2& o = profile.outlines[k];
      if (j == n && collapsed) {
        CollapsedTop(o, xf, offset, spec.scale, mesh.positions, &top[num.start[k]]);
        continue;
      }
      for (std::size_t i = 0; i < o.size(); ++i) {
        const Vec2 p = xf.Apply(o[i]);
        if (j == n) top[num.start[k] + i] = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(Vec3(p.x + offset.x, p.y + offset.y, offset.z));
      }
    }
  }
  const std::uint32_t topBegin = static_cast<std::uint32_t>(num.count) * n;
  auto at = [&](std::uint32_t j, std::size_t g) {
    return j == n ? top[g] : static_cast<std::uint32_t>(j * num.count + g);
  };

  mesh.triangles.reserve(static_cast<std::size_t>(2.0 * count * n + caps));
  for (std::uint32_t j = 0; j < n; ++j) {
    const Layer2 lo = LayerTransform(spec, j, n), hi = LayerTransform(spec, j + 1, n);
    const bool backTwist = spec.twist * (j + 1) / n <= spec.twist * j / n;
    const bool zeroTop = j + 1 == n && collapsed;
    const std::size_t firstTriangle = mesh.triangles.size();
    for (std::size_t k = 0; k < profile.outlines.size(); ++k) {
      const kernel::Outline2& o = profile.outlines[k];
      // Equal diagonals: OpenSCAD's tie-break by twist direction and hole.
      const bool flip = (kernel::SignedArea(o) < 0.0) != backTwist;
      for (std::size_t i = 0; i < o.size(); ++i) {
        const std::size_t p = num.start[k] + i, c = num.start[k] + (i + 1) % o.size();
        const Vec2 p1 = lo.Apply(o[i]), c1 = lo.Apply(o[(i + 1) % o.size()]);
        const Vec2 p2 = hi.Apply(o[i]), c2 = hi.Apply(o[(i + 1) % o.size()]);
        const int diff = CompareLengths(p1 - c2, c1 - p2);
        const bool splitFirst = diff == -1 || (diff == 0 && !flip);
        const std::uint32_t bp = at(j, p), bc = at(j, c), tp = at(j + 1, p), tc = at(j + 1, c);
        if (splitFirst != zeroTop) {  // diagonal bp-tc
          Emit(mesh, bp, bc, tc);
          Emit(mesh, bp, tc, tp);
        } else {  // diagonal bc-tp
          Emit(mesh, bp, bc, tp);
          Emit(mesh, bc, tc, tp);
        }
      }
    }
    if (zeroTop && (spec.scale.x != 0.0 || spec.scale.y != 0.0))
      SplitFoldedTop(mesh, firstTriangle, topBegin,
                     static_cast<std::uint32_t>(mesh.positions.size()));
  }
  for (const kernel::Triangle& t : capTris) Emit(mesh, at(0, t[0]), at(0, t[2]), at(0, t[1]));
  if (!collapsed)
    for (const kernel::Triangle& t : capTris) Emit(mesh, at(n, t[0]), at(n, t[1]), at(n, t[2]));
  return mesh;
}

Result<kernel::Mesh> RotateExtrudeMesh(const kernel::Region2& given, const RotateExtrudeSpec& spec,
                                       std::uint64_t maxTriangles) {
  COONS_RETURN_IF_ERROR(Validate(spec));
  kernel::Mesh mesh;
  if (given.Empty() || spec.angle == 0.0) return mesh;  // OpenSCAD draws nothing for 0
  if (!given.sanitized)
    return MakeError(ErrorCode::kInvalidArgument,
                     "rotate_extrude needs a sanitized profile (simple outlines, CCW outer "
                     "boundaries, CW holes)");
  const kernel::Region2 profile = JoinTouchingOutlines(given);
  double minX = 0.0, maxX = 0.0;
  for (const kernel::Outline2& o : profile.outlines)
    for (const Vec2& v : o) {
      minX = std::fmin(minX, v.x);
      maxX = std::fmax(maxX, v.x);
    }
  if (minX < 0.0 && maxX > 0.0) {
    char range[96];
    std::snprintf(range, sizeof range, "%.2f -> %.2f", minX, maxX);
    return MakeError(ErrorCode::kInvalidArgument,
                     std::string("all points for rotate_extrude() must have the same X "
                                 "coordinate sign (range is ") +
                         range + ")");
  }
  if (maxX - minX == 0.0) return mesh;  // the profile lies on the axis: no volume
  const std::uint32_t n = RotateExtrudeFragments(profile, spec);
  const bool closed = std::fabs(spec.angle) == 360.0;
  const std::uint32_t rings = closed ? n : n + 1;
  const Numbering num = Number(profile);
  // Profile vertices on the axis are one vertex for every ring.
  std::vector<std::uint32_t> axisIndex(num.count, UINT32_MAX);
  std::vector<std::uint32_t> ringSlot(num.count, 0);
  std::uint32_t offAxis = 0;
  for (std::size_t k = 0; k < profile.outlines.size(); ++k)
    for (std::size_t i = 0; i < profile.outlines[k].size(); ++i) {
      const Vec2& v = profile.outlines[k][i];
      const std::size_t g = num.start[k] + i;
      if (v.x == 0.0) {
        axisIndex[g] = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(Vec3(0.0, 0.0, v.y));
      } else {
        ringSlot[g] = offAxis++;
      }
    }
  // Closed, a profile vertex that touches the axis between two off-axis edges is the tip of
  // two cones: one vertex for each, so that the mesh stays vertex-manifold.
  std::vector<std::uint32_t> axisOut = axisIndex;
  if (closed)
    for (std::size_t k = 0; k < profile.outlines.size(); ++k) {
      const kernel::Outline2& o = profile.outlines[k];
      for (std::size_t i = 0; i < o.size(); ++i)
        if (o[i].x == 0.0 && o[(i + o.size() - 1) % o.size()].x != 0.0 &&
            o[(i + 1) % o.size()].x != 0.0) {
          axisOut[num.start[k] + i] = static_cast<std::uint32_t>(mesh.positions.size());
          mesh.positions.push_back(Vec3(0.0, 0.0, o[i].y));
        }
    }
  const double count = static_cast<double>(num.count);
  const double caps =
      closed ? 0.0 : 2.0 * (count + 2.0 * static_cast<double>(profile.outlines.size()));
  COONS_RETURN_IF_ERROR(
      CheckCounts(static_cast<double>(offAxis) * rings + static_cast<double>(mesh.positions.size()),
                  2.0 * count * n + caps, maxTriangles,
                  "rotate_extrude of " + std::to_string(num.count) + " vertices in " +
                      std::to_string(n) + " fragments"));
  std::vector<kernel::Triangle> capTris;
  if (!closed) {
    COONS_ASSIGN_OR_RETURN(capTris, TriangulateRegion(profile));
  }
  const std::uint32_t ringBase = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.positions.reserve(ringBase + static_cast<std::size_t>(offAxis) * rings);
  for (std::uint32_t j = 0; j < rings; ++j) {
    const double a = spec.start + j * spec.angle / n;
    const double c = kernel::CosDegrees(a), s = kernel::SinDegrees(a);
    for (std::size_t k = 0; k < profile.outlines.size(); ++k)
      for (const Vec2& v : profile.outlines[k])
        if (v.x != 0.0) mesh.positions.push_back(Vec3(v.x * c, v.x * s, v.y));
  }
  auto at = [&](std::uint32_t j, std::size_t g) {
    if (axisIndex[g] != UINT32_MAX) return axisIndex[g];
    if (j == rings) j = 0;  // closed: the last ring is the first
    return ringBase + j * offAxis + ringSlot[g];
  };
  // The start of an outline edge (the second cone of a touching vertex).
  auto from = [&](std::uint32_t j, std::size_t g) {
    return axisOut[g] != UINT32_MAX ? axisOut[g] : at(j, g);
  };
  mesh.triangles.reserve(static_cast<std::size_t>(2.0 * count * n + caps));
  for (std::size_t k = 0; k < profile.outlines.size(); ++k) {
    const std::size_t size = profile.outlines[k].size();
    for (std::size_t i = 0; i < size; ++i) {
      const std::size_t p = num.start[k] + i, c = num.start[k] + (i + 1) % size;
      for (std::uint32_t j = 0; j < n; ++j) {
        Emit(mesh, from(j, p), at(j + 1, c), at(j, c));
        Emit(mesh, from(j, p), from(j + 1, p), at(j + 1, c));
      }
    }
  }
  for (const kernel::Triangle& t : capTris) Emit(mesh, at(0, t[0]), at(0, t[1]), at(0, t[2]));
  for (const kernel::Triangle& t : capTris) Emit(mesh, at(n, t[0]), at(n, t[2]), at(n, t[1]));
  // Built outward for a profile at x > 0 swept by a positive angle; either sign flip mirrors.
  if ((minX < 0.0) != (spec.angle < 0.0)) mesh.Flip();
  return mesh;
}

}  // namespace coons::tessellate
