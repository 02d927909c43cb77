#include "scene_render.h"

#include <algorithm>
#include <memory>
#include <string>

#include "coons/io/png.h"
#include "coons/render/color.h"
#include "coons/render/texture.h"

namespace coons::app {
namespace {

kernel::Vec3 Linear(const kernel::Vec3& srgb) {
  return {render::SrgbToLinear(srgb.x), render::SrgbToLinear(srgb.y), render::SrgbToLinear(srgb.z)};
}

Result<std::shared_ptr<const render::Texture>> LoadTexture(const std::string& path,
                                                           const char* what,
                                                           const io::SceneMaterial& m) {
  auto located = [&](const Error& e) {
    return MakeError(e.code(), "material \"" + m.name + "\": cannot use " + what + " '" + path +
                                   "': " + e.message())
        .At(m.loc);
  };
  auto image = io::ReadPng(path);
  if (!image.ok()) return located(image.error());
  auto texture = render::Texture::FromImage(*image);
  if (!texture.ok()) return located(texture.error());
  return std::make_shared<const render::Texture>(std::move(texture).value());
}

}  // namespace

std::optional<SceneView> SceneViewOf(const io::SceneSettings& s) {
  if (s.camera) {
    render::Camera c;
    c.eye = s.camera->eye;
    c.center = s.camera->center;
    c.up = s.camera->up;
    c.fovYDegrees = s.camera->fovDegrees;
    return SceneView{c, true};
  }
  if (!s.vpr && !s.vpt && !s.vpd && !s.vpf) return std::nullopt;
  // OpenSCAD's defaults for the variables the scene leaves unset.
  const render::Camera c = render::FromOpenScadViewport(
      s.vpr.value_or(kernel::Vec3(55, 0, 25)), s.vpt.value_or(kernel::Vec3(0.0)),
      s.vpd.value_or(140.0), s.vpf.value_or(22.5));
  return SceneView{c, s.vpd.has_value()};
}

Result<std::vector<render::Light>> SceneLightsOf(const io::SceneSettings& s) {
  std::vector<render::Light> lights;
  for (const io::SceneLight& l : s.lights) {
    render::Light r;
    r.type = l.type == io::SceneLight::Type::kPoint  ? render::LightType::kPoint
             : l.type == io::SceneLight::Type::kSpot ? render::LightType::kSpot
                                                     : render::LightType::kDirectional;
    r.position = l.position;
    r.direction = l.direction;
    r.color = Linear(l.color);
    r.intensity = l.intensity;
    r.castsShadows = l.shadows;
    if (Status ok = render::ValidateLight(r); !ok.ok()) return Error(ok.error()).At(l.loc);
    lights.push_back(r);
  }
  return lights;
}

Result<render::Material> WithSceneMaterial(const io::SceneMaterial& m, render::Material base,
                                           const kernel::AABB& bounds) {
  base.specularColor = Linear(m.specular);
  base.specular = 1.0;
  base.shininess = m.shininess;
  const kernel::Vec3 size = bounds.Size();
  const double extent = std::max({size.x, size.y, 1e-9});
  base.uvMapping.surface = render::UvSurface::kPlanar;
  base.uvMapping.uAxis = {extent, 0.0, 0.0};
  base.uvMapping.vAxis = {0.0, extent, 0.0};
  if (!m.texture.empty()) {
    COONS_ASSIGN_OR_RETURN(base.texture, LoadTexture(m.texture, "texture", m));
  }
  if (!m.bump.empty()) {
    COONS_ASSIGN_OR_RETURN(base.bumpMap, LoadTexture(m.bump, "bump map", m));
    base.bumpScale = 0.01 * extent;
  }
  if (Status ok = render::ValidateMaterial(base); !ok.ok()) return Error(ok.error()).At(m.loc);
  return base;
}

}  // namespace coons::app
