// The scene-extension modules: camera(), light(), material() { ... } and background(). They
// fill the evaluation's SceneSettings; material() also marks its children's leaves with the
// material's id (a csg colour node with a material id). Values that cannot be used are
// located kInvalidArgument errors; unknown argument names warn as for every module.
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>

#include "../color_names.h"
#include "coons/kernel/format.h"
#include "module_support.h"

namespace coons::io::scad {
namespace {

// More distinct materials than any scene needs; the bound keeps a loop of material() calls
// from growing the table (and the search for an equal material) without end.
constexpr std::size_t kMaxMaterials = 4096;

// Where argument `index` (positional) or `name` was written, else the call.
FileLoc ArgLoc(const ModuleCall& call, std::size_t index, std::string_view name) {
  std::size_t positional = 0;
  for (const Argument& a : call.args) {
    if (a.name == name) return a.loc;
    if (a.name.empty() && positional++ == index) return a.loc;
  }
  return call.loc;
}

Error Invalid(const FileLoc& loc, std::string message) {
  return MakeError(ErrorCode::kInvalidArgument, std::move(message)).At(loc);
}

// One argument of a call: its value, whether the call gave it, and where.
struct Arg {
  const Value& value;
  bool given;
  FileLoc loc;
  std::string what;  // e.g. "camera eye"
};

Arg ArgOf(const ModuleCall& call, const ModuleArgs& args, std::span<const std::string_view> params,
          std::size_t i) {
  return {args[i], static_cast<bool>(args.given[i]), ArgLoc(call, i, params[i]),
          std::string(call.name) + " " + std::string(params[i])};
}

std::string Bracketed(const kernel::Vec3& v) {
  return "[" + kernel::FormatNumber(v.x) + ", " + kernel::FormatNumber(v.y) + ", " +
         kernel::FormatNumber(v.z) + "]";
}

std::string Got(const Value& v) { return " (got " + v.ToEchoString() + ")"; }

Result<kernel::Vec3> Vec3Arg(const Arg& a) {
  if (a.value.IsNumberVector(3)) {
    const auto& v = a.value.AsVector();
    kernel::Vec3 out(v[0].AsNumber(), v[1].AsNumber(), v[2].AsNumber());
    if (std::isfinite(out.x) && std::isfinite(out.y) && std::isfinite(out.z)) return out;
  }
  return Invalid(a.loc, a.what + " must be a vector of 3 finite numbers" + Got(a.value));
}

Result<double> NumberArg(const Arg& a, double lo, double hi, bool openLo, bool openHi) {
  if (a.value.IsNumber()) {
    const double x = a.value.AsNumber();
    if (std::isfinite(x) && (openLo ? x > lo : x >= lo) && (openHi ? x < hi : x <= hi)) return x;
  }
  std::string range = std::string(openLo ? "(" : "[") + kernel::FormatNumber(lo) + ", " +
                      (std::isinf(hi) ? "inf" : kernel::FormatNumber(hi)) + (openHi ? ")" : "]");
  return Invalid(a.loc, a.what + " must be a number in " + range + Got(a.value));
}

// A colour in the forms color() takes: a CSS/SVG name, "transparent", "#rgb", "#rgba",
// "#rrggbb", "#rrggbbaa", or a vector of 3 or 4 numbers in [0, 1] (sRGB, alpha).
Result<kernel::Vec4> ColorArg(const Arg& a) {
  if (a.value.IsString()) {
    if (std::optional<kernel::Vec4> c = LookupColor(a.value.AsString())) return *c;
    return Invalid(a.loc, a.what + " \"" + a.value.AsString() +
                              "\" is not a CSS/SVG colour name or #hex colour");
  }
  if (a.value.IsNumberVector(3) || a.value.IsNumberVector(4)) {
    const auto& v = a.value.AsVector();
    kernel::Vec4 c(0.0, 0.0, 0.0, 1.0);
    bool ok = true;
    for (std::size_t i = 0; i < v.size(); ++i) {
      c[static_cast<int>(i)] = v[i].AsNumber();
      ok = ok && v[i].AsNumber() >= 0.0 && v[i].AsNumber() <= 1.0;
    }
    if (ok) return c;
  }
  return Invalid(a.loc, a.what +
                            " must be a colour name, \"#rrggbb\" or a vector of 3 or 4 numbers "
                            "in [0, 1]" +
                            Got(a.value));
}

Result<bool> BoolArg(const Arg& a) {
  if (a.value.IsBool()) return a.value.AsBool();
  return Invalid(a.loc, a.what + " must be true or false" + Got(a.value));
}

// A PNG file named relative to the scene file's folder; it must exist.
Result<std::string> FileArg(const ModuleCall& call, const Arg& a) {
  if (!a.value.IsString())
    return Invalid(a.loc, a.what + " must be the name of a PNG file" + Got(a.value));
  std::filesystem::path path(a.value.AsString());
  if (path.is_relative() && !call.fileDirectory.empty())
    path = std::filesystem::path(std::string(call.fileDirectory)) / path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Invalid(a.loc, a.what + " file '" + path.string() + "' does not exist");
  return path.string();
}

void AppendVec(std::string& out, const double* v, int n) {
  out += '[';
  for (int i = 0; i < n; ++i) {
    if (i) out += ", ";
    AppendDumpNumber(out, v[i]);
  }
  out += ']';
}

// camera(eye, center, up, fov)
Result<InstancePtr> Camera(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"eye", "center", "up", "fov"};
  ModuleArgs args = BindModuleArgs(call, kParams);
  SceneCamera cam;
  auto arg = [&](std::size_t i) { return ArgOf(call, args, kParams, i); };
  if (args.given[0]) {
    COONS_ASSIGN_OR_RETURN(cam.eye, Vec3Arg(arg(0)));
  }
  if (args.given[1]) {
    COONS_ASSIGN_OR_RETURN(cam.center, Vec3Arg(arg(1)));
  }
  if (args.given[2]) {
    COONS_ASSIGN_OR_RETURN(cam.up, Vec3Arg(arg(2)));
  }
  if (args.given[3]) {
    COONS_ASSIGN_OR_RETURN(cam.fovDegrees, NumberArg(arg(3), 0, 180, true, true));
  }
  const kernel::Vec3 view = cam.center - cam.eye;
  if (glm::length(view) == 0.0)
    return Invalid(call.loc,
                   "camera eye and center must differ (both are " + Bracketed(cam.eye) + ")");
  if (glm::length(glm::cross(view, cam.up)) <= 1e-12 * glm::length(view) * glm::length(cam.up))
    return Invalid(args.given[2] ? arg(2).loc : call.loc,
                   "camera up " + Bracketed(cam.up) +
                       " must not be parallel to the view direction " + Bracketed(view));
  if (call.settings.camera) Warn(call, "camera() given more than once: this one replaces the last");
  call.settings.camera = cam;
  return InstancePtr();
}

// light(type, position, direction, color, intensity, shadows)
Result<InstancePtr> Light(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"type",  "position",  "direction",
                                                 "color", "intensity", "shadows"};
  ModuleArgs args = BindModuleArgs(call, kParams);
  auto arg = [&](std::size_t i) { return ArgOf(call, args, kParams, i); };
  SceneLight light;
  light.loc = call.loc;
  if (args.given[0]) {
    const Value& t = args[0];
    const std::string type = t.IsString() ? t.AsString() : std::string();
    if (type == "directional")
      light.type = SceneLight::Type::kDirectional;
    else if (type == "point")
      light.type = SceneLight::Type::kPoint;
    else if (type == "spot")
      light.type = SceneLight::Type::kSpot;
    else
      return Invalid(arg(0).loc,
                     "light type must be \"directional\", \"point\" or \"spot\"" + Got(t));
  }
  const bool directional = light.type == SceneLight::Type::kDirectional;
  if (args.given[1]) {
    COONS_ASSIGN_OR_RETURN(light.position, Vec3Arg(arg(1)));
  }
  if (args.given[2]) {
    COONS_ASSIGN_OR_RETURN(light.direction, Vec3Arg(arg(2)));
  }
  if (light.type != SceneLight::Type::kPoint) {
    // A directional light given only a position shines from there towards the origin.
    if (directional && args.given[1] && !args.given[2]) light.direction = -light.position;
    if (light.type == SceneLight::Type::kSpot && args.given[1] && !args.given[2])
      light.direction = -light.position;
    if (glm::length(light.direction) == 0.0)
      return Invalid(args.given[2] ? arg(2).loc : arg(1).loc,
                     "light direction must not be zero (a directional light given only a "
                     "position shines towards the origin)");
  } else if (args.given[2]) {
    Warn(call, "light direction is ignored by a point light");
  }
  if (args.given[3]) {
    COONS_ASSIGN_OR_RETURN(kernel::Vec4 c, ColorArg(arg(3)));
    light.color = kernel::Vec3(c);
  }
  if (args.given[4]) {
    COONS_ASSIGN_OR_RETURN(
        light.intensity,
        NumberArg(arg(4), 0, std::numeric_limits<double>::infinity(), false, true));
  }
  if (args.given[5]) {
    COONS_ASSIGN_OR_RETURN(light.shadows, BoolArg(arg(5)));
  }
  call.settings.lights.push_back(light);
  return InstancePtr();
}

// background(color)
Result<InstancePtr> Background(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"color"};
  ModuleArgs args = BindModuleArgs(call, kParams);
  if (!args.given[0]) return Invalid(call.loc, "background() needs a color");
  COONS_ASSIGN_OR_RETURN(kernel::Vec4 c, ColorArg(ArgOf(call, args, kParams, 0)));
  if (call.settings.background)
    Warn(call, "background() given more than once: this one replaces the last");
  call.settings.background = c;
  return InstancePtr();
}

bool SameMaterial(const SceneMaterial& a, const SceneMaterial& b) {
  return a.name == b.name && a.diffuse == b.diffuse && a.specular == b.specular &&
         a.shininess == b.shininess && a.opacity == b.opacity && a.texture == b.texture &&
         a.bump == b.bump;
}

// The dump's text of a material: every parameter, so that materials that differ never
// intern to one instance.
std::string DumpMaterial(const SceneMaterial& m) {
  std::string s = "name = " + DumpString(m.name) + ", diffuse = ";
  const double d[3] = {m.diffuse.x, m.diffuse.y, m.diffuse.z};
  const double sp[3] = {m.specular.x, m.specular.y, m.specular.z};
  AppendVec(s, d, 3);
  s += ", specular = ";
  AppendVec(s, sp, 3);
  s += ", shininess = ";
  AppendDumpNumber(s, m.shininess);
  s += ", opacity = ";
  AppendDumpNumber(s, m.opacity);
  s += ", texture = " + DumpString(m.texture) + ", bump = " + DumpString(m.bump);
  return s;
}

// The id of `m` in the scene's table: an equal material's, or a new entry.
Result<std::uint32_t> MaterialId(ModuleCall& call, SceneMaterial m) {
  auto& table = call.settings.materials;
  for (std::size_t i = table.size(); i-- > 0;)
    if (SameMaterial(table[i], m)) return static_cast<std::uint32_t>(i);
  if (table.size() >= kMaxMaterials)
    return Invalid(call.loc, "more than " + std::to_string(kMaxMaterials) +
                                 " distinct materials in one scene");
  table.push_back(std::move(m));
  return static_cast<std::uint32_t>(table.size() - 1);
}

// material(name, diffuse, specular, shininess, opacity, texture, bump) { ... }
Result<InstancePtr> Material(ModuleCall& call) {
  static constexpr std::string_view kParams[] = {"name",    "diffuse", "specular", "shininess",
                                                 "opacity", "texture", "bump"};
  ModuleArgs args = BindModuleArgs(call, kParams);
  auto arg = [&](std::size_t i) { return ArgOf(call, args, kParams, i); };
  SceneMaterial m;
  m.loc = call.loc;
  if (args.given[0]) {
    if (!args[0].IsString())
      return Invalid(arg(0).loc, "material name must be a string" + Got(args[0]));
    m.name = args[0].AsString();
  }
  double alpha = 1.0;
  if (args.given[1]) {
    COONS_ASSIGN_OR_RETURN(kernel::Vec4 c, ColorArg(arg(1)));
    m.diffuse = kernel::Vec3(c);
    alpha = c.w;
  }
  if (args.given[2]) {
    // A number is a grey highlight of that strength.
    if (args[2].IsNumber()) {
      COONS_ASSIGN_OR_RETURN(double s, NumberArg(arg(2), 0, 1, false, false));
      m.specular = kernel::Vec3(s);
    } else {
      COONS_ASSIGN_OR_RETURN(kernel::Vec4 c, ColorArg(arg(2)));
      m.specular = kernel::Vec3(c);
    }
  }
  if (args.given[3]) {
    COONS_ASSIGN_OR_RETURN(m.shininess, NumberArg(arg(3), 1, 10000, false, false));
  }
  m.opacity = alpha;
  if (args.given[4]) {
    COONS_ASSIGN_OR_RETURN(m.opacity, NumberArg(arg(4), 0, 1, false, false));
  }
  if (args.given[5]) {
    COONS_ASSIGN_OR_RETURN(m.texture, FileArg(call, arg(5)));
  }
  if (args.given[6]) {
    COONS_ASSIGN_OR_RETURN(m.bump, FileArg(call, arg(6)));
  }
  std::string text = DumpMaterial(m);
  const kernel::Vec4 rgba(m.diffuse, m.opacity);
  COONS_ASSIGN_OR_RETURN(std::uint32_t id, MaterialId(call, std::move(m)));
  return MakeInstance(call, "material", std::move(text),
                      csg::NodeKind(csg::ColorNode{rgba, {}, id}));
}

constexpr BuiltinModule kSceneModules[] = {
    {"camera", Camera},
    {"light", Light},
    {"material", Material},
    {"background", Background},
};

}  // namespace

std::span<const BuiltinModule> SceneExtensionModules() { return kSceneModules; }

}  // namespace coons::io::scad
