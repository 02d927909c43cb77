// square, circle and polygon, and the modules whose geometry Coons does not have yet: text,
// offset, extrusions (linear_extrude, rotate_extrude), hull, minkowski, projection, surface,
// roof and fill. Their arguments are bound and checked as OpenSCAD does, they are kept in the
// tree and in the dump, and converting them gives "<name> is not supported yet".
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include "../text/text_module.h"
#include "coons/tessellate/extrusion.h"
#include "coons/tessellate/shapes.h"
#include "module_support.h"
#include "module_tables.h"
#include "surface_module.h"

namespace coons::io::scad {
namespace {

// OpenSCAD's print_argConvert_warning.
void WarnType(ModuleCall& call, std::string_view argName, const Value& found,
              const char* expected) {
  Warn(call, std::string(call.name) + "(..., " + std::string(argName) + "=" + found.ToEchoString() +
                 ") Invalid type: expected " + expected + ", found " + found.TypeName());
}

// A finite number, or nullopt with OpenSCAD's warnings (Parameters::validate_number).
std::optional<double> ValidNumber(ModuleCall& call, std::string_view name, const Value& v) {
  if (v.IsUndef()) return std::nullopt;
  if (!v.IsNumber()) {
    WarnType(call, name, v, "number");
    return std::nullopt;
  }
  if (!std::isfinite(v.AsNumber())) {
    Warn(call, std::string(call.name) + "(..., " + std::string(name) + "=" + v.ToStrString() +
                   ") argument cannot be infinite or nan");
    return std::nullopt;
  }
  return v.AsNumber();
}

// A 2D leaf: the region as a csg::ShapeLeaf.
InstancePtr MakeShape(ModuleCall& call, std::string name, std::string dumpArgs,
                      kernel::Region2 region) {
  csg::ShapeLeaf leaf{std::make_shared<const kernel::Region2>(std::move(region)), name};
  return MakeInstance(call, std::move(name), std::move(dumpArgs), csg::NodeKind(std::move(leaf)));
}

Result<InstancePtr> Square(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"size", "center"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  double size[2] = {1.0, 1.0};
  if (!a[0].IsUndef()) {
    bool converted = false;
    if (a[0].IsNumber()) {
      size[0] = size[1] = a[0].AsNumber();
      converted = true;
    }
    converted |= GetVec2(a[0], size);
    if (!converted)
      Warn(call, "Unable to convert square(size=" + a[0].ToEchoString() +
                     ", ...) parameter to a number or a vec2 of numbers");
  }
  const bool center = a[1].IsBool() && a[1].AsBool();
  return MakeShape(call, "square",
                   "size = [" + DumpNumber(size[0]) + ", " + DumpNumber(size[1]) +
                       "], center = " + DumpBool(center),
                   tessellate::SquareRegion(kernel::Vec2(size[0], size[1]), center));
}

Result<InstancePtr> Circle(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"r"};
  static constexpr std::string_view kNamed[] = {"d"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  Discretizer disc = ReadDiscretizer(call, a);
  const double r = LookupRadius(call, a[1], a[0], "d", "r").value_or(1.0);
  return MakeShape(call, "circle", disc.Dump() + ", r = " + DumpNumber(r),
                   tessellate::CircleRegion(r, disc.fragments()));
}

// Index lists as OpenSCAD's polygon() reads them: bad entries warn and are dropped.
std::vector<std::size_t> ReadPath(ModuleCall& call, const Value& path, std::size_t pathIndex,
                                  std::size_t pointCount) {
  std::vector<std::size_t> out;
  std::size_t k = 0;
  for (const Value& i : path.AsVector()) {
    if (!i.IsNumber()) {
      Warn(call, "Unable to convert paths[" + std::to_string(pathIndex) + "][" + std::to_string(k) +
                     "] = " + i.ToEchoString() + " to a number");
    } else if (i.AsNumber() >= 0.0 && i.AsNumber() < static_cast<double>(pointCount)) {
      out.push_back(static_cast<std::size_t>(i.AsNumber()));
    } else {
      Warn(call, "Point index " + DumpNumber(i.AsNumber()) + " is out of bounds (from paths[" +
                     std::to_string(pathIndex) + "][" + std::to_string(k) + "])");
    }
    ++k;
  }
  return out;
}

Result<InstancePtr> Polygon(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"points", "paths", "convexity"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  std::vector<std::array<double, 2>> points;
  std::vector<std::vector<std::size_t>> paths;
  int convexity = 1;
  auto finish = [&] {
    std::string t = "points = [";
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (i) t += ", ";
      t += "[" + DumpNumber(points[i][0]) + ", " + DumpNumber(points[i][1]) + "]";
    }
    t += "], paths = ";
    if (paths.empty()) {
      t += "undef";
    } else {
      t += '[';
      for (std::size_t p = 0; p < paths.size(); ++p) {
        if (p) t += ", ";
        t += '[';
        for (std::size_t i = 0; i < paths[p].size(); ++i) {
          if (i) t += ", ";
          t += std::to_string(paths[p][i]);
        }
        t += ']';
      }
      t += ']';
    }
    t += ", convexity = " + std::to_string(convexity);
    std::vector<kernel::Vec2> xy(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) xy[i] = {points[i][0], points[i][1]};
    return MakeShape(call, "polygon", std::move(t), tessellate::PolygonRegion(xy, paths));
  };
  if (!a[0].IsVector()) {
    Warn(call, "Unable to convert points = " + a[0].ToEchoString() + " to a vector of coordinates");
    return finish();
  }
  for (const Value& p : a[0].AsVector()) {
    double xy[2];
    if (!GetVec2(p, xy) || !std::isfinite(xy[0]) || !std::isfinite(xy[1])) {
      Warn(call, "Unable to convert points[" + std::to_string(points.size()) +
                     "] = " + p.ToEchoString() + " to a vec2 of numbers");
      points.push_back({0.0, 0.0});
    } else {
      points.push_back({xy[0], xy[1]});
    }
  }
  if (a[1].IsVector()) {
    std::size_t pathIndex = 0;
    for (const Value& path : a[1].AsVector()) {
      if (!path.IsVector())
        Warn(call, "Unable to convert paths[" + std::to_string(pathIndex) +
                       "] = " + path.ToEchoString() + " to a vector of numbers");
      else
        paths.push_back(ReadPath(call, path, pathIndex, points.size()));
      ++pathIndex;
    }
  } else if (!a[1].IsUndef()) {
    Warn(call, "Unable to convert paths = " + a[1].ToEchoString() +
                   " to a vector of vector of point indices");
    return finish();
  }
  convexity = std::max(1, ToInt(a[2]));
  return finish();
}

// text() lives in io/src/text (FreeType, HarfBuzz and fontconfig).
Result<InstancePtr> Text(ModuleCall& call) { return text::TextModule(call); }

Result<InstancePtr> Offset(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"r"};
  static constexpr std::string_view kNamed[] = {"delta", "chamfer"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  // OpenSCAD reads $fn/$fa/$fs here without warnings, clamped.
  Discretizer disc;
  auto special = [&](std::string_view name, double dflt) {
    Value v = SpecialAt(call, a, name);
    return v.IsUndef() ? dflt : v.IsNumber() ? v.AsNumber() : 0.0;
  };
  disc.fn = std::max(special("$fn", 0.0), 0.0);
  disc.fa = std::max(special("$fa", 12.0), 0.01);
  disc.fs = std::max(special("$fs", 2.0), 0.01);
  double delta = 1.0;
  bool radius = true, chamfer = false;
  if (a[0].IsNumber()) {
    if (a[1].IsNumber()) Warn(call, "Ignoring \"delta\" argument as \"r\" is defined too.");
    delta = a[0].AsNumber();
  } else if (a[1].IsNumber()) {
    delta = a[1].AsNumber();
    radius = false;
    chamfer = a[2].IsBool() && a[2].AsBool();
  }
  std::string t = (radius ? "r = " : "delta = ") + DumpNumber(delta);
  if (!radius) t += std::string(", chamfer = ") + DumpBool(chamfer);
  t += ", " + disc.Dump();
  csg::OffsetNode node;
  node.amount = delta;
  node.join = radius    ? csg::OffsetJoin::kRound
              : chamfer ? csg::OffsetJoin::kChamfer
                        : csg::OffsetJoin::kMiter;
  node.fragments = disc.fragments();
  return MakeInstance(call, "offset", std::move(t), csg::NodeKind(std::move(node)));
}

Result<InstancePtr> LinearExtrude(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"height", "v",      "scale",   "center",
                                                 "twist",  "slices", "segments"};
  static constexpr std::string_view kNamed[] = {"convexity", "h"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  Discretizer disc = ReadDiscretizer(call, a);
  double dir[3] = {0.0, 0.0, 1.0};
  double height = 100.0;
  if (!a[1].IsUndef()) {
    // OpenSCAD's getVec3 writes the components it converts before a failure.
    bool ok = a[1].IsVector() && a[1].AsVector().size() == 3;
    for (int i = 0; ok && i < 3; ++i) {
      ok = a[1].AsVector()[i].IsNumber();
      if (ok) dir[i] = a[1].AsVector()[i].AsNumber();
    }
    if (!ok) Warn(call, "v when specified should be a 3d vector");
    height = 1.0;
  }
  // height and h are one parameter given two ways.
  Value heightValue;
  if (!a[0].IsUndef()) heightValue = a[0];
  if (!a[8].IsUndef()) {
    if (!heightValue.IsUndef())
      Warn(call, "Specified both \"height\" and \"h\"");
    else
      heightValue = a[8];
  }
  if (!heightValue.IsUndef()) {
    if (heightValue.IsNumber() && std::isfinite(heightValue.AsNumber())) {
      height = heightValue.AsNumber();
    } else {
      Warn(call, "height when specified should be a number");
      height = 100.0;
    }
    const double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    if (n > 0)
      for (double& d : dir) d /= n;
  }
  for (double& d : dir) d *= height;
  unsigned convexity = 1;
  if (a[7].IsNumber() && std::isfinite(a[7].AsNumber()) && a[7].AsNumber() >= 1 &&
      a[7].AsNumber() <= 4294967295.0)
    convexity = static_cast<unsigned>(a[7].AsNumber());
  double scale[2] = {1.0, 1.0};
  const Value& s = a[2];
  bool scaleOk = false;
  if (s.IsNumber() && std::isfinite(s.AsNumber())) {
    scale[0] = scale[1] = s.AsNumber();
    scaleOk = true;
  } else {
    double xy[2];
    if (GetVec2(s, xy) && std::isfinite(xy[0]) && std::isfinite(xy[1])) {
      scale[0] = xy[0];
      scale[1] = xy[1];
      scaleOk = true;
    }
  }
  if (!s.IsUndef() && !scaleOk)
    Warn(call, "linear_extrude(..., scale=" + s.ToEchoString() + ") could not be converted");
  const bool center = a[3].IsBool() && a[3].AsBool();
  if (dir[2] <= 0) dir[2] = 0;
  scale[0] = std::max(scale[0], 0.0);
  scale[1] = std::max(scale[1], 0.0);
  std::optional<double> slicesIn = ValidNumber(call, "slices", a[5]);
  std::optional<double> segmentsIn = ValidNumber(call, "segments", a[6]);
  auto clampUnsigned = [](double x, double lo) {
    return x < lo             ? static_cast<unsigned>(lo)
           : x > 4294967295.0 ? 4294967295u
                              : static_cast<unsigned>(x);
  };
  double twist = 0.0;
  if (a[4].IsNumber() && std::isfinite(a[4].AsNumber())) twist = a[4].AsNumber();

  const double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  std::string t = "height = " + DumpNumber(len);
  if (len > 0 && dir[2] / len < 1)
    t += ", v = [ " + DumpNumber(dir[0] / len) + ", " + DumpNumber(dir[1] / len) + ", " +
         DumpNumber(dir[2] / len) + "]";
  if (center) t += ", center = true";
  if (twist != 0.0) t += ", twist = " + DumpNumber(twist);
  if (slicesIn) t += ", slices = " + std::to_string(clampUnsigned(*slicesIn, 1));
  if (segmentsIn) t += ", segments = " + std::to_string(clampUnsigned(*segmentsIn, 0));
  if (scale[0] != scale[1])
    t += ", scale = [" + DumpNumber(scale[0]) + ", " + DumpNumber(scale[1]) + "]";
  else if (scale[0] != 1.0)
    t += ", scale = " + DumpNumber(scale[0]);
  if (!(slicesIn && segmentsIn)) t += ", " + disc.Dump();
  if (convexity > 1) t += ", convexity = " + std::to_string(convexity);
  tessellate::LinearExtrudeSpec spec;
  spec.height = len;
  if (len > 0) spec.direction = kernel::Vec3(dir[0] / len, dir[1] / len, dir[2] / len);
  spec.center = center;
  spec.twist = twist;
  if (slicesIn) spec.slices = clampUnsigned(*slicesIn, 1);  // else OpenSCAD's slice rule
  if (segmentsIn) spec.segments = clampUnsigned(*segmentsIn, 0);
  spec.scale = kernel::Vec2(scale[0], scale[1]);
  spec.fragments = disc.fragments();
  spec.convexity = static_cast<int>(std::min<unsigned>(convexity, 2147483647u));
  return MakeInstance(call, "linear_extrude", std::move(t),
                      csg::NodeKind(csg::LinearExtrudeNode{spec, {}}));
}

Result<InstancePtr> RotateExtrude(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"angle", "start"};
  static constexpr std::string_view kNamed[] = {"convexity", "a"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  Discretizer disc = ReadDiscretizer(call, a);
  const int convexity = std::max(2, ToInt(a[2]));
  Value angleValue;
  if (!a[0].IsUndef()) angleValue = a[0];
  if (!a[3].IsUndef()) {
    if (!angleValue.IsUndef())
      Warn(call, "Specified both \"angle\" and \"a\"");
    else
      angleValue = a[3];
  }
  double angle = 360.0, start = 180.0;
  const bool hasAngle = angleValue.IsNumber() && std::isfinite(angleValue.AsNumber());
  if (hasAngle) {
    angle = angleValue.AsNumber();
    start = 0.0;
    if (angle <= -360 || angle > 360) angle = 360;
  }
  const bool hasStart = a[1].IsNumber() && std::isfinite(a[1].AsNumber());
  if (hasStart) start = a[1].AsNumber();
  if (!hasAngle && !hasStart && (static_cast<long long>(disc.fn) & 1))
    call.diag.Deprecated(
        "In future releases, rotational extrusion without \"angle\" will start at zero, the +X "
        "axis.  Set start=180 to explicitly start on the -X axis.",
        {});
  tessellate::RotateExtrudeSpec spec;
  spec.angle = angle;
  spec.start = start;
  spec.fragments = disc.fragments();
  spec.convexity = convexity;
  std::string t = "angle = " + DumpNumber(angle) + ", start = " + DumpNumber(start) +
                  ", convexity = " + std::to_string(convexity) + ", " + disc.Dump();
  return MakeInstance(call, "rotate_extrude", std::move(t),
                      csg::NodeKind(csg::RotateExtrudeNode{spec, {}}));
}

Result<InstancePtr> Hull(ModuleCall& call) {
  BindModuleArgs(call, {});
  return MakeInstance(call, "hull", "", csg::NodeKind(csg::HullNode{}));
}

Result<InstancePtr> Fill(ModuleCall& call) {
  BindModuleArgs(call, {});
  return MakeUnsupported(call, "fill", "");
}

Result<InstancePtr> Minkowski(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"convexity"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  return MakeInstance(call, "minkowski", "convexity = " + std::to_string(ToInt(a[0])),
                      csg::NodeKind(csg::MinkowskiNode{}));
}

Result<InstancePtr> Projection(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"cut"};
  static constexpr std::string_view kNamed[] = {"convexity"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  const bool cut = a[0].IsBool() && a[0].AsBool();
  return MakeInstance(
      call, "projection",
      std::string("cut = ") + DumpBool(cut) + ", convexity = " + std::to_string(ToInt(a[1])),
      csg::NodeKind(csg::ProjectionNode{.cut = cut, .children = {}}));
}

Result<InstancePtr> Surface(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"file", "center", "convexity"};
  static constexpr std::string_view kNamed[] = {"invert"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  std::string file = a[0].IsUndef() ? "" : a[0].ToStrString();
  std::filesystem::path path(file);
  if (!file.empty() && path.is_relative() && !call.fileDirectory.empty())
    path = std::filesystem::path(std::string(call.fileDirectory)) / path;
  const bool center = a[1].IsBool() && a[1].AsBool();
  const bool invert = a[3].IsBool() && a[3].AsBool();
  return SurfaceInstance(call,
                         "file = " + DumpString(path.string()) + ", center = " + DumpBool(center) +
                             ", invert = " + DumpBool(invert),
                         path.string(), center, invert, ArgumentLoc(call, "file", 0));
}

Result<InstancePtr> Roof(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"method"};
  static constexpr std::string_view kNamed[] = {"convexity"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  Discretizer disc = ReadDiscretizer(call, a);
  std::string method = "voronoi";
  if (!a[0].IsUndef()) {
    method = a[0].ToStrString();
    if (method != "voronoi" && method != "straight") {
      Warn(call, "Unknown roof method '" + method + "'. Using 'voronoi'.");
      method = "voronoi";
    }
  }
  int convexity = 0;
  if (a[1].IsNumber() && std::isfinite(a[1].AsNumber())) convexity = ToInt(a[1]);
  if (convexity <= 0) convexity = 1;
  return MakeUnsupported(
      call, "roof",
      "method = \"" + method + "\", " + disc.Dump() + ", convexity = " + std::to_string(convexity));
}

constexpr BuiltinModule kPending[] = {
    {"square", Square},
    {"circle", Circle},
    {"polygon", Polygon},
    {"text", Text},
    {"offset", Offset},
    {"linear_extrude", LinearExtrude},
    {"rotate_extrude", RotateExtrude},
    {"hull", Hull},
    {"fill", Fill},
    {"minkowski", Minkowski},
    {"projection", Projection},
    {"surface", Surface},
    {"roof", Roof},
};

}  // namespace

std::span<const BuiltinModule> PendingGeometryModules() { return kPending; }

}  // namespace coons::io::scad
