#include "coons/render/camera.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <string>

#include "coons/kernel/format.h"
#include "coons/kernel/transform.h"

namespace coons::render {
namespace {

bool Finite(const kernel::Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string Str(const kernel::Vec3& v) {
  return "[" + kernel::FormatNumber(v.x) + ", " + kernel::FormatNumber(v.y) + ", " +
         kernel::FormatNumber(v.z) + "]";
}

}  // namespace

Status ValidateCamera(const Camera& c) {
  auto bad = [](std::string m) { return MakeError(ErrorCode::kInvalidArgument, "camera: " + m); };
  if (!Finite(c.eye)) return bad("eye " + Str(c.eye) + " is not finite");
  if (!Finite(c.center)) return bad("center " + Str(c.center) + " is not finite");
  if (!Finite(c.up)) return bad("up " + Str(c.up) + " is not finite");
  const kernel::Vec3 dir = c.center - c.eye;
  if (glm::length(dir) <= 0.0) return bad("eye and center are the same point " + Str(c.eye));
  if (glm::length(glm::cross(glm::normalize(dir), c.up)) <= 1e-9 * glm::length(c.up) ||
      glm::length(c.up) == 0.0) {
    return bad("up " + Str(c.up) + " is zero or parallel to the view direction " + Str(dir));
  }
  if (!(c.nearPlane < c.farPlane) || !std::isfinite(c.nearPlane) || !std::isfinite(c.farPlane)) {
    return bad("near (" + kernel::FormatNumber(c.nearPlane) + ") must be below far (" +
               kernel::FormatNumber(c.farPlane) + ")");
  }
  if (c.projection == Projection::kPerspective) {
    if (!(c.fovYDegrees > 0.0 && c.fovYDegrees < 180.0)) {
      return bad("fov (" + kernel::FormatNumber(c.fovYDegrees) + ") must be in (0, 180) degrees");
    }
    if (!(c.nearPlane > 0.0)) {
      return bad("near (" + kernel::FormatNumber(c.nearPlane) +
                 ") must be > 0 for a perspective camera");
    }
  } else if (!(c.orthoHeight > 0.0) || !std::isfinite(c.orthoHeight)) {
    return bad("orthoHeight (" + kernel::FormatNumber(c.orthoHeight) + ") must be > 0");
  }
  return {};
}

kernel::Mat4 ViewMatrix(const Camera& c) { return glm::lookAtRH(c.eye, c.center, c.up); }

kernel::Mat4 ProjectionMatrix(const Camera& c, double aspect) {
  kernel::Mat4 m(0.0);
  const double n = c.nearPlane, f = c.farPlane;
  if (c.projection == Projection::kPerspective) {
    const double fy = 1.0 / std::tan(0.5 * c.fovYDegrees * kernel::kPi / 180.0);
    m[0][0] = fy / aspect;
    m[1][1] = fy;
    // z_clip = -z_e * (-n / (f - n)) + n f / (f - n); w = -z_e. Depth z/w is 1 at the near
    // plane and 0 at the far plane (reversed depth).
    m[2][2] = n / (f - n);
    m[3][2] = n * f / (f - n);
    m[2][3] = -1.0;
  } else {
    const double h = 0.5 * c.orthoHeight, w = h * aspect;
    m[0][0] = 1.0 / w;
    m[1][1] = 1.0 / h;
    m[2][2] = 1.0 / (f - n);
    m[3][2] = f / (f - n);
    m[3][3] = 1.0;
  }
  return m;
}

Camera FrameBox(const kernel::AABB& box, const Camera& base, double aspect, double margin) {
  if (box.Empty()) return base;
  std::vector<kernel::Vec3> corners;
  for (int i = 0; i < 8; ++i) {
    corners.emplace_back((i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y,
                         (i & 4) ? box.max.z : box.min.z);
  }
  return FramePoints(corners, base, aspect, margin);
}

Camera FramePoints(const std::vector<kernel::Vec3>& points, const Camera& base, double aspect,
                   double margin) {
  kernel::AABB box;
  for (const kernel::Vec3& p : points) box.Extend(p);
  if (box.Empty() || !(aspect > 0.0)) return base;
  margin = std::clamp(margin, 0.0, 0.45);
  Camera c = base;
  kernel::Vec3 fwd = base.center - base.eye;
  if (glm::length(fwd) == 0.0) fwd = kernel::Vec3(0, 1, 0);
  fwd = glm::normalize(fwd);
  kernel::Vec3 right = glm::cross(fwd, base.up);
  if (glm::length(right) < 1e-12) right = glm::cross(fwd, kernel::Vec3(1, 0, 0));
  if (glm::length(right) < 1e-12) right = glm::cross(fwd, kernel::Vec3(0, 1, 0));
  right = glm::normalize(right);
  const kernel::Vec3 up = glm::cross(right, fwd);
  const kernel::Vec3 center = box.Center();
  const double radius = std::max(0.5 * box.Diagonal(), 1e-9);
  double need = 0.0, minAlong = 0.0, maxAlong = 0.0, maxX = 0.0, maxY = 0.0;
  const double fit = 1.0 - 2.0 * margin;
  const double tanY = std::tan(0.5 * base.fovYDegrees * kernel::kPi / 180.0) * fit;
  const double tanX = tanY * aspect;
  for (const kernel::Vec3& p : points) {
    const kernel::Vec3 d = p - center;
    const double x = std::abs(glm::dot(d, right)), y = std::abs(glm::dot(d, up));
    const double z = glm::dot(d, fwd);
    minAlong = std::min(minAlong, z);
    maxAlong = std::max(maxAlong, z);
    maxX = std::max(maxX, x);
    maxY = std::max(maxY, y);
    if (base.projection == Projection::kPerspective) {
      need = std::max({need, x / tanX - z, y / tanY - z});
    }
  }
  if (base.projection == Projection::kPerspective) {
    const double dist = std::max(need, -minAlong + 1e-6 * radius);
    c.eye = center - dist * fwd;
    c.nearPlane = std::max((dist + minAlong) * 0.5, dist * 1e-4);
    c.farPlane = (dist + maxAlong) * 1.5 + radius * 0.01;
  } else {
    c.orthoHeight = 2.0 * std::max(maxY, maxX / aspect) / fit;
    if (c.orthoHeight <= 0.0) c.orthoHeight = 2.0 * radius;
    const double dist = 2.0 * radius + 1.0;
    c.eye = center - dist * fwd;
    c.nearPlane = dist + minAlong - 0.01 * radius - 1e-9;
    c.farPlane = dist + maxAlong + 0.01 * radius + 1e-9;
  }
  c.center = center;
  c.up = up;
  return c;
}

Camera FromOpenScadViewport(const kernel::Vec3& vpr, const kernel::Vec3& vpt, double vpd,
                            double vpf) {
  const kernel::Transform r = kernel::Transform::RotateEuler(vpr);
  Camera c;
  c.projection = Projection::kPerspective;
  c.center = vpt;
  c.eye = vpt + r.ApplyVector(kernel::Vec3(0.0, 0.0, vpd));
  c.up = r.ApplyVector(kernel::Vec3(0.0, 1.0, 0.0));
  c.fovYDegrees = vpf;
  c.nearPlane = std::abs(vpd) * 0.01;
  c.farPlane = std::abs(vpd) * 100.0;
  return c;
}

}  // namespace coons::render
