// The 3D primitives: cube, sphere, cylinder, polyhedron, torus (a Coons extension) and
// import() of meshes, with OpenSCAD's parameters, defaults and warnings.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "coons/io/mesh_readers.h"
#include "import_shapes.h"
#include "module_support.h"
#include "module_tables.h"

namespace coons::io::scad {
namespace {

using Params = std::initializer_list<std::string_view>;

// The leaf's geometry, or the located error converting it gives when the kernel cannot take
// the parameters (OpenSCAD would draw nothing): dump and echo still work, export says why.
template <typename Spec>
InstancePtr Leaf(ModuleCall& call, std::string name, std::string dumpArgs, Spec spec) {
  Status s = tessellate::Validate(spec);
  if (!s.ok())
    return MakeFailing(call, std::move(name), std::move(dumpArgs),
                       std::move(s).error().At(call.loc));
  return MakeInstance(call, std::move(name), std::move(dumpArgs), csg::NodeKind(std::move(spec)));
}

std::string Vec3Text(const double v[3]) {
  std::string s = "[";
  for (int i = 0; i < 3; ++i) {
    if (i) s += ", ";
    AppendDumpNumber(s, v[i]);
  }
  return s + "]";
}

Result<InstancePtr> Cube(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"size", "center"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  double size[3] = {1.0, 1.0, 1.0};
  const Value& v = a[0];
  if (!v.IsUndef()) {
    bool converted = false;
    if (v.IsNumber()) {
      size[0] = size[1] = size[2] = v.AsNumber();
      converted = true;
    } else if (v.IsVector() && v.AsVector().size() == 3) {
      converted = true;
      for (int i = 0; i < 3 && converted; ++i) {
        converted = v.AsVector()[i].IsNumber();
        if (converted) size[i] = v.AsVector()[i].AsNumber();
      }
    }
    if (!converted)
      Warn(call, "Unable to convert cube(size=" + v.ToEchoString() +
                     ", ...) parameter to a number or a vec3 of numbers");
  }
  const bool center = a[1].IsBool() && a[1].AsBool();
  std::string text = "size = " + Vec3Text(size) + ", center = " + DumpBool(center);
  tessellate::CubeSpec spec;
  spec.size = kernel::Vec3(size[0], size[1], size[2]);
  spec.center = center;
  return Leaf(call, "cube", std::move(text), spec);
}

Result<InstancePtr> Sphere(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"r"};
  static constexpr std::string_view kNamed[] = {"d"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  Discretizer disc = ReadDiscretizer(call, a);
  const double r = LookupRadius(call, a[1], a[0], "d", "r").value_or(1.0);
  std::string text = disc.Dump() + ", r = " + DumpNumber(r);
  tessellate::SphereSpec spec;
  spec.radius = r;
  spec.fragments = disc.fragments();
  return Leaf(call, "sphere", std::move(text), spec);
}

Result<InstancePtr> Cylinder(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"h", "r1", "r2", "center"};
  static constexpr std::string_view kNamed[] = {"r", "d", "d1", "d2"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  Discretizer disc = ReadDiscretizer(call, a);
  double h = a[0].IsNumber() ? a[0].AsNumber() : 1.0;
  std::optional<double> r = LookupRadius(call, a[5], a[4], "d", "r");
  std::optional<double> r1 = LookupRadius(call, a[6], a[1], "d1", "r1");
  std::optional<double> r2 = LookupRadius(call, a[7], a[2], "d2", "r2");
  if (r && (r1 || r2)) Warn(call, "Cylinder parameters ambiguous");
  double rr1 = r1 ? *r1 : r ? *r : 1.0;
  double rr2 = r2 ? *r2 : r ? *r : 1.0;
  const bool center = a[3].IsBool() && a[3].AsBool();
  std::string text = disc.Dump() + ", h = " + DumpNumber(h) + ", r1 = " + DumpNumber(rr1) +
                     ", r2 = " + DumpNumber(rr2) + ", center = " + DumpBool(center);
  tessellate::CylinderSpec spec;
  spec.height = h;
  spec.r1 = rr1;
  spec.r2 = rr2;
  spec.center = center;
  spec.fragments = disc.fragments();
  return Leaf(call, "cylinder", std::move(text), spec);
}

std::string PolyhedronText(const tessellate::PolyhedronSpec& s, int convexity) {
  std::string t = "points = [";
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (i) t += ", ";
    const double p[3] = {s.points[i].x, s.points[i].y, s.points[i].z};
    t += Vec3Text(p);
  }
  t += "], faces = [";
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    if (f) t += ", ";
    t += '[';
    for (std::size_t i = 0; i < s.faces[f].size(); ++i) {
      if (i) t += ", ";
      t += std::to_string(s.faces[f][i]);
    }
    t += ']';
  }
  t += "], convexity = " + std::to_string(convexity);
  return t;
}

Result<InstancePtr> Polyhedron(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"points", "faces", "convexity"};
  static constexpr std::string_view kNamed[] = {"triangles"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  tessellate::PolyhedronSpec spec;
  auto finish = [&](int convexity) {
    std::string text = PolyhedronText(spec, convexity);
    if (spec.faces.empty())  // nothing to draw, as in OpenSCAD
      return MakeInstance(call, "polyhedron", std::move(text),
                          csg::NodeKind(csg::BooleanNode{csg::BooleanOp::kUnion, {}}));
    return Leaf(call, "polyhedron", std::move(text), std::move(spec));
  };
  const Value& points = a[0];
  if (!points.IsVector()) {
    Warn(call,
         "Unable to convert points = " + points.ToEchoString() + " to a vector of coordinates");
    return finish(1);
  }
  for (const Value& p : points.AsVector()) {
    double xyz[3] = {0.0, 0.0, 0.0};
    if (!GetVec3(p, xyz, 0.0) || !std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) ||
        !std::isfinite(xyz[2])) {
      Warn(call, "Unable to convert points[" + std::to_string(spec.points.size()) +
                     "] = " + p.ToEchoString() + " to a vec3 of numbers");
      spec.points.emplace_back(0.0, 0.0, 0.0);
    } else {
      spec.points.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
  }
  Value faces = a[1];
  if (!a.given[1] && a.given[3]) {
    Warn(call,
         "polyhedron(triangles=[]) will be removed in future releases. Use "
         "polyhedron(faces=[]) instead.");
    faces = a[3];
  }
  if (!faces.IsVector()) {
    Warn(call, "Unable to convert faces = " + faces.ToEchoString() +
                   " to a vector of vector of point indices");
    return finish(1);
  }
  std::size_t faceIndex = 0;
  for (const Value& f : faces.AsVector()) {
    if (!f.IsVector()) {
      Warn(call, "Unable to convert faces[" + std::to_string(faceIndex) +
                     "] = " + f.ToEchoString() + " to a vector of numbers");
    } else {
      std::vector<std::uint32_t> loop;
      std::size_t k = 0;
      for (const Value& i : f.AsVector()) {
        if (!i.IsNumber()) {
          Warn(call, "Unable to convert faces[" + std::to_string(faceIndex) + "][" +
                         std::to_string(k) + "] = " + i.ToEchoString() + " to a number");
        } else {
          // OpenSCAD converts to size_t; negative and huge indices are out of bounds.
          const double x = i.AsNumber();
          if (x >= 0.0 && x < static_cast<double>(spec.points.size())) {
            loop.push_back(static_cast<std::uint32_t>(x));
          } else {
            const std::string shown = x >= 0.0 && x < 1.8e19
                                          ? std::to_string(static_cast<unsigned long long>(x))
                                          : DumpNumber(x);
            Warn(call, "Point index " + shown + " is out of bounds (from faces[" +
                           std::to_string(faceIndex) + "][" + std::to_string(k) + "])");
          }
        }
        ++k;
      }
      if (loop.size() >= 3) spec.faces.push_back(std::move(loop));
    }
    ++faceIndex;
  }
  return finish(std::max(1, ToInt(a[2])));
}

Result<InstancePtr> Torus(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"r1", "r2"};
  ModuleArgs a = BindModuleArgs(call, kParams);
  Discretizer disc = ReadDiscretizer(call, a);
  tessellate::TorusSpec spec;
  spec.fragments = disc.fragments();
  for (int i = 0; i < 2; ++i)
    if (!a[i].IsUndef() && !a[i].IsNumber())
      Warn(call, "Unable to convert torus(" + std::string(kParams[i]) + "=" + a[i].ToEchoString() +
                     ") parameter to a number");
  if (a[0].IsNumber()) spec.majorRadius = a[0].AsNumber();
  if (a[1].IsNumber()) spec.minorRadius = a[1].AsNumber();
  std::string text = disc.Dump() + ", r1 = " + DumpNumber(spec.majorRadius) +
                     ", r2 = " + DumpNumber(spec.minorRadius);
  return Leaf(call, "torus", std::move(text), spec);
}

// import("part.stl"): a mesh file (or a .dxf / .svg drawing: import_shapes.cpp), relative to the
// folder of the file the call is in. A file that cannot be read keeps its error in the instance:
// dumps still work, conversion fails.
Result<InstancePtr> Import(ModuleCall& call) {
  NoChildren(call);
  static constexpr std::string_view kParams[] = {"file", "layer", "convexity", "origin", "scale"};
  static constexpr std::string_view kNamed[] = {"width",  "height", "filename",
                                                "center", "dpi",    "id"};
  ModuleArgs a = BindModuleArgs(call, kParams, kNamed);
  Discretizer disc = ReadDiscretizer(call, a);
  Value file = a[0];
  if (file.IsUndef() && a[7].IsString()) {
    Warn(call, "filename= is deprecated. Please use file=");
    file = a[7];
  }
  if (!file.IsString())
    return InvalidArgument(call, "import needs a file name (got " + file.ToEchoString() + ")");
  std::filesystem::path path(file.AsString());
  if (path.is_relative() && !call.fileDirectory.empty())
    path = std::filesystem::path(std::string(call.fileDirectory)) / path;
  const int convexity = std::max(1, ToInt(a[2]));
  const double scale = a[4].IsNumber() && a[4].AsNumber() > 0 ? a[4].AsNumber() : 1.0;
  double origin[2] = {0.0, 0.0};
  GetVec2(a[3], origin);
  const bool center = a[8].IsBool() && a[8].AsBool();
  std::string text = "file = " + DumpString(path.string()) + ", origin = [" +
                     DumpNumber(origin[0]) + ", " + DumpNumber(origin[1]) +
                     "], scale = " + DumpNumber(scale) + ", center = " + DumpBool(center) +
                     ", convexity = " + std::to_string(convexity) + ", " + disc.Dump();
  const std::string ext = LowerExtension(path.string());
  if (ext == ".dxf" || ext == ".svg") {
    ImportShape shape;
    shape.path = path.string();
    shape.layer = a[1].IsUndef() ? "" : a[1].ToStrString();
    shape.origin = {origin[0], origin[1]};
    shape.scale = scale;
    shape.fragments = disc.fragments();
    shape.center = center;
    if (a[9].IsNumber()) {
      if (a[9].AsNumber() < 0.001)
        Warn(call,
             "Invalid dpi value giving, using default of 72.000000 dpi. Value must be "
             "positive and >= 0.001");
      else
        shape.dpi = a[9].AsNumber();
    }
    return ImportShapeInstance(
        call, std::move(text), shape,
        ArgumentLoc(call, a.given[7] && !a.given[0] ? "filename" : "file", 0));
  }
  auto mesh = ReadMesh(path.string());
  if (!mesh.ok()) {
    Error e = std::move(mesh).error();
    // Keep the mesh file's own location when the error is inside it.
    if (!e.loc())
      e = std::move(e).At(ArgumentLoc(call, a.given[7] && !a.given[0] ? "filename" : "file", 0));
    return MakeFailing(call, "import", std::move(text), std::move(e));
  }
  csg::MeshLeaf leaf{std::make_shared<const kernel::Mesh>(std::move(mesh).value()), path.string()};
  return MakeInstance(call, "import", std::move(text), csg::NodeKind(std::move(leaf)));
}

constexpr BuiltinModule kPrimitives[] = {
    {"cube", Cube},   {"sphere", Sphere}, {"cylinder", Cylinder}, {"polyhedron", Polyhedron},
    {"torus", Torus}, {"import", Import},
};

}  // namespace

std::span<const BuiltinModule> PrimitiveModules() { return kPrimitives; }

}  // namespace coons::io::scad
