// translate, rotate, scale, mirror, multmatrix (all dumped as multmatrix) and resize.
//
// The dump's matrices are computed as OpenSCAD computes them, down to the sign of zero entries
// (the dump prints "-0"). The geometry uses the kernel's transforms, as the flat reader did
// (degree-exact rotations); the two agree to rounding.
#include <algorithm>
#include <cmath>
#include <optional>

#include "coons/kernel/math.h"
#include "module_support.h"
#include "module_tables.h"

namespace coons::io::scad {
namespace {

struct Matrix {
  double m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
};

// Eigen's `linear() *= M` on an identity linear part: each entry is a sum of products with the
// identity's row, so a zero entry keeps the sign only when every term is -0.
void RotateBy(Matrix& t, const double r[3][3]) {
  double out[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = t.m[i][0] * r[0][j];
      s += t.m[i][1] * r[1][j];
      s += t.m[i][2] * r[2][j];
      out[i][j] = s;
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.m[i][j] = out[i][j];
}

std::string MatrixText(const Matrix& t) {
  std::string s = "[";
  for (int r = 0; r < 4; ++r) {
    if (r) s += ", ";
    s += '[';
    for (int c = 0; c < 4; ++c) {
      if (c) s += ", ";
      AppendDumpNumber(s, t.m[r][c]);
    }
    s += ']';
  }
  return s + "]";
}

InstancePtr Multmatrix(ModuleCall& call, const Matrix& t,
                       std::optional<kernel::Transform> geometry = std::nullopt) {
  std::string text = MatrixText(t);
  const kernel::Transform asDumped = kernel::Transform::FromRows(t.m);
  const kernel::Transform xf = geometry ? *geometry : asDumped;
  if (!xf.IsFinite() || !asDumped.IsFinite()) {
    // The kernel cannot transform by inf or nan (OpenSCAD draws nothing).
    Error e = InvalidArgument(
        call, std::string(call.name) + " must have finite values (got " + text + ")");
    return MakeFailing(call, "multmatrix", std::move(text), std::move(e));
  }
  return MakeInstance(call, "multmatrix", std::move(text),
                      csg::NodeKind(csg::TransformNode{xf, {}}));
}

constexpr std::string_view kV[] = {"v"};

Result<InstancePtr> Translate(ModuleCall& call) {
  ModuleArgs a = BindModuleArgs(call, kV);
  double v[3] = {0.0, 0.0, 0.0};
  bool ok = GetVec3(a[0], v, 0.0);
  ok = ok && std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
  Matrix t;
  if (ok) {
    // translation() += linear() * v: 0 + v[i] (so -0 becomes 0).
    for (int i = 0; i < 3; ++i) t.m[i][3] = 0.0 + v[i];
    return Multmatrix(call, t, kernel::Transform::Translate(kernel::Vec3(v[0], v[1], v[2])));
  }
  Warn(call, "Unable to convert translate(" + a[0].ToEchoString() +
                 ") parameter to a vec3 or vec2 of numbers");
  return Multmatrix(call, t);
}

Result<InstancePtr> Scale(ModuleCall& call) {
  ModuleArgs a = BindModuleArgs(call, kV);
  double v[3] = {1.0, 1.0, 1.0};
  if (!GetVec3(a[0], v, 1.0)) {
    if (a[0].IsNumber()) {
      v[0] = v[1] = v[2] = a[0].AsNumber();
    } else {
      Warn(call, "Unable to convert scale(" + a[0].ToEchoString() +
                     ") parameter to a number, a vec3 or vec2 of numbers or a number");
    }
  }
  // Eigen scales the columns: entry (i, j) is identity(i, j) * v[j].
  Matrix t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.m[i][j] *= v[j];
  return Multmatrix(call, t, kernel::Transform::Scale(kernel::Vec3(v[0], v[1], v[2])));
}

Result<InstancePtr> Rotate(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"a", "v"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  const Value& va = a[0];
  const Value& vv = a[1];
  Matrix t;
  if (va.IsVector()) {
    double sx = 0, sy = 0, sz = 0, cx = 1, cy = 1, cz = 1;
    bool ok = true;
    const auto& angles = va.AsVector();
    double x = 0.0;  // shared: a non-number keeps the previous angle, as in OpenSCAD
    double used[3] = {0.0, 0.0, 0.0};
    auto angle = [&](std::size_t i, double& s, double& c) {
      if (angles[i].IsNumber())
        x = angles[i].AsNumber();
      else
        ok = false;
      used[i] = x;
      ok = ok && std::isfinite(x);
      s = kernel::SinDegrees(x);
      c = kernel::CosDegrees(x);
    };
    const std::size_t n = angles.size();
    if (n > 3) ok = false;
    if (n >= 3) angle(2, sz, cz);
    if (n >= 2) angle(1, sy, cy);
    if (n >= 1) angle(0, sx, cx);
    const std::string aText = va.ToEchoString();
    if (ok) {
      if (!vv.IsUndef())
        Warn(call, "When parameter a is supplied as vector, v is ignored rotate(a=" + aText +
                       ", v=" + vv.ToEchoString() + ")");
    } else if (!vv.IsUndef()) {
      Warn(call,
           "Problem converting rotate(a=" + aText + ", v=" + vv.ToEchoString() + ") parameter");
    } else {
      Warn(call, "Problem converting rotate(a=" + aText + ") parameter");
    }
    const double r[3][3] = {
        {cy * cz, cz * sx * sy - cx * sz, cx * cz * sy + sx * sz},
        {cy * sz, cx * cz + sx * sy * sz, -cz * sx + cx * sy * sz},
        {-sy, cy * sx, cx * cy},
    };
    RotateBy(t, r);
    return Multmatrix(call, t,
                      kernel::Transform::RotateEuler(kernel::Vec3(used[0], used[1], used[2])));
  }
  double angle = 0.0;
  bool aConverted = va.IsNumber();
  if (aConverted) angle = va.AsNumber();
  aConverted = aConverted && std::isfinite(angle);
  double v[3] = {0.0, 0.0, 1.0};
  const bool vConverted = GetVec3(vv, v, 0.0);
  const double s = kernel::SinDegrees(aConverted ? angle : 0.0);
  const double c = kernel::CosDegrees(aConverted ? angle : 0.0);
  double r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double m = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (m > 0) {
    // Rotation about an axis, dividing by the square root as little as possible (OpenSCAD's
    // angle_axis_degrees).
    const double k = (1 - c) / m;
    const double cv[3] = {v[0] * k, v[1] * k, v[2] * k};
    const double len = std::sqrt(m);
    const double us[3] = {v[0] / len * s, v[1] / len * s, v[2] / len * s};
    const double rr[3][3] = {
        {cv[0] * v[0] + c, cv[1] * v[0] - us[2], cv[2] * v[0] + us[1]},
        {cv[0] * v[1] + us[2], cv[1] * v[1] + c, cv[2] * v[1] - us[0]},
        {cv[0] * v[2] - us[1], cv[1] * v[2] + us[0], cv[2] * v[2] + c},
    };
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i][j] = rr[i][j];
  }
  RotateBy(t, r);
  if (!vv.IsUndef() && !vConverted) {
    if (aConverted)
      Warn(call, "Problem converting rotate(..., v=" + vv.ToEchoString() + ") parameter");
    else
      Warn(call, "Problem converting rotate(a=" + va.ToEchoString() + ", v=" + vv.ToEchoString() +
                     ") parameter");
  } else if (!aConverted) {
    Warn(call, "Problem converting rotate(a=" + va.ToEchoString() + ") parameter");
  }
  const double deg = aConverted ? angle : 0.0;
  if (vv.IsUndef()) return Multmatrix(call, t, kernel::Transform::RotateEuler({0.0, 0.0, deg}));
  return Multmatrix(call, t, kernel::Transform::RotateAxis(deg, kernel::Vec3(v[0], v[1], v[2])));
}

Result<InstancePtr> Mirror(ModuleCall& call) {
  ModuleArgs a = BindModuleArgs(call, kV);
  double v[3] = {1.0, 0.0, 0.0};
  if (!GetVec3(a[0], v, 0.0))
    Warn(call, "Unable to convert mirror(" + a[0].ToEchoString() +
                   ") parameter to a vec3 or vec2 of numbers");
  Matrix t;
  const double x = v[0], y = v[1], z = v[2];
  if (x != 0.0 || y != 0.0 || z != 0.0) {
    const double n = x * x + y * y + z * z;
    const double r[3][3] = {
        {1 - 2 * x * x / n, -2 * y * x / n, -2 * z * x / n},
        {-2 * x * y / n, 1 - 2 * y * y / n, -2 * z * y / n},
        {-2 * x * z / n, -2 * y * z / n, 1 - 2 * z * z / n},
    };
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) t.m[i][j] = r[i][j];
  }
  return Multmatrix(call, t, kernel::Transform::Mirror(kernel::Vec3(x, y, z)));
}

Result<InstancePtr> MultMatrix(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"m"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  Matrix t;
  if (a[0].IsVector()) {
    const auto& rows = a[0].AsVector();
    for (std::size_t r = 0; r < std::min<std::size_t>(rows.size(), 4); ++r) {
      if (!rows[r].IsVector()) continue;
      const auto& row = rows[r].AsVector();
      for (std::size_t c = 0; c < std::min<std::size_t>(row.size(), 4); ++c)
        if (row[c].IsNumber()) t.m[r][c] = row[c].AsNumber();
    }
    const double w = t.m[3][3];
    if (w != 1.0)
      for (auto& row : t.m)
        for (double& e : row) e /= w;
  }
  return Multmatrix(call, t);
}

Result<InstancePtr> Resize(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"newsize", "auto", "convexity"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  double size[3] = {0, 0, 0};
  if (a[0].IsVector()) {
    const auto& vs = a[0].AsVector();
    for (std::size_t i = 0; i < 3 && i < vs.size(); ++i)
      size[i] = vs[i].IsNumber() ? vs[i].AsNumber() : 0.0;
  }
  bool autosize[3] = {false, false, false};
  if (a[1].IsVector()) {
    const auto& va = a[1].AsVector();
    for (std::size_t i = 0; i < 3 && i < va.size(); ++i) autosize[i] = va[i].Truthy();
  } else if (a[1].IsBool()) {
    autosize[0] = autosize[1] = autosize[2] = a[1].AsBool();
  }
  std::string text = "newsize = [";
  for (int i = 0; i < 3; ++i) {
    if (i) text += ',';
    AppendDumpNumber(text, size[i]);
  }
  text += "], auto = [";
  for (int i = 0; i < 3; ++i) {
    if (i) text += ',';
    text += autosize[i] ? '1' : '0';
  }
  text += "], convexity = " + std::to_string(ToInt(a[2]));
  csg::ResizeNode node;
  node.size = kernel::Vec3(size[0], size[1], size[2]);
  node.autoSize = {autosize[0], autosize[1], autosize[2]};
  return MakeInstance(call, "resize", std::move(text), csg::NodeKind(std::move(node)));
}

constexpr BuiltinModule kTransforms[] = {
    {"translate", Translate}, {"rotate", Rotate},         {"scale", Scale},
    {"mirror", Mirror},       {"multmatrix", MultMatrix}, {"resize", Resize},
};

}  // namespace

std::span<const BuiltinModule> TransformModules() { return kTransforms; }

}  // namespace coons::io::scad
