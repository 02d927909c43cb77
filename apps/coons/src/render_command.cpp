// coons render IN -o OUT.png
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "coons/io/png.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/render/renderer.h"
#include "model_loader.h"
#include "scene_render.h"

namespace coons::app {
namespace {

// Splits "a,b,c" into numbers; false if any part is not a finite number.
bool ParseNumbers(const std::string& text, std::vector<double>& out) {
  out.clear();
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(part, &used);
      if (used != part.size() || !std::isfinite(v)) return false;
      out.push_back(v);
    } catch (...) {
      return false;
    }
  }
  return true;
}

bool ParseSize(const std::string& s, int& w, int& h) {
  const auto x = s.find_first_of("xX");
  if (x == std::string::npos) return false;
  try {
    std::size_t a = 0, b = 0;
    w = std::stoi(s.substr(0, x), &a);
    h = std::stoi(s.substr(x + 1), &b);
    return a == x && b == s.size() - x - 1 && w >= 1 && h >= 1 && w <= 16384 && h <= 16384;
  } catch (...) {
    return false;
  }
}

// A colour: #rgb, #rrggbb, #rrggbbaa, a few names, or r,g,b[,a] in [0, 1] (sRGB).
bool ParseColor(const std::string& s, kernel::Vec4& srgb) {
  static const struct {
    const char* name;
    double r, g, b;
  } kNames[] = {{"white", 1, 1, 1},      {"black", 0, 0, 0}, {"grey", 0.5, 0.5, 0.5},
                {"gray", 0.5, 0.5, 0.5}, {"red", 1, 0, 0},   {"green", 0, 0.5, 0},
                {"blue", 0, 0, 1},       {"yellow", 1, 1, 0}};
  for (const auto& n : kNames) {
    if (s == n.name) {
      srgb = {n.r, n.g, n.b, 1.0};
      return true;
    }
  }
  if (s == "transparent") {
    srgb = {0, 0, 0, 0};
    return true;
  }
  if (!s.empty() && s[0] == '#') {
    std::string hex = s.substr(1);
    if (hex.size() == 3) hex = {hex[0], hex[0], hex[1], hex[1], hex[2], hex[2]};
    if (hex.size() != 6 && hex.size() != 8) return false;
    if (hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) return false;
    double c[4] = {0, 0, 0, 1};
    for (std::size_t i = 0; i < hex.size() / 2; ++i)
      c[i] = std::stoi(hex.substr(2 * i, 2), nullptr, 16) / 255.0;
    srgb = {c[0], c[1], c[2], c[3]};
    return true;
  }
  std::vector<double> v;
  if (!ParseNumbers(s, v) || (v.size() != 3 && v.size() != 4)) return false;
  for (double x : v)
    if (x < 0 || x > 1) return false;
  srgb = {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0};
  return true;
}

CLI::Validator Check(std::string desc, std::function<bool(const std::string&)> ok,
                     std::string what) {
  return CLI::Validator(
      [ok, what](std::string& s) { return ok(s) ? std::string() : what + " (got '" + s + "')"; },
      std::move(desc));
}

struct RenderArgs {
  std::string output, size = "800x600", camera, shading = "phong", background = "white";
  std::string lights = "scene";
  std::string filter = "box", aa = "super";
  ModelInput model;
  double fov = 30.0, crease = 30.0;
  int ssaa = 1, threads = 0, depth = 8, shadowMap = 2048, zebraStripes = 16;
  double curvatureRange = 0.0;
  bool shadows = false, wireframe = false, edges = false, ortho = false, painter = false;
  bool noCull = false;
  // Given on the command line (they override the scene's settings).
  CLI::Option *fovOption = nullptr, *backgroundOption = nullptr, *shadowsOption = nullptr;
};

// Output file, image size and view.
void AddViewOptions(CLI::App* cmd, RenderArgs& o) {
  cmd->add_option("-o,--output", o.output, "Output PNG file (written atomically)")->required();
  cmd->add_option("--size", o.size, "Image size WxH in pixels, each in [1, 16384]")
      ->capture_default_str()
      ->check(Check(
          "WxH",
          [](const std::string& s) {
            int w, h;
            return ParseSize(s, w, h);
          },
          "size must be WxH with 1 <= W, H <= 16384"));
  cmd->add_option("--camera", o.camera,
                  "Camera eye,center,up as 9 comma-separated numbers, e.g. 10,-10,8,0,0,0,0,0,1, "
                  "or 'auto' (frame the model from OpenSCAD's default direction); overrides the "
                  "scene's camera() and $vpr/$vpt/$vpd")
      ->check(Check(
          "EX,EY,EZ,CX,CY,CZ,UX,UY,UZ|auto",
          [](const std::string& s) {
            std::vector<double> v;
            return s == "auto" || (ParseNumbers(s, v) && v.size() == 9);
          },
          "camera needs 9 comma-separated numbers or 'auto'"));
  o.fovOption = cmd->add_option("--fov", o.fov,
                                "Vertical field of view in degrees, in (0, 180); overrides the "
                                "scene's camera(fov) and $vpf")
                    ->capture_default_str()
                    ->check(CLI::Range(0.001, 179.999));
  cmd->add_flag("--ortho", o.ortho, "Orthographic projection instead of perspective");
}

// Shading, sampling, shadows and overlays.
void AddLookOptions(CLI::App* cmd, RenderArgs& o) {
  cmd->add_option("--shading", o.shading,
                  "Shading: flat, gouraud or phong; or a continuity check: zebra (reflected "
                  "black and white stripes: they kink where surfaces meet only G1 and break at "
                  "a crease) or curvature (mean curvature, blue concave, white flat, red convex)")
      ->capture_default_str()
      ->check(CLI::IsMember({"flat", "gouraud", "phong", "zebra", "curvature"}));
  cmd->add_option("--zebra-stripes", o.zebraStripes,
                  "Zebra: stripe pairs over 180 degrees of reflection angle, in [1, 1000]")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--curvature-range", o.curvatureRange,
                  "Curvature: the |mean curvature| shown as full red or blue (1/length units); "
                  "0 = the 95th percentile of the model's")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e300));
  cmd->add_option("--ssaa", o.ssaa, "Supersampling: N x N samples per pixel, N in [1, 4]")
      ->capture_default_str()
      ->check(CLI::Range(1, 4));
  cmd->add_option("--aa-mode", o.aa,
                  "super: shade every sample; multi: shade once per pixel, coverage and depth "
                  "per sample")
      ->capture_default_str()
      ->check(CLI::IsMember({"super", "multi"}));
  cmd->add_option("--filter", o.filter, "Sample filter: box, tent or gaussian")
      ->capture_default_str()
      ->check(CLI::IsMember({"box", "tent", "gaussian"}));
  o.shadowsOption = cmd->add_flag("--shadows,!--no-shadows", o.shadows,
                                  "Shadow z-buffers (PCF soft edges) for the lights that cast "
                                  "shadows (the default key light; scene lights with shadows = "
                                  "true, which turn shadows on by themselves unless --no-shadows "
                                  "is given)");
  cmd->add_option("--lights", o.lights,
                  "scene: the scene's light() calls when it has any, else the default rig; "
                  "default: the default rig (a key light from the viewer's upper left, a fill "
                  "light from the right, fixed to the view) whatever the scene says")
      ->capture_default_str()
      ->check(CLI::IsMember({"scene", "default"}));
  cmd->add_option("--shadow-map", o.shadowMap, "Shadow map size in texels, in [16, 16384]")
      ->capture_default_str()
      ->check(CLI::Range(16, 16384));
  cmd->add_flag("--wireframe", o.wireframe, "Overlay every triangle edge");
  cmd->add_flag("--edges", o.edges, "Overlay silhouette and feature (crease) edges");
  cmd->add_option("--crease", o.crease,
                  "Crease angle in degrees: sharper edges keep two normals, in [0, 180]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_flag("--painter", o.painter,
                "Painter's algorithm (back-to-front, no z-buffer); wrong on cyclic overlap");
  cmd->add_flag("--no-cull", o.noCull, "Draw back faces too (lit from behind)");
}

// Threads, background and the PNG's bit depth.
void AddOutputOptions(CLI::App* cmd, RenderArgs& o) {
  cmd->add_option("--threads", o.threads, "Worker threads, 0 = all cores (the image is the same)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  o.backgroundOption =
      cmd->add_option("--background", o.background,
                      "Background colour: a name (white, black, grey, transparent...), "
                      "#rrggbb[aa] or r,g,b[,a] in [0, 1]; overrides the scene's background()")
          ->capture_default_str()
          ->check(Check(
              "COLOUR",
              [](const std::string& s) {
                kernel::Vec4 c;
                return ParseColor(s, c);
              },
              "background must be a colour name, #rrggbb[aa] or r,g,b[,a] in [0, 1]"));
  cmd->add_option("--bit-depth", o.depth, "PNG bit depth: 8 or 16")
      ->capture_default_str()
      ->check(CLI::IsMember({8, 16}));
}

// Linear RGBA of an sRGB colour with alpha.
kernel::Vec4 LinearRgba(const kernel::Vec4& srgb) {
  return {render::SrgbToLinear(srgb.x), render::SrgbToLinear(srgb.y), render::SrgbToLinear(srgb.z),
          srgb.w};
}

render::RenderOptions ToRenderOptions(const RenderArgs& o, const io::SceneSettings& scene) {
  render::RenderOptions ro;
  ParseSize(o.size, ro.width, ro.height);
  ro.shading = o.shading == "flat"        ? render::Shading::kFlat
               : o.shading == "gouraud"   ? render::Shading::kGouraud
               : o.shading == "zebra"     ? render::Shading::kZebra
               : o.shading == "curvature" ? render::Shading::kCurvature
                                          : render::Shading::kPhong;
  ro.zebra.stripes = o.zebraStripes;
  ro.curvature.range = o.curvatureRange;
  ro.ssaa = o.ssaa;
  ro.antiAliasing =
      o.aa == "multi" ? render::AntiAliasing::kMultisample : render::AntiAliasing::kSupersample;
  ro.filter = o.filter == "tent"       ? render::ResolveFilter::kTent
              : o.filter == "gaussian" ? render::ResolveFilter::kGaussian
                                       : render::ResolveFilter::kBox;
  ro.visibility = o.painter ? render::Visibility::kPainter : render::Visibility::kZBuffer;
  ro.threads = o.threads;
  // A scene light with shadows = true turns shadows on, unless --no-shadows says otherwise.
  ro.shadows = o.shadows;
  if (o.shadowsOption->count() == 0 && o.lights == "scene")
    for (const io::SceneLight& l : scene.lights) ro.shadows |= l.shadows;
  ro.shadowMapSize = o.shadowMap;
  ro.wireframe = o.wireframe;
  ro.featureEdges = o.edges;
  ro.creaseAngleDegrees = o.crease;
  ro.cullBackFaces = !o.noCull;
  kernel::Vec4 bg;
  ParseColor(o.background, bg);
  if (scene.background && o.backgroundOption->count() == 0) bg = *scene.background;
  ro.background = LinearRgba(bg);
  return ro;
}

// The model as one scene object: OpenSCAD yellow, slightly glossy, with a material per
// coloured source (translucent ones two-sided) and the scene's material() properties where
// a source has one.
Result<render::SceneObject> ModelObject(LoadedModel& model) {
  render::SceneObject obj;
  const kernel::AABB bounds = kernel::Bounds(model.mesh);
  obj.mesh = std::make_shared<const kernel::Mesh>(std::move(model.mesh));
  // OpenSCAD's default face colour (#f9d72c), slightly glossy.
  obj.material.baseColor = {render::SrgbToLinear(0xf9 / 255.0), render::SrgbToLinear(0xd7 / 255.0),
                            render::SrgbToLinear(0x2c / 255.0)};
  obj.material.specular = 0.25;
  obj.material.shininess = 40;
  const auto& materials = model.settings.materials;
  for (std::size_t i = 0; i < model.sourceColors.size(); ++i) {
    const std::optional<kernel::Vec4>& c = model.sourceColors[i];
    const std::optional<std::uint32_t> id =
        i < model.sourceMaterials.size() ? model.sourceMaterials[i] : std::nullopt;
    if (!c && !(id && *id < materials.size())) {
      obj.sourceMaterials.emplace_back();
      continue;
    }
    render::Material m = obj.material;
    if (id && *id < materials.size()) {
      COONS_ASSIGN_OR_RETURN(m, WithSceneMaterial(materials[*id], m, bounds));
      m.baseColor = LinearRgba(kernel::Vec4(materials[*id].diffuse, 1.0));
      m.opacity = materials[*id].opacity;
    }
    if (c) {
      m.baseColor = {render::SrgbToLinear(c->x), render::SrgbToLinear(c->y),
                     render::SrgbToLinear(c->z)};
      m.opacity = std::clamp(c->w, 0.0, 1.0);
    }
    m.twoSided = m.opacity < 1.0;
    obj.sourceMaterials.push_back(m);
  }
  return obj;
}

// Near and far planes bracketing the model as seen from the camera's eye, and the
// orthographic height that the fov gives at the model's distance (so --fov still zooms).
void BracketModel(render::Camera& c, const kernel::AABB& box, bool ortho) {
  const double r = std::max(0.5 * box.Diagonal(), 1e-6);
  const double d = box.Empty() ? 1.0 : glm::length(box.Center() - c.eye);
  c.nearPlane = ortho ? d - 1.5 * r : std::max(d - 1.5 * r, std::max(1e-4 * d, 1e-6));
  c.farPlane = d + 1.5 * r + 1e-6;
  c.orthoHeight = 2.0 * d * std::tan(0.5 * c.fovYDegrees * kernel::kPi / 180.0);
}

// The camera: --camera, else the scene's camera() or $vp* variables, else one framing the
// model from OpenSCAD's default direction; --fov and --ortho apply to each.
render::Camera ChooseCamera(const RenderArgs& o, const io::SceneSettings& settings,
                            const render::Scene& scene, double aspect) {
  render::Camera base = render::FromOpenScadViewport({55, 0, 25}, {0, 0, 0}, 10.0, o.fov);
  const std::optional<SceneView> view =
      o.camera.empty() ? SceneViewOf(settings) : std::optional<SceneView>();
  if (view) {
    base = view->camera;
    if (o.fovOption->count() > 0) base.fovYDegrees = o.fov;
  }
  base.projection = o.ortho ? render::Projection::kOrthographic : render::Projection::kPerspective;
  const kernel::AABB box = scene.Bounds();
  render::Camera c = base;
  if (!o.camera.empty() && o.camera != "auto") {
    std::vector<double> v;
    ParseNumbers(o.camera, v);
    c.eye = {v[0], v[1], v[2]};
    c.center = {v[3], v[4], v[5]};
    c.up = {v[6], v[7], v[8]};
  } else if (!view || !view->exact) {
    return render::FramePoints(scene.objects[0].mesh->positions, base, aspect, 0.06);
  }
  BracketModel(c, box, o.ortho);
  return c;
}

// Lights follow the camera, so that any model orientation (z-up scenes, y-up meshes) gets the
// key light from the viewer's upper left and the fill from the right.
void PointLightsFromCamera(render::Scene& scene) {
  const kernel::Vec3 fwd = glm::normalize(scene.camera.center - scene.camera.eye);
  const kernel::Vec3 right = glm::normalize(glm::cross(fwd, scene.camera.up));
  const kernel::Vec3 up = glm::cross(right, fwd);
  scene.lights[0].direction = -glm::normalize(-0.45 * right + 0.75 * up - 0.5 * fwd);
  scene.lights[1].direction = -glm::normalize(0.7 * right - 0.15 * up - 0.6 * fwd);
}

Result<render::Scene> MakeScene(const RenderArgs& o, LoadedModel& model, double aspect) {
  render::Scene scene;
  const io::SceneSettings settings = model.settings;
  COONS_ASSIGN_OR_RETURN(render::SceneObject object, ModelObject(model));
  scene.objects.push_back(std::move(object));
  scene.ambientLight = {0.18, 0.18, 0.2};
  scene.camera = ChooseCamera(o, settings, scene, aspect);
  if (o.lights == "scene" && !settings.lights.empty()) {
    COONS_ASSIGN_OR_RETURN(scene.lights, SceneLightsOf(settings));
  } else {
    scene.lights = render::DefaultLights();
    PointLightsFromCamera(scene);
  }
  return scene;
}

void RunRender(const RenderArgs& o, int& exitCode) {
  auto model = LoadOrReport(o.model, exitCode);
  if (!model) return;
  render::RenderOptions ro = ToRenderOptions(o, model->settings);
  auto scene = MakeScene(o, *model, static_cast<double>(ro.width) / ro.height);
  if (!scene.ok()) {
    exitCode = ReportError(scene.error());
    return;
  }
  ProgressLine line(o.model.progress);
  if (line.enabled()) ro.progress = [&line](double f) { line.Update("rendering", f); };
  auto image = render::RenderLinear(*scene, ro);
  line.Clear();
  if (!image.ok()) {
    exitCode = ReportError(Error(image.error()).At(FileLoc{o.model.path, 0, 0}));
    return;
  }
  Status s = o.depth == 16 ? io::WritePng16(o.output, render::ToSrgb16(*image))
                           : io::WritePng(o.output, render::ToSrgb8(*image));
  exitCode = s.ok() ? kExitOk : ReportError(s.error());
}

}  // namespace

void AddRenderCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<RenderArgs>();
  CLI::App* cmd = AddSubcommand(
      app, "render", "Render a scene or a mesh to a PNG image with the built-in rasterizer",
      "Render a scene (.scad/.csg) or a mesh (.obj/.stl/.off) to a PNG image with the built-in\n"
      "tiled rasterizer (no GPU).\n"
      "The scene's own settings (docs/scene-language.md) are used: camera() or $vpr/$vpt/\n"
      "$vpd/$vpf for the view, light() calls for the lighting, material() blocks and color()\n"
      "for the surfaces, background() for the background. Command-line options override\n"
      "them: --camera (9 numbers, or auto) the view, --fov its field of view, --lights default\n"
      "the lights, --background the background, --shadows/--no-shadows the shadows.\n"
      "Without a view from the scene or --camera, the model is framed from the front-left,\n"
      "above (OpenSCAD's default view direction). Uncoloured parts are OpenSCAD yellow.\n"
      "Default lighting, fixed to the view: a key light from the upper left (casting shadows\n"
      "with --shadows), a fill light from the right, and ambient.\n"
      "Exit codes: 0 ok, 1 bad input, 2 usage, 3 internal.\n"
      "Example: coons render examples/demo.scad -o demo.png --size 1024x768 --ssaa 3 --shadows");
  AddModelInputOptions(cmd, o->model);
  AddViewOptions(cmd, *o);
  AddLookOptions(cmd, *o);
  AddOutputOptions(cmd, *o);
  cmd->callback([o, &exitCode]() { RunRender(*o, exitCode); });
}

}  // namespace coons::app
