#include "coons/render/clipping.h"

#include <algorithm>

namespace coons::render {

double PlaneDistance(ClipPlane plane, const kernel::Vec4& p) {
  switch (plane) {
    case ClipPlane::kLeft:
      return p.w + p.x;
    case ClipPlane::kRight:
      return p.w - p.x;
    case ClipPlane::kBottom:
      return p.w + p.y;
    case ClipPlane::kTop:
      return p.w - p.y;
    case ClipPlane::kFar:
      return p.z;
    case ClipPlane::kNear:
      return p.w - p.z;
  }
  return 0.0;
}

unsigned OutCode(const kernel::Vec4& p) {
  unsigned code = 0;
  for (int i = 0; i < 6; ++i) {
    if (PlaneDistance(static_cast<ClipPlane>(i), p) < 0.0) code |= 1u << i;
  }
  return code;
}

namespace {

ClipVertex Lerp(const ClipVertex& in, const ClipVertex& out, double t, int n) {
  ClipVertex r;
  r.position = in.position + t * (out.position - in.position);
  for (int i = 0; i < n; ++i) {
    r.attributes[i] = in.attributes[i] + t * (out.attributes[i] - in.attributes[i]);
  }
  return r;
}

}  // namespace

std::vector<ClipVertex> ClipPolygonAgainst(const std::vector<ClipVertex>& poly, ClipPlane plane,
                                           int n) {
  std::vector<ClipVertex> out;
  if (poly.empty()) return out;
  out.reserve(poly.size() + 1);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const ClipVertex& a = poly[i];
    const ClipVertex& b = poly[(i + 1) % poly.size()];
    const double da = PlaneDistance(plane, a.position), db = PlaneDistance(plane, b.position);
    const bool ina = da >= 0.0, inb = db >= 0.0;
    if (ina) out.push_back(a);
    if (ina != inb) {
      // Always interpolate from the inside vertex toward the outside one, so that the
      // neighbour polygon sharing this edge gets bit-identical cut points.
      if (ina) {
        out.push_back(Lerp(a, b, da / (da - db), n));
      } else {
        out.push_back(Lerp(b, a, db / (db - da), n));
      }
    }
  }
  return out;
}

std::vector<ClipVertex> ClipPolygonToFrustum(const std::vector<ClipVertex>& polygon, int n) {
  std::vector<ClipVertex> poly = polygon;
  for (int p = 0; p < 6 && !poly.empty(); ++p) {
    poly = ClipPolygonAgainst(poly, static_cast<ClipPlane>(p), n);
  }
  if (poly.size() < 3) poly.clear();
  return poly;
}

bool ClipSegmentLiangBarsky(const kernel::Vec2& a, const kernel::Vec2& b, double xmin, double ymin,
                            double xmax, double ymax, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - xmin, xmax - a.x, a.y - ymin, ymax - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
  }
  return t0 <= t1;
}

}  // namespace coons::render
