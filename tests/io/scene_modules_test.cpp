// The scene-extension modules camera(), light(), material() and background(), called through
// the registry as the evaluator calls them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scad/builtins.h"
#include "scad/instance.h"

namespace coons::io::scad {
namespace {

struct NoSpecials : SpecialVariables {
  Value Get(std::string_view) const override { return {}; }
};

Value Num(double x) { return Value::Number(x); }
Value Vec(std::initializer_list<double> xs) {
  Value::Vector v;
  for (double x : xs) v.push_back(Num(x));
  return Value::Vec(std::move(v));
}
Value Str(const char* s) { return Value::String(s); }

// Calls the built-in module `name` with `args` (positional where the name is empty), each
// argument located on its own column of line 3 of "s.scad".
struct Harness {
  SceneSettings settings;
  Diagnostics diag;
  InstanceBuilder builder;
  NoSpecials specials;
  std::string directory;

  Result<InstancePtr> Call(std::string_view name, std::vector<std::pair<std::string, Value>> args,
                           std::vector<InstancePtr> children = {}) {
    ModuleHandler handler = nullptr;
    for (const BuiltinModule& m : BuiltinModules())
      if (m.name == name) handler = m.handler;
    EXPECT_NE(handler, nullptr) << name;
    if (!handler) return MakeError(ErrorCode::kInternal, "no module");
    std::vector<Argument> list;
    int col = 10;
    for (auto& [n, v] : args) list.push_back({n, v, FileLoc{"s.scad", 3, col++}});
    ModuleCall call{name,
                    FileLoc{"s.scad", 3, 1},
                    std::move(list),
                    specials,
                    std::move(children),
                    diag,
                    builder,
                    settings,
                    directory};
    return handler(call);
  }
};

TEST(SceneModules, AreInTheRegistry) {
  std::vector<std::string> names;
  for (const BuiltinModule& m : SceneExtensionModules()) names.emplace_back(m.name);
  EXPECT_EQ(names, (std::vector<std::string>{"camera", "light", "material", "background"}));
}

TEST(SceneModules, CameraSetsTheViewAndChecksIt) {
  Harness h;
  auto r = h.Call("camera", {{"", Vec({30, -40, 20})}, {"", Vec({0, 0, 5})}, {"fov", Num(35)}});
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(*r, nullptr);  // no geometry
  ASSERT_TRUE(h.settings.camera);
  EXPECT_EQ(h.settings.camera->eye, kernel::Vec3(30, -40, 20));
  EXPECT_EQ(h.settings.camera->center, kernel::Vec3(0, 0, 5));
  EXPECT_EQ(h.settings.camera->up, kernel::Vec3(0, 0, 1));
  EXPECT_EQ(h.settings.camera->fovDegrees, 35.0);
  EXPECT_TRUE(h.diag.items().empty());

  // A second camera replaces the first, with a warning at the call.
  ASSERT_TRUE(h.Call("camera", {{"eye", Vec({1, 2, 3})}}).ok());
  EXPECT_EQ(h.settings.camera->eye, kernel::Vec3(1, 2, 3));
  ASSERT_EQ(h.diag.items().size(), 1u);
  EXPECT_EQ(h.diag.items()[0].kind, Diagnostic::Kind::kWarning);
  EXPECT_EQ(h.diag.items()[0].loc.line, 3);

  auto fov = h.Call("camera", {{"eye", Vec({1, 2, 3})}, {"fov", Num(180)}});
  ASSERT_FALSE(fov.ok());
  EXPECT_EQ(fov.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(fov.error().ToString(),
            "s.scad:3:11: camera fov must be a number in (0, 180) (got 180)");
  auto eye = h.Call("camera", {{"eye", Str("front")}});
  ASSERT_FALSE(eye.ok());
  EXPECT_EQ(eye.error().ToString(),
            "s.scad:3:10: camera eye must be a vector of 3 finite numbers (got \"front\")");
  auto same = h.Call("camera", {{"eye", Vec({0, 0, 0})}});
  ASSERT_FALSE(same.ok());
  EXPECT_NE(same.error().message().find("eye and center must differ"), std::string::npos);
  auto up = h.Call("camera", {{"eye", Vec({0, 0, 10})}, {"up", Vec({0, 0, 2})}});
  ASSERT_FALSE(up.ok());
  EXPECT_NE(up.error().message().find("must not be parallel"), std::string::npos);
}

TEST(SceneModules, LightsAccumulateWithTheirTypesAndColours) {
  Harness h;
  ASSERT_TRUE(h.Call("light", {{"direction", Vec({-1, 0, 0})}, {"color", Str("red")}}).ok());
  ASSERT_TRUE(h.Call("light", {{"type", Str("point")},
                               {"position", Vec({0, 0, 30})},
                               {"intensity", Num(0.5)},
                               {"shadows", Value::Bool(false)}})
                  .ok());
  // A directional light given only a position shines from it towards the origin.
  ASSERT_TRUE(h.Call("light", {{"position", Vec({0, 10, 0})}, {"color", Vec({0, 0.5, 1})}}).ok());
  ASSERT_TRUE(
      h.Call("light",
             {{"type", Str("spot")}, {"position", Vec({5, 5, 5})}, {"color", Str("#ff8000")}})
          .ok());
  const auto& l = h.settings.lights;
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0].type, SceneLight::Type::kDirectional);
  EXPECT_EQ(l[0].direction, kernel::Vec3(-1, 0, 0));
  EXPECT_EQ(l[0].color, kernel::Vec3(1, 0, 0));
  EXPECT_TRUE(l[0].shadows);
  EXPECT_EQ(l[0].loc.line, 3);
  EXPECT_EQ(l[1].type, SceneLight::Type::kPoint);
  EXPECT_EQ(l[1].position, kernel::Vec3(0, 0, 30));
  EXPECT_EQ(l[1].intensity, 0.5);
  EXPECT_FALSE(l[1].shadows);
  EXPECT_EQ(l[2].direction, kernel::Vec3(0, -10, 0));
  EXPECT_EQ(l[2].color, kernel::Vec3(0, 0.5, 1));
  EXPECT_EQ(l[3].type, SceneLight::Type::kSpot);
  EXPECT_EQ(l[3].direction, kernel::Vec3(-5, -5, -5));
  EXPECT_EQ(l[3].color, kernel::Vec3(1, 128 / 255.0, 0));

  auto type = h.Call("light", {{"type", Str("area")}});
  ASSERT_FALSE(type.ok());
  EXPECT_EQ(
      type.error().ToString(),
      "s.scad:3:10: light type must be \"directional\", \"point\" or \"spot\" (got \"area\")");
  auto colour = h.Call("light", {{"color", Str("no-such-colour")}});
  ASSERT_FALSE(colour.ok());
  EXPECT_NE(colour.error().message().find("is not a CSS/SVG colour name"), std::string::npos);
  auto range = h.Call("light", {{"color", Vec({2, 0, 0})}});
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.error().message().find("(got [2, 0, 0])"), std::string::npos);
  EXPECT_FALSE(h.Call("light", {{"intensity", Num(-1)}}).ok());
  EXPECT_FALSE(h.Call("light", {{"direction", Vec({0, 0, 0})}}).ok());
  EXPECT_FALSE(h.Call("light", {{"shadows", Num(1)}}).ok());
  EXPECT_EQ(h.settings.lights.size(), 4u);  // failed calls add nothing
}

TEST(SceneModules, BackgroundTakesColourNamesHexAndVectors) {
  Harness h;
  ASSERT_TRUE(h.Call("background", {{"", Str("#102030")}}).ok());
  EXPECT_EQ(*h.settings.background, kernel::Vec4(16 / 255.0, 32 / 255.0, 48 / 255.0, 1));
  ASSERT_TRUE(h.Call("background", {{"color", Vec({0.5, 0.25, 0, 0.5})}}).ok());
  EXPECT_EQ(*h.settings.background, kernel::Vec4(0.5, 0.25, 0, 0.5));
  ASSERT_EQ(h.diag.items().size(), 1u);  // the second one replaces the first, with a warning
  EXPECT_FALSE(h.Call("background", {}).ok());
}

TEST(SceneModules, MaterialMarksItsChildrenAndSharesEqualMaterials) {
  Harness h;
  Instance leaf;
  leaf.name = "cube";
  leaf.geometry = csg::NodeKind(tessellate::CubeSpec{kernel::Vec3(1), false});
  InstancePtr cube = h.builder.Make(leaf);
  auto gold = h.Call("material",
                     {{"", Str("gold")}, {"diffuse", Str("gold")}, {"shininess", Num(80)}}, {cube});
  ASSERT_TRUE(gold.ok()) << gold.error().ToString();
  ASSERT_NE(*gold, nullptr);
  EXPECT_EQ((*gold)->name, "material");
  ASSERT_EQ(h.settings.materials.size(), 1u);
  const SceneMaterial& m = h.settings.materials[0];
  EXPECT_EQ(m.name, "gold");
  EXPECT_EQ(m.diffuse, kernel::Vec3(1, 215 / 255.0, 0));  // CSS gold, #ffd700
  EXPECT_EQ(m.shininess, 80.0);
  EXPECT_EQ(m.opacity, 1.0);
  EXPECT_EQ(m.loc.line, 3);

  // The same material again is the same id and the same (interned) instance; another one is
  // a new id.
  auto again = h.Call(
      "material", {{"", Str("gold")}, {"diffuse", Str("gold")}, {"shininess", Num(80)}}, {cube});
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->get(), gold->get());
  auto glass =
      h.Call("material", {{"diffuse", Vec({0.6, 0.8, 1, 0.4})}, {"specular", Num(0.5)}}, {cube});
  ASSERT_TRUE(glass.ok());
  ASSERT_EQ(h.settings.materials.size(), 2u);
  EXPECT_EQ(h.settings.materials[1].opacity, 0.4);  // from the diffuse colour's alpha
  EXPECT_EQ(h.settings.materials[1].specular, kernel::Vec3(0.5));

  // Converted to CSG, the leaves below carry the material's id and its diffuse colour.
  InstancePtr both = h.builder.Group({*gold, *glass}, FileLoc{"s.scad", 1, 1});
  auto tree = ToCsg(both);
  ASSERT_TRUE(tree.ok()) << tree.error().ToString();
  const csg::NodePtr& root = *tree;
  std::vector<std::optional<std::uint32_t>> ids;
  std::vector<const csg::Node*> pending{root.get()};
  while (!pending.empty()) {
    const csg::Node* n = pending.back();
    pending.pop_back();
    if (auto* c = std::get_if<csg::ColorNode>(&n->kind())) ids.push_back(c->material);
    for (const auto& child : n->children()) pending.push_back(child.get());
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<std::optional<std::uint32_t>>{0u, 1u}));

  auto shiny = h.Call("material", {{"shininess", Num(0.5)}});
  ASSERT_FALSE(shiny.ok());
  EXPECT_EQ(shiny.error().ToString(),
            "s.scad:3:10: material shininess must be a number in [1, 10000] (got 0.5)");
  EXPECT_FALSE(h.Call("material", {{"opacity", Num(1.5)}}).ok());
  auto texture = h.Call("material", {{"texture", Str("no-such-texture.png")}});
  ASSERT_FALSE(texture.ok());
  EXPECT_NE(texture.error().message().find("does not exist"), std::string::npos);
}

TEST(SceneModules, MaterialTexturesResolveAgainstTheSceneFolder) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("coons_scene_modules_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "wood.png") << "not read here";
  Harness h;
  h.directory = dir.string();
  ASSERT_TRUE(h.Call("material", {{"texture", Str("wood.png")}, {"bump", Str("wood.png")}}).ok());
  EXPECT_EQ(h.settings.materials.at(0).texture, (dir / "wood.png").string());
  EXPECT_EQ(h.settings.materials.at(0).bump, (dir / "wood.png").string());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace coons::io::scad
